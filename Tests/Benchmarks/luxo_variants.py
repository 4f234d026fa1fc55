#!/usr/bin/env python3
"""Solves luxo_jump under a user's edits and prints one row per variant: status, iterations,
seconds, objective, the largest unactuated residual between the points (and as a share of the
model's weight M g) and the replay's verdict. The variants: jump distances 0.2 to 0.6 m times flight
durations 0.3, 0.4 and 0.5 s (stance phases of 0.4 s before and after), the heavy base, and a
head twice as heavy. Each starts from the generated guess; everything else is the shipped
setup's (the verifier chooses each variant's replay windows itself, its mesh refinement each
variant's mesh). Iterations and seconds add up every refinement round's solve.

    Tests/Benchmarks/luxo_variants.py [build-dir] [--require=N] [--jobs=J]

With --require=N it exits 1 when fewer than N variants solve and verify (the ctest `variants`).
--jobs=J solves J variants at a time (default: the machine's cores; each solve is single-threaded,
so a variant's seconds are much the same either way).
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def count(minimum):
    """An argparse type: an integer of at least `minimum` (a bad one is a usage error, exit 2)."""
    def parse(text):
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}")
        if value < minimum:
            raise argparse.ArgumentTypeError(f"expected at least {minimum}, got {value}")
        return value
    return parse


PARSER = argparse.ArgumentParser(description="Solves luxo_jump's variants and prints their table.")
PARSER.add_argument("build_dir", nargs="?", default=os.path.join(ROOT, "build"))
PARSER.add_argument("--require", type=count(0), default=0, help="exit 1 when fewer variants solve and verify")
PARSER.add_argument("--jobs", type=count(1), default=os.cpu_count() or 1, help="variants solved at a time")
OPTIONS = PARSER.parse_args()
REQUIRED, JOBS = OPTIONS.require, OPTIONS.jobs
BUILD = os.path.abspath(OPTIONS.build_dir)
TOOL = os.path.join(BUILD, "bin", "spacetime-tool")
STANCE = 0.4


def weight(model_text):
    """M |g| of an .osim model: its bodies' masses times its gravity's magnitude."""
    g = [float(v) for v in re.search(r"<gravity>([^<]*)</gravity>", model_text).group(1).split()]
    return sum(float(m) for m in re.findall(r"<mass>([^<]*)</mass>", model_text)) * sum(v * v for v in g) ** 0.5


def jump_setup(text, distance, flight, model_file):
    takeoff, touchdown = STANCE, STANCE + flight
    end = touchdown + STANCE
    edits = [
        (r"<model_file>[^<]*</model_file>", f"<model_file>{model_file}</model_file>"),
        (r"<time_range>[^<]*</time_range>", f"<time_range>0 {end:g}</time_range>"),
        (r"(<ContactPhase name=\"takeoff\">.*?<time_interval>)[^<]*", rf"\g<1>0 {takeoff:g}"),
        (r"(<ContactPhase name=\"landing\">.*?<time_interval>)[^<]*", rf"\g<1>{touchdown:g} {end:g}"),
        (r"(<ContactPhase name=\"landing\">.*?<ground_points>)[^<]*",
         rf"\g<1>{distance - 0.1:g} 0 {distance + 0.1:g} 0"),
        (r"<except_intervals>[^<]*</except_intervals>",
         f"<except_intervals>0 {takeoff:g} {touchdown:g} {end:g}</except_intervals>"),
    ]
    for pattern, replacement in edits:
        text, count = re.subn(pattern, replacement, text, count=1, flags=re.S)
        if count != 1:
            raise SystemExit(f"luxo_variants: luxo_jump.xml no longer has {pattern!r}")
    return text


def run(name, setup_text, folder):
    path = os.path.join(folder, name + ".xml")
    with open(path, "w") as f:
        f.write(setup_text)
    results = os.path.join(folder, name)
    subprocess.run([TOOL, "--results-dir", results, path], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        with open(os.path.join(results, "summary.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def main():
    with open(os.path.join(ROOT, "Setups", "luxo_jump.xml")) as f:
        jump = f.read()
    models = os.path.join(ROOT, "Models")
    folder = tempfile.mkdtemp(prefix="luxo_variants_")
    with open(os.path.join(models, "luxo.osim")) as f:
        heavy_head = re.sub(r"(<Body name=\"head\">\s*<mass>)([^<]*)",
                            lambda m: m.group(1) + repr(2 * float(m.group(2))), f.read(), count=1)
    heavy_head_model = os.path.join(folder, "luxo_heavy_head.osim")
    with open(heavy_head_model, "w") as f:
        f.write(heavy_head)

    with open(os.path.join(models, "luxo.osim")) as f:
        lamp = weight(f.read())
    with open(os.path.join(models, "luxo_heavy_base.osim")) as f:
        heavy_base = weight(f.read())
    variants = []  # (name, setup text, M g)
    for distance in (0.2, 0.3, 0.4, 0.5, 0.6):
        for flight in (0.3, 0.4, 0.5):
            variants.append((f"jump_{distance:g}m_flight_{flight:g}s",
                             jump_setup(jump, distance, flight, os.path.join(models, "luxo.osim")), lamp))
    with open(os.path.join(ROOT, "Setups", "luxo_jump_heavy_base.xml")) as f:
        variants.append(("heavy_base", f.read().replace("../Models/", models + "/"), heavy_base))
    variants.append(("heavy_head", jump_setup(jump, 0.4, 0.4, heavy_head_model), weight(heavy_head)))

    print(f"{'variant':26s} {'status':28s} {'mesh':>5s} {'iter':>5s} {'seconds':>8s} {'objective':>11s} "
          f"{'residual N':>11s} {'% of Mg':>8s} replay")
    good = 0
    with ThreadPoolExecutor(JOBS) as pool:
        summaries = pool.map(lambda v: run(v[0], v[1], folder), variants)
    for (name, text, mg), d in zip(variants, summaries):
        if d is None:
            print(f"{name:26s} no summary (see {folder}/{name})")
            continue
        residual = (d.get("physical_soundness") or {}).get("max_unactuated_residual", float("nan"))
        replay = (d.get("verification") or {}).get("passed")
        good += bool(d["success"] and replay)
        rounds = d.get("mesh_refinement") or [{"intervals": 0, "iterations": d["iterations"],
                                               "solve_seconds": d["solve_seconds"]}]
        kept = [r for r in rounds if r.get("max_residual_share") is not None] or rounds
        iterations = sum(r["iterations"] for r in rounds)
        seconds = sum(r["solve_seconds"] for r in rounds)
        error = (d.get("verification") or {}).get("max_error", float("nan"))
        print(f"{name:26s} {d['status']:28s} {kept[-1]['intervals']:5d} {iterations:5d} {seconds:8.3f} "
              f"{d['objective']:11.4f} {residual:11.3f} {100 * residual / mg:8.2f} "
              f"{'passed' if replay else 'FAILED'} {error:.2g} rad")
    print(f"solved and verified: {good}/{len(variants)} (results in {folder})")
    if good < REQUIRED:
        print(f"luxo_variants: fewer than the {REQUIRED} required")
        sys.exit(1)


if __name__ == "__main__":
    main()
