#!/usr/bin/env python3
"""A study on Dask workers against the same variants one after another.

Runs a study file (default: Setups/studies/luxo_jump_distance.xml) three times into fresh
folders: on a LocalCluster of --workers (default 2) processes, on one worker (the serial time),
and, unless --no-continuation, on one worker with continuation (each variant from the previous
one's solution). Prints per variant the status, objective and iterations of each, the wall
times and their ratio, and whether the objectives agree to the last bit (they must: every
variant is one deterministic run).

    PYTHONPATH=build/python Tests/Benchmarks/study_benchmark.py [--study PATH] [--workers N]
                                                               [--no-continuation]

A program to run by hand, not a ctest: its figures are timings. Tests/Benchmarks/RESULTS.md
keeps dated ones.
"""
import argparse
import os
import re
import sys
import tempfile
import time

import spacetime

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def study_copy(study_file, folder, continuation=False):
    """The study file with its results in `folder` (and continuation on when asked)."""
    text = open(study_file).read()
    setup = re.search(r"<setup_file>(.*?)</setup_file>", text).group(1)
    text = text.replace(f"<setup_file>{setup}</setup_file>",
                        f"<setup_file>{os.path.join(os.path.dirname(os.path.abspath(study_file)), setup)}</setup_file>"
                        f"\n    <results_directory>{folder}</results_directory>"
                        + ("\n    <continuation>true</continuation>" if continuation else ""))
    path = os.path.join(folder, "study.xml")
    os.makedirs(folder, exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    return path


def timed(path, workers):
    started = time.perf_counter()
    out = spacetime.run_study(path, workers=workers, progress=False)
    return out["rows"], time.perf_counter() - started


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--study", default=os.path.join(ROOT, "Setups", "studies", "luxo_jump_distance.xml"))
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--no-continuation", action="store_true")
    args = parser.parse_args()
    spacetime.set_log_level("warn")
    with tempfile.TemporaryDirectory() as scratch:
        # The serial run first: whichever runs first also pays for the files' first reading.
        serial, serial_seconds = timed(study_copy(args.study, os.path.join(scratch, "serial")), 1)
        parallel, parallel_seconds = timed(study_copy(args.study, os.path.join(scratch, "parallel")), args.workers)
        continued = None
        if not args.no_continuation:
            continued, continued_seconds = timed(study_copy(args.study, os.path.join(scratch, "continued"), True), 1)
    sweep = [k for k in parallel[0] if k not in ("variant", "start", "status", "success", "objective", "iterations",
                                                  "seconds", "verified", "residual_share", "folder")]
    print(f"{'variant':12} {' '.join(f'{s:>22}' for s in sweep)} {'status':>26} {'objective':>20} {'it':>4} "
          f"{'verified':>8}" + (f" {'cont. objective':>20} {'it':>4}" if continued else ""))
    for k, row in enumerate(parallel):
        line = (f"{row['variant']:12} {' '.join(f'{row[s]:>22}' for s in sweep)} {row['status']:>26} "
                f"{row['objective']:>20} {row['iterations']:>4} {str(row['verified']):>8}")
        if continued:
            line += f" {continued[k]['objective']:>20} {continued[k]['iterations']:>4}"
        print(line)
    identical = all(p["objective"] == s["objective"] for p, s in zip(parallel, serial))
    print(f"{args.workers} workers: {parallel_seconds:.1f} s; 1 worker: {serial_seconds:.1f} s; "
          f"ratio {parallel_seconds / serial_seconds:.2f}")
    # Where the ratio's distance from 1 / workers goes: each variant's own time (the processes
    # sharing the machine slow each one down), and the rest (the cluster's start, idle workers
    # at the end when the variants do not divide evenly).
    busy_parallel = sum(float(r["seconds"]) for r in parallel)
    busy_serial = sum(float(r["seconds"]) for r in serial)
    rounds = -(-len(parallel) // args.workers)
    print(f"the variants' own seconds in all: {busy_parallel:.1f} on {args.workers} workers, {busy_serial:.1f} on one "
          f"(each {100 * (busy_parallel / busy_serial - 1):+.0f}% alongside the others); {len(parallel)} variants "
          f"take {rounds} rounds on {args.workers} workers, so the best ratio here is {rounds / len(parallel):.2f}")
    print(f"objectives identical to the serial run's, to the last bit: {identical}")
    if continued:
        total = sum(int(r["iterations"] or 0) for r in serial)
        total_continued = sum(int(r["iterations"] or 0) for r in continued)
        print(f"continuation, 1 worker: {continued_seconds:.1f} s, {total_continued} iterations in all "
              f"(from the setup's guess: {total})")
    return 0 if identical else 1


if __name__ == "__main__":
    sys.exit(main())
