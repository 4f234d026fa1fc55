#!/usr/bin/env python3
"""Cross-checks spacetime's .sto reader and writer (Core/Trajectory/StoFile) against OpenSim.

Needs the `opensim` Python package (pip install opensim; checked with 4.6):
    python3 -m venv /tmp/osimvenv && /tmp/osimvenv/bin/pip install opensim

Usage:
    check_sto_with_opensim.py BUILD_DIR [--tests-binary PATH] [--keep DIR]
        Both directions. OpenSim writes files (TimeSeriesTable + STOFileAdapter.write, and
        Storage.print with inDegrees=yes) into a work folder together with "<file>.expected"
        (the numbers OpenSim itself reads back). Then the spacetime test binary is run as
            SPACETIME_STO_CROSSCHECK_DIR=<work> spacetime_sto_crosscheck --gtest_filter=StoOpenSimCrossCheck.*
        which reads each OpenSim file with readSto and compares bit for bit with the
        expected numbers, and writes "spacetime_written.sto" with writeSto (plus its
        .expected). This script then reads that file through opensim.TimeSeriesTable and
        opensim.Storage and compares bit for bit.
    check_sto_with_opensim.py FILE.sto
        One direction: OpenSim's TimeSeriesTable and Storage must read the same labels,
        times and numbers as the file's text says (parsed exactly by Python's float()).
    check_sto_with_opensim.py --write-data DIR
        Writes the small OpenSim-made files kept in Tests/Core/Trajectory/data/.

Prints every comparison; exits 1 on any mismatch, 2 on a usage or setup problem.

Expected-file format (tab separated): "labels<TAB>a<TAB>b", optionally
"rotational<TAB>a" (columns readSto must convert from degrees), then "row<TAB>t<TAB>v..."
with Python repr() numbers, which C++'s strtod reads back exactly.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile

try:
    import opensim as osim
except ImportError:
    sys.exit("check_sto_with_opensim.py: the 'opensim' Python package is not installed (pip install opensim)")
osim.Logger.removeFileSink()  # no opensim.log in the current folder

failures = 0


def same(a, b):
    """Bit-for-bit equality of two doubles (NaN equals NaN; 0.0 differs from -0.0)."""
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return a == b and math.copysign(1.0, a) == math.copysign(1.0, b)


def compare(what, labels, times, rows, exp_labels, exp_times, exp_rows):
    """Compares one reading with the expected table; prints a line; counts a failure."""
    global failures
    problems = []
    if list(labels) != list(exp_labels):
        problems.append(f"labels {list(labels)} != expected {list(exp_labels)}")
    if len(times) != len(exp_times):
        problems.append(f"{len(times)} rows != expected {len(exp_times)}")
    else:
        for i, (t, et) in enumerate(zip(times, exp_times)):
            if not same(t, et):
                problems.append(f"row {i}: time {t!r} != {et!r}")
            for j, (v, ev) in enumerate(zip(rows[i], exp_rows[i])):
                if not same(v, ev):
                    problems.append(f"row {i} column {exp_labels[j] if j < len(exp_labels) else j}: {v!r} != {ev!r}")
    n = len(exp_times) * (len(exp_labels) + 1)
    if problems:
        failures += 1
        print(f"MISMATCH {what}:")
        for p in problems[:20]:
            print(f"    {p}")
    else:
        print(f"ok       {what}: {len(exp_labels)} columns x {len(exp_times)} rows, {n} numbers identical")


def read_text(path):
    """Reads a .sto file's labels and numbers exactly with plain Python (no OpenSim)."""
    with open(path) as f:
        lines = f.read().splitlines()
    end = [i for i, line in enumerate(lines) if line.strip() == "endheader"][0]
    body = [line.split() for line in lines[end + 1:] if line.strip()]
    labels = body[0][1:]
    times = [float(r[0]) for r in body[1:]]
    rows = [[float(x) for x in r[1:]] for r in body[1:]]
    return labels, times, rows


