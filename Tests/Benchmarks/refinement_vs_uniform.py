#!/usr/bin/env python3
"""Mesh refinement against the coarsest uniform mesh that meets the same tolerances.

For a setup with a <mesh_refinement> element (default: Setups/luxo_jump.xml) it solves once
started from a coarse mesh (--start, default 20 intervals) with refinement on, then on uniform
meshes of increasing size from the generated guess with refinement only measuring
(max_rounds 0), until one meets the refinement's tolerances in every interval. It prints one
row per solve (intervals, status, iterations, seconds, largest residual and kinematic defect as
shares of the scale) and the comparison: points and seconds of the refined solve against the
coarsest uniform mesh that holds.

    Tests/Benchmarks/refinement_vs_uniform.py [build-dir] [--setup NAME] [--start N]
                                              [--meshes N1,N2,...]

A program to run by hand, not a ctest: its figures are timings. Tests/Benchmarks/RESULTS.md
keeps dated ones.
"""
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def option(name, default):
    for a in sys.argv[1:]:
        if a.startswith(f"--{name}="):
            return a.split("=", 1)[1]
    return default


POSITIONAL = [a for a in sys.argv[1:] if not a.startswith("--")]
BUILD = os.path.abspath(POSITIONAL[0]) if POSITIONAL else os.path.join(ROOT, "build")
TOOL = os.path.join(BUILD, "bin", "spacetime-tool")
SETUP = option("setup", "luxo_jump")
START = int(option("start", "20"))
MESHES = [int(n) for n in option("meshes", "60,90,120,160,200,240,280,320,400,480").split(",")]


def edited(text, intervals, measure_only):
    text, count = re.subn(r"<num_intervals>\d+</num_intervals>", f"<num_intervals>{intervals}</num_intervals>", text,
                          count=1)
    if count != 1:
        raise SystemExit(f"refinement_vs_uniform: {SETUP}.xml has no <num_intervals>")
    if measure_only:
        text, count = re.subn(r"<MeshRefinement name=\"([^\"]*)\"\s*/>",
                              r'<MeshRefinement name="\1"><max_rounds>0</max_rounds></MeshRefinement>', text, count=1)
        if count != 1:
            text, count = re.subn(r"(<MeshRefinement name=\"[^\"]*\">)", r"\1<max_rounds>0</max_rounds>", text, count=1)
        if count != 1:
            raise SystemExit(f"refinement_vs_uniform: {SETUP}.xml has no <MeshRefinement>")
    return text.replace("../Models/", os.path.join(ROOT, "Models") + "/")


def tolerances(text):
    def value(name, default):
        m = re.search(rf"<{name}>([^<]*)</{name}>", text)
        return float(m.group(1)) if m else default
    return value("residual_tolerance", 1e-3), value("defect_tolerance", 1e-2)


def solve(folder, name, text):
    path = os.path.join(folder, name + ".xml")
    with open(path, "w") as f:
        f.write(text)
    results = os.path.join(folder, name)
    subprocess.run([TOOL, "--results-dir", results, path], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(results, "summary.json")) as f:
        return json.load(f)


def row(label, d):
    rounds = d["mesh_refinement"]
    last = [r for r in rounds if r["max_residual_share"] is not None][-1]
    iterations = sum(r["iterations"] for r in rounds)
    seconds = sum(r["solve_seconds"] for r in rounds)
    print(f"{label:10s} {last['intervals']:6d} {d['status']:24s} {iterations:6d} {seconds:9.2f} "
          f"{100 * last['max_residual_share']:9.4f} {100 * last['max_kinematic_defect_share']:9.4f} "
          f"{d['objective']:12.5f}", flush=True)
    return last, iterations, seconds


def main():
    with open(os.path.join(ROOT, "Setups", SETUP + ".xml")) as f:
        text = f.read()
    residual_tolerance, defect_tolerance = tolerances(text)
    print(f"{SETUP}: tolerances {100 * residual_tolerance:g}% (residual), {100 * defect_tolerance:g}% (defect)")
    print(f"{'solve':10s} {'interv':>6s} {'status':24s} {'iter':>6s} {'seconds':>9s} {'resid %':>9s} "
          f"{'defect %':>9s} {'objective':>12s}")
    with tempfile.TemporaryDirectory() as folder:
        refined, refined_iterations, refined_seconds = row(
            f"refined", solve(folder, "refined", edited(text, START, False)))
        for n in MESHES:
            d = solve(folder, f"uniform{n}", edited(text, n, True))
            last, _, seconds = row(f"uniform", d)
            if d["success"] and last["max_residual_share"] <= residual_tolerance and \
                    last["max_kinematic_defect_share"] <= defect_tolerance:
                print(f"refined from {START}: {refined['intervals']} intervals in {refined_seconds:.2f} s "
                      f"({refined_iterations} iterations); the coarsest uniform mesh that holds: {n} intervals, "
                      f"{seconds:.2f} s: {n / refined['intervals']:.2f}x the intervals, "
                      f"{seconds / refined_seconds:.2f}x the seconds")
                return 0
    print(f"no uniform mesh up to {MESHES[-1]} intervals meets the tolerances")
    return 1


if __name__ == "__main__":
    sys.exit(main())
