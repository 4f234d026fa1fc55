#!/usr/bin/env python3
"""Cross-checks spacetime's solutions with OpenSim 4.6: OpenSim's inverse dynamics on our solution
trajectories equals our generalized forces, and OpenSim reads our solution files.

  check_solutions_with_opensim.py --bin BUILD/bin [--setup NAME ... | --experimental] [--solutions DIR]
                                  [--write-reference]

For every setup in Setups/ (or the ones named; with --experimental, those in Setups/experimental/,
e.g. the Luxo jump, whose flight phase is compared):
1. runs `spacetime-tool --results-dir WORK/NAME Setups/NAME.xml` (a setup whose solver does not
   succeed is still compared, and says so: its forces are inverse dynamics of its motion all the
   same; that setups solve is the setup tests' business), or with --solutions DIR reads
   DIR/NAME/solution.sto where it exists (the ctest passes the folder its verification tests fill);
2. loads the setup's model in OpenSim (a .urdf through `spacetime-tool convert`);
3. reads solution.sto with opensim.TimeSeriesTable and, at every row, sets q (`<coordinate
   path>/value`) and q' (`/speed`), and computes OpenSim's inverse dynamics
   (InverseDynamicsSolver) for q'' (`/accel`); it must equal the file's `/generalized_force`
   columns to 1e-6 relative (max |OpenSim - spacetime| over the row / max |tau| over the
   trajectory). Where the solution has contact forces (`/contactset/<group>/<marker>/force_<axis>`
   columns, ground frame), their generalized forces J^T F, from OpenSim's station Jacobians at the
   markers, are taken off OpenSim's inverse dynamics first (spacetime's tau = ID - J^T F), and such
   rows are counted;
4. reads solution.sto through opensim.TimeSeriesTable and opensim.Storage and checks every number
   against the file's text (check_sto_with_opensim.py's one-file check).
--write-reference rewrites Tests/Core/Model/data/opensim_solution_reference.txt with OpenSim's
inverse dynamics at every REFERENCE_STRIDE-th row of REFERENCE_SETUPS, which the C++ test
OpenSimSolutionReference.* compares with spacetime's Model without Python.

Prints every comparison and the counts; exits 0 when everything agrees, 1 otherwise.
"""
import argparse
import glob
import json
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
REFERENCE = os.path.join(ROOT, "Tests", "Core", "Model", "data", "opensim_solution_reference.txt")
TOLERANCE = 1e-6
REFERENCE_SETUPS = ["double_pendulum_swingup", "double_pendulum_urdf_swingup", "panda_reach"]
REFERENCE_STRIDE = 10

try:
    import opensim as osim
except ImportError:
    sys.exit("check_solutions_with_opensim.py: OpenSim is not installed (run Tests/CrossCheck/setup_venv.sh)")
import check_sto_with_opensim as sto_check  # noqa: E402  (after the OpenSim import check)

osim.Logger.setLevelString("warn")
failures = 0


def fail(message):
    global failures
    failures += 1
    print("MISMATCH " + message)


def rel(path):
    return os.path.relpath(path, ROOT)


def model_of(setup):
    text = ET.parse(setup).getroot().findtext("model_file")
    return os.path.normpath(os.path.join(os.path.dirname(setup), text.strip()))


def opensim_model(bin_dir, model_file, work):
    if model_file.lower().endswith(".osim"):
        return model_file
    out = os.path.join(work, os.path.splitext(os.path.basename(model_file))[0] + ".osim")
    if not os.path.exists(out):
        run = subprocess.run([os.path.join(bin_dir, "spacetime-tool"), "--log-level", "warn", "convert",
                              model_file, out], capture_output=True, text=True)
        if run.returncode != 0:
            raise RuntimeError("spacetime-tool convert failed: " + run.stderr.strip())
    return out


def solved_by_verification(solutions, name):
    """The results folder the ctest verification.NAME wrote, and its summary line; None without one."""
    results = os.path.join(solutions, name) if solutions else None
    if not results or not os.path.exists(os.path.join(results, "solution.sto")):
        return None
    with open(os.path.join(results, "summary.json")) as f:
        s = json.load(f)
    return results, "%s: %s, objective %.17g, %d iterations (verification.%s's)" % (
        name, s["status"], s["objective"], s["iterations"], name)