def read_with_table(path):
    table = osim.TimeSeriesTable(path)
    times = list(table.getIndependentColumn())
    rows = []
    for i in range(table.getNumRows()):
        r = table.getRowAtIndex(i)
        rows.append([r[j] for j in range(r.size())])
    return list(table.getColumnLabels()), times, rows


def read_with_storage(path):
    storage = osim.Storage(path)
    l = storage.getColumnLabels()
    labels = [l.get(i) for i in range(l.getSize())][1:]  # drop "time"
    times, rows = [], []
    for i in range(storage.getSize()):
        sv = storage.getStateVector(i)
        d = sv.getData()
        times.append(sv.getTime())
        rows.append([d.get(j) for j in range(d.getSize())])
    return labels, times, rows


def read_expected(path):
    labels, rotational, times, rows = [], [], [], []
    with open(path) as f:
        for line in f.read().splitlines():
            fields = line.split("\t")
            if fields[0] == "labels":
                labels = fields[1:]
            elif fields[0] == "rotational":
                rotational = fields[1:]
            elif fields[0] == "row":
                times.append(float(fields[1]))
                rows.append([float(x) for x in fields[2:]])
    return labels, rotational, times, rows


def write_expected(path, labels, times, rows, rotational=()):
    with open(path, "w") as f:
        f.write("\t".join(["labels"] + list(labels)) + "\n")
        if rotational:
            f.write("\t".join(["rotational"] + list(rotational)) + "\n")
        for t, r in zip(times, rows):
            f.write("\t".join(["row", repr(t)] + [repr(v) for v in r]) + "\n")


def check_file_read_by_opensim(path, exp=None):
    """OpenSim's two readers must give the expected numbers (default: the file's text)."""
    against = "the doubles written" if exp else "the file's text"
    exp = exp or read_text(path)
    name = os.path.basename(path)
    compare(f"opensim.TimeSeriesTable('{name}') vs {against}", *read_with_table(path), *exp)
    compare(f"opensim.Storage('{name}') vs {against}", *read_with_storage(path), *exp)


LABELS = ["/jointset/pin/q/value", "/jointset/pin/q/speed", "/forceset/f"]


def write_opensim_files(folder):
    """Writes OpenSim-made files; returns [(file name, rotational columns)] for .expected files."""
    table = osim.TimeSeriesTable()
    table.setColumnLabels(LABELS)
    table.appendRow(0.0, osim.RowVector([0.0, 0.0, 1.0 / 3.0]))
    table.appendRow(0.1, osim.RowVector([0.25, 2.5, -9.81]))
    table.appendRow(0.2, osim.RowVector([1.0e-7, -12345.678901234567, 1.0e10]))
    table.appendRow(0.30000000000000004, osim.RowVector([math.pi, 2.0 / 3.0, 0.0]))
    table.addTableMetaDataString("inDegrees", "no")
    osim.STOFileAdapter.write(table, os.path.join(folder, "opensim_adapter.sto"))

    # Legacy Storage, degrees: angles 90 and 45 deg, speeds 180 and -30 deg/s.
    degrees = osim.TimeSeriesTable()
    degrees.setColumnLabels(LABELS)
    degrees.appendRow(0.0, osim.RowVector([90.0, 180.0, 1.5]))
    degrees.appendRow(0.5, osim.RowVector([45.0, -30.0, -2.25]))
    degrees.appendRow(1.0, osim.RowVector([0.0, 0.0, 0.125]))
    with tempfile.TemporaryDirectory() as scratch_folder:
        scratch = os.path.join(scratch_folder, "degrees_source.sto")
        osim.STOFileAdapter.write(degrees, scratch)
        storage = osim.Storage(scratch)
    storage.setName("particle")
    storage.setInDegrees(True)
    storage.printToFile(os.path.join(folder, "opensim_storage.mot"), "w")
    return [("opensim_adapter.sto", []), ("opensim_storage.mot", LABELS[:2])]


def find_tests_binary(build):
    for candidate in ("bin/spacetime_sto_crosscheck", "spacetime_sto_crosscheck"):
        path = os.path.join(build, candidate)
        if os.access(path, os.X_OK):
            return path
    return None


def two_way(build, tests_binary, keep):
    tests_binary = tests_binary or find_tests_binary(build)
    if not tests_binary:
        print(f"no test binary (bin/spacetime_sto_crosscheck) in '{build}'; pass --tests-binary", file=sys.stderr)
        return 2
    work = keep or tempfile.mkdtemp(prefix="sto_crosscheck_")
    os.makedirs(work, exist_ok=True)
    print(f"work folder: {work}")
    print(f"OpenSim {osim.GetVersionAndDate()}")

    # OpenSim -> spacetime: expected numbers are what OpenSim itself reads from its files.
    for name, rotational in write_opensim_files(work):
        path = os.path.join(work, name)
        labels, times, rows = read_with_table(path)
        compare(f"opensim.TimeSeriesTable('{name}') vs its own text", labels, times, rows, *read_text(path))
        if rotational:  # readSto is told these are rotational, so it must give radians
            rows = [[v * (math.pi / 180.0) if labels[j] in rotational else v for j, v in enumerate(r)]
                    for r in rows]
        write_expected(path + ".expected", labels, times, rows, rotational)

    env = dict(os.environ, SPACETIME_STO_CROSSCHECK_DIR=work)
    run = subprocess.run([tests_binary, "--gtest_filter=StoOpenSimCrossCheck.*"], env=env,
                         capture_output=True, text=True)
    for line in run.stdout.splitlines():
        if "readSto" in line or "writeSto" in line or "FAILED" in line or "Failure" in line:
            print(f"  [C++] {line}")
    if run.returncode != 0 or "[  PASSED  ] 1 test" not in run.stdout:
        global failures
        failures += 1
        print("MISMATCH C++ side (readSto of OpenSim files) failed:")
        print(run.stdout[-3000:], run.stderr[-2000:])
    else:
        print("ok       spacetime readSto read every OpenSim file bit for bit (StoOpenSimCrossCheck passed)")

    # spacetime -> OpenSim.
    written = os.path.join(work, "spacetime_written.sto")
    if not os.path.exists(written):
        failures += 1
        print("MISMATCH the C++ test did not write spacetime_written.sto")
    else:
        labels, _, times, rows = read_expected(written + ".expected")
        exp = (labels, times, rows)
        compare("spacetime writeSto text vs the doubles C++ wrote", *read_text(written), *exp)
        check_file_read_by_opensim(written, exp)
        table = osim.TimeSeriesTable(written)
        print(f"         TimeSeriesTable metadata: "
              f"{ {k: table.getTableMetaDataAsString(k) for k in table.getTableMetaDataKeys()} }")
    if not keep:
        shutil.rmtree(work)
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("target", nargs="?", help="a build folder (two-way check) or a .sto file written by writeSto")
    parser.add_argument("--tests-binary", help="the spacetime test binary (default: BUILD/bin/spacetime_sto_crosscheck)")
    parser.add_argument("--keep", help="work in this folder and keep it")
    parser.add_argument("--write-data", metavar="DIR", help="write the OpenSim-made test data files into DIR")
    args = parser.parse_args()
    if args.write_data:
        os.makedirs(args.write_data, exist_ok=True)
        for name, _ in write_opensim_files(args.write_data):
            print(f"wrote {os.path.join(args.write_data, name)}")
        return 0
    if not args.target:
        parser.print_usage()
        return 2
    if os.path.isdir(args.target):
        status = two_way(args.target, args.tests_binary, args.keep)
        if status:
            return status
    elif os.path.isfile(args.target):
        print(f"OpenSim {osim.GetVersionAndDate()}")
        check_file_read_by_opensim(args.target)
    else:
        print(f"'{args.target}' is neither a build folder nor a file", file=sys.stderr)
        return 2
    print("FAILED: %d mismatch(es)" % failures if failures else "PASSED: OpenSim and spacetime agree")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