def solve(bin_dir, setup, name, work):
    """Solves the setup into WORK/NAME: the results folder and the tool's summary line, or None."""
    results = os.path.join(work, name)
    run = subprocess.run([os.path.join(bin_dir, "spacetime-tool"), "--log-level", "warn", "--results-dir", results,
                          setup], capture_output=True, text=True)
    summary = run.stdout.strip().splitlines()[0] if run.stdout.strip() else run.stderr.strip()
    # Exit 1: the solver did not succeed, but the trajectory is written and its forces are still
    # inverse dynamics of its motion, which is what this compares (the setup tests check success).
    if run.returncode not in (0, 1) or not os.path.exists(os.path.join(results, "solution.sto")):
        fail("%s: spacetime-tool exit %d: %s" % (name, run.returncode, run.stderr.strip()[-500:]))
        return None
    if run.returncode == 1:
        summary += " (not converged: compared anyway)"
    return results, summary


def check_setup(bin_dir, setup, work, reference, solutions=None):
    name = os.path.splitext(os.path.basename(setup))[0]
    solved = solved_by_verification(solutions, name) or solve(bin_dir, setup, name, work)
    if solved is None:
        return 0
    results, summary = solved
    solution = os.path.join(results, "solution.sto")
    model_file = model_of(setup)
    model = osim.Model(opensim_model(bin_dir, model_file, work))
    state = model.initSystem()
    coordinates = model.getCoordinateSet()
    n = coordinates.getSize()
    paths = [coordinates.get(i).getAbsolutePathString() for i in range(n)]
    # The mobility (u) index of each coordinate: its q index (q' = u for the joints spacetime builds).
    from check_models_in_opensim import simbody_q_index
    u_index = simbody_q_index(model, state)

    table = osim.TimeSeriesTable(solution)
    labels = list(table.getColumnLabels())
    column = {label: k for k, label in enumerate(labels)}
    missing = [p + "/" + s for p in paths for s in ("value", "speed", "accel", "generalized_force")
               if p + "/" + s not in column]
    if missing:
        fail("%s: solution.sto lacks %s" % (name, ", ".join(missing[:4])))
        return 0
    contact = [k for k, label in enumerate(labels) if label.startswith("/contactset/")]
    # Each contact column's marker (its body and station there) and axis.
    matter = model.getMatterSubsystem()
    markers = model.getMarkerSet()
    contact_force = []
    for k in contact:
        marker_name, axis = labels[k].split("/")[-2], "xyz".index(labels[k][-1])
        marker = markers.get(marker_name)
        frame = marker.getParentFrame()
        base = osim.PhysicalFrame.safeDownCast(frame.findBaseFrame())
        station = frame.findTransformInBaseFrame().shiftFrameStationToBase(marker.get_location())
        contact_force.append((k, base.getMobilizedBodyIndex(), station, axis))
    times = list(table.getIndependentColumn())
    rows = []
    for i in range(table.getNumRows()):
        r = table.getRowAtIndex(i)
        rows.append([r[j] for j in range(r.size())])
    scale = max(abs(row[column[p + "/generalized_force"]]) for row in rows for p in paths) or 1.0
    solver = osim.InverseDynamicsSolver(model)
    worst, compared, with_contact = 0.0, 0, 0
    stride_rows = []
    for i, row in enumerate(rows):
        for k in range(n):
            coordinates.get(k).setValue(state, row[column[paths[k] + "/value"]], False)
            coordinates.get(k).setSpeedValue(state, row[column[paths[k] + "/speed"]])
        model.realizeVelocity(state)
        udot = osim.Vector(state.getNU(), 0.0)
        for k in range(n):
            udot.set(u_index[k], row[column[paths[k] + "/accel"]])
        residual = solver.solve(state, udot)
        tau_osim = [residual.get(u_index[k]) for k in range(n)]
        if any(row[k] != 0 for k, _, _, _ in contact_force):
            with_contact += 1
            for k, body, station, axis in contact_force:
                if row[k] == 0:
                    continue
                force = osim.Vec3(0, 0, 0)
                force.set(axis, row[k])
                generalized = osim.Vector(state.getNU(), 0.0)
                matter.multiplyByStationJacobianTranspose(state, body, station, force, generalized)
                for c in range(n):
                    tau_osim[c] -= generalized.get(u_index[c])
        tau_ours = [row[column[p + "/generalized_force"]] for p in paths]
        worst = max(worst, max(abs(a - b) for a, b in zip(tau_osim, tau_ours)) / scale)
        compared += 1
        if name in REFERENCE_SETUPS and i % REFERENCE_STRIDE == 0:
            stride_rows.append((times[i], [row[column[p + "/value"]] for p in paths],
                                [row[column[p + "/speed"]] for p in paths],
                                [row[column[p + "/accel"]] for p in paths], tau_osim))
    line = ("%s (%s): %d coordinates, %d rows: OpenSim's inverse dynamics vs spacetime's generalized forces, "
            "max relative difference %.1e%s [%s]"
            % (name, rel(model_file), n, compared, worst,
               ", %d of them with contact forces" % with_contact if with_contact else "", summary))
    if compared == 0:
        fail(line + ": nothing compared")
    elif worst <= TOLERANCE:
        print("ok       " + line)
    else:
        fail(line)
    if stride_rows:
        names = [p.rsplit("/", 1)[1] for p in paths]
        for t, q, qd, qdd, tau in stride_rows:
            reference.append({"model": rel(model_file), "setup": name, "time": t, "coordinates": names,
                              "q": q, "qd": qd, "qdd": qdd, "tau": tau})
    # OpenSim's two readers on the same file.
    before = sto_check.failures
    sto_check.check_file_read_by_opensim(solution)
    if sto_check.failures != before:
        fail("%s: OpenSim reads solution.sto differently" % name)
    return compared


def fmt(values):
    return " ".join("%.17g" % v for v in values)


def write_reference(records):
    with open(REFERENCE, "w") as out:
        out.write("# OpenSim's inverse dynamics on spacetime solution trajectories, written by\n"
                  "# Tests/CrossCheck/check_solutions_with_opensim.py --write-reference (OpenSim %s).\n"
                  "# Read by Tests/Core/Model/OpenSimSolutionReferenceTest.cpp. Per block: the model (a .urdf\n"
                  "# was given to OpenSim through spacetime-tool convert), the setup and time it comes from,\n"
                  "# coordinate names, the solution's q, q', q'' and OpenSim's tau there.\n" % osim.GetVersion())
        for r in records:
            out.write("model %s\n" % r["model"])
            out.write("setup %s %.17g\n" % (r["setup"], r["time"]))
            out.write("coordinates %s\n" % " ".join(r["coordinates"]))
            for key in ("q", "qd", "qdd", "tau"):
                out.write("%s %s\n" % (key, fmt(r[key])))
            out.write("end\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bin", required=True, help="the build's bin folder (spacetime-tool)")
    parser.add_argument("--setup", action="append", help="a setup name in Setups/ (repeatable; default: all)")
    parser.add_argument("--experimental", action="store_true", help="the setups in Setups/experimental/ instead")
    parser.add_argument("--write-reference", action="store_true", help="rewrite " + rel(REFERENCE))
    parser.add_argument("--solutions", help="a folder of results by setup name (the ctests verification.NAME "
                                            "write them): a setup found there is not solved again")
    args = parser.parse_args()
    print("OpenSim %s" % osim.GetVersionAndDate())
    setups = sorted(glob.glob(os.path.join(ROOT, "Setups", "experimental" if args.experimental else "", "*.xml")))
    if args.setup:
        setups = [os.path.join(ROOT, "Setups", s + ".xml") for s in args.setup]
    if not setups:
        fail("no setups found")
    reference = []
    rows = 0
    with tempfile.TemporaryDirectory(prefix="spacetime_solutions_") as work:
        for setup in setups:
            try:
                rows += check_setup(args.bin, setup, work, reference, args.solutions)
            except RuntimeError as e:
                fail("%s: %s" % (os.path.basename(setup), e))
    print("compared %d solution rows of %d setups with OpenSim's inverse dynamics; %d solution files read back "
          "through TimeSeriesTable and Storage" % (rows, len(setups), len(setups)))
    if args.write_reference:
        write_reference(reference)
        print("wrote %s (%d rows)" % (rel(REFERENCE), len(reference)))
    failures_all = failures
    print("FAILED: %d mismatch(es)" % failures_all if failures_all else "PASSED: OpenSim agrees with every solution")
    return 1 if failures_all else 0


if __name__ == "__main__":
    sys.exit(main())
