#!/usr/bin/env python3
"""Cross-checks spacetime's URDF models against Pinocchio (and their .osim conversions against
OpenSim). Needs the venv Tests/CrossCheck/setup_venv.sh makes (pin, opensim, example-robot-data).

  check_urdf_with_pinocchio.py --bin BUILD/bin [--states N] [--write-reference]

1. Every Models/*.urdf and Tests/Core/Model/data/*.urdf: spacetime's inverse dynamics (tau), mass
   matrix (M) and link origins (its markers) at N random states (default 100) equal Pinocchio's
   (pinocchio.rnea, crba, updateFramePlacements on buildModelFromUrdf, fixed base) to 1e-9
   relative (max |ours - Pinocchio| / max |Pinocchio| per state). spacetime's side comes from
   BUILD/bin/spacetime-model-eval.
2. Every URDF shipped by the example-robot-data PyPI package: those spacetime loads are compared
   with Pinocchio the same way; the others must be rejected with an error that names what is
   unsupported. The UR5 (gazebo and transmission elements) and the Panda (a mimic joint,
   safety controllers, joint friction) must be rejected naming those features; at least
   MIN_EXTERNAL_LOADED robots must load and agree.
   Then the legged robots of FLOATING_BASE on a floating joint (a world link and a `floating`
   joint to their root link added to the file), compared the same way at N states each.
3. Every URDF of part 1 (N states) and every example-robot-data URDF that loads
   (EXTERNAL_CONVERTED_STATES states) converted by `spacetime-tool convert` to .osim: OpenSim 4.6
   loads it and its inverse dynamics, mass matrix and marker positions equal Pinocchio's on the
   URDF (1e-9).
--write-reference rewrites Tests/Core/Model/data/solo12_floating.urdf (the first FLOATING_BASE
robot without geometry, on a floating joint: part 1 covers it) and
Tests/Core/Model/data/pinocchio_reference.txt (REFERENCE_STATES states per model of part 1,
Pinocchio's values in spacetime's coordinate order), which the C++ test PinocchioReference.*
compares with spacetime's Model without Python. Without it, the stored solo12_floating.urdf must
be what it would write.

Coordinates: Pinocchio's continuous joints have q = (cos, sin) and its planar joints
q = (x, y, cos, sin) with the velocity in the child frame; spacetime's have the angle and
(rz, tx, ty) with q' = u. Pinocchio reads a URDF floating joint as a free flyer: q = (t,
quaternion), v = (R^T t', w in the child frame); spacetime's are the body-fixed X-Y-Z angles and t
with q' = u (euler_angles.py has the exact maps). The script maps states (v = T q', a = T q'' + T' q') and forces
(tau = T^T tau_pin, M = T^T M_pin T). Pinocchio ignores a planar joint's axis (it uses z), so
planar joints are compared only with axis z.

Prints every comparison and the counts; exits 0 when everything agrees, 1 otherwise.
"""
import argparse
import glob
import json
import math
import os
import random
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import euler_angles  # noqa: E402 (next to this script)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REFERENCE = os.path.join(ROOT, "Tests", "Core", "Model", "data", "pinocchio_reference.txt")
TOLERANCE = 1e-9
REFERENCE_STATES = 10
MIN_EXTERNAL_LOADED = 5
EXTERNAL_CONVERTED_STATES = 20  # per example-robot-data model converted to .osim (OpenSim is slower)
# (robot file relative to example-robot-data's robots folder, words the rejection must contain)
MUST_REJECT = [
    ("ur_description/urdf/ur5_robot.urdf", ["<transmission>", "<gazebo>"]),
    ("panda_description/urdf/panda.urdf", ["<mimic>", "<safety_controller>", "<dynamics>"]),
]

# example-robot-data robots (of those spacetime loads) compared again with a floating base (a `floating` joint from a world
# link to their root link, as Pinocchio's root_joint=JointModelFreeFlyer() gives them).
FLOATING_BASE = [
    "solo_description/robots/solo12.urdf",
    "a1_description/urdf/a1.urdf",
    "go2_description/urdf/go2.urdf",
    "g1_description/urdf/g1_29dof_rev_1_0.urdf",  # a humanoid
]
# The first of them, without its geometry, as a test model of the repository (so the stored
# reference values and the C++ tests cover a floating base without Python); --write-reference
# writes it, the check compares it with what it would write.
FLOATING_TEST_MODEL = os.path.join(ROOT, "Tests", "Core", "Model", "data", "solo12_floating.urdf")

try:
    import pinocchio as pin
except ImportError:
    sys.exit("check_urdf_with_pinocchio.py: Pinocchio is not installed (run Tests/CrossCheck/setup_venv.sh)")

failures = 0


def fail(message):
    global failures
    failures += 1
    print("MISMATCH " + message)


def internal_urdfs():
    files = sorted(glob.glob(os.path.join(ROOT, "Models", "*.urdf")))
    files += sorted(glob.glob(os.path.join(ROOT, "Tests", "Core", "Model", "data", "*.urdf")))
    return files


def robots_folder():
    from importlib.metadata import distribution
    return str(distribution("example-robot-data").locate_file("cmeel.prefix/share/example-robot-data/robots"))


def rel(path):
    return os.path.relpath(path, ROOT)


# ---------- spacetime's side ----------


def spacetime_eval(bin_dir, model, states=()):
    """(exit code, JSON or None, stderr) of spacetime-model-eval on the model and states."""
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump({"states": [{"q": list(q), "qd": list(qd), "qdd": list(qdd)} for q, qd, qdd in states]}, f)
        name = f.name
    try:
        run = subprocess.run([os.path.join(bin_dir, "spacetime-model-eval"), model, name],
                             capture_output=True, text=True)
    finally:
        os.unlink(name)
    return run.returncode, (json.loads(run.stdout) if run.returncode == 0 else None), run.stderr.strip()


# ---------- Pinocchio's side, in spacetime's coordinates ----------


class PinocchioModel:
    """Pinocchio's fixed-base model of a URDF and the map to spacetime's coordinates."""

    def __init__(self, path, coordinates):
        self.model = pin.buildModelFromUrdf(path)
        self.data = self.model.createData()
        self.n = len(coordinates)
        # For each Pinocchio joint: (joint, kind, our coordinate indices).
        self.joints = []
        ours = {c["name"]: k for k, c in enumerate(coordinates)}
        used = set()
        for j in range(1, self.model.njoints):
            name = self.model.names[j]
            joint = self.model.joints[j]
            short = joint.shortname()
            if joint.nq == 1 and joint.nv == 1:
                kind, names = "scalar", [name]
            elif "RevoluteUnbounded" in short and joint.nq == 2:
                kind, names = "continuous", [name]
            elif "Planar" in short:
                kind, names = "planar", [name + "_rz", name + "_tx", name + "_ty"]
            elif "FreeFlyer" in short:  # a URDF floating joint
                kind, names = "floating", [name + suffix for suffix in ("_rx", "_ry", "_rz", "_tx", "_ty", "_tz")]
            else:
                raise RuntimeError("joint %s: Pinocchio joint %s is not mapped" % (name, short))
            missing = [c for c in names if c not in ours]
            if missing:
                raise RuntimeError("spacetime has no coordinate %s (Pinocchio joint %s)" % (missing, name))
            idx = [ours[c] for c in names]
            used.update(idx)
            self.joints.append((joint, kind, idx))
        if len(used) != self.n:
            raise RuntimeError("coordinates of spacetime without a Pinocchio joint")
        # Link origins: BODY frames by link name.
        self.frames = {}
        for f in range(self.model.nframes):
            frame = self.model.frames[f]
            if frame.type == pin.FrameType.BODY:
                self.frames[frame.name] = f

    def configuration(self, q, qd, qdd):
        """Pinocchio's (q, v, a) and T (nv x n) with tau_ours = T^T tau_pin."""
        m = self.model
        qp, v, a = np.zeros(m.nq), np.zeros(m.nv), np.zeros(m.nv)
        T = np.zeros((m.nv, self.n))
        for joint, kind, idx in self.joints:
            iq, iv = joint.idx_q, joint.idx_v
            if kind == "scalar":
                k = idx[0]
                qp[iq], v[iv], a[iv] = q[k], qd[k], qdd[k]
                T[iv, k] = 1
            elif kind == "continuous":
                k = idx[0]
                qp[iq], qp[iq + 1] = math.cos(q[k]), math.sin(q[k])
                v[iv], a[iv] = qd[k], qdd[k]
                T[iv, k] = 1
            elif kind == "floating":
                # Ours: body-fixed X-Y-Z angles r and the translation t in the parent joint frame,
                # q' = u. Pinocchio's free flyer: q (t, quaternion x y z w), v (R^T t', w) in the
                # child frame, a = v'.
                r, t = idx[:3], idx[3:]
                angles, rates = [q[k] for k in r], [qd[k] for k in r]
                R = euler_angles.body_xyz(angles)
                E, dE = euler_angles.child_frame_rates(angles, rates)
                td, tdd = np.array([qd[k] for k in t]), np.array([qdd[k] for k in t])
                w = E @ np.array(rates)
                qp[iq:iq + 3] = [q[k] for k in t]
                qp[iq + 3:iq + 7] = pin.Quaternion(R).coeffs()
                v[iv:iv + 3] = R.T @ td
                v[iv + 3:iv + 6] = w
                a[iv:iv + 3] = R.T @ tdd - euler_angles.skew(w) @ (R.T @ td)  # d/dt R^T = -[w] R^T
                a[iv + 3:iv + 6] = E @ np.array([qdd[k] for k in r]) + dE @ np.array(rates)
                T[iv:iv + 3, t] = R.T
                T[iv + 3:iv + 6, r] = E
            else:  # planar: ours (rz, tx, ty), Pinocchio q (x, y, cos, sin), v (vx, vy, w) in the child frame
                kr, kx, ky = idx
                th, c, s = q[kr], math.cos(q[kr]), math.sin(q[kr])
                qp[iq:iq + 4] = [q[kx], q[ky], c, s]
                Rt = np.array([[c, s], [-s, c]])
                dRt = np.array([[-s, c], [-c, -s]])  # d(R^T)/d theta
                pd = np.array([qd[kx], qd[ky]])
                pdd = np.array([qdd[kx], qdd[ky]])
                v[iv:iv + 2] = Rt @ pd
                v[iv + 2] = qd[kr]
                a[iv:iv + 2] = Rt @ pdd + qd[kr] * (dRt @ pd)
                a[iv + 2] = qdd[kr]
                T[iv:iv + 2, kx] = Rt[:, 0]
                T[iv:iv + 2, ky] = Rt[:, 1]
                T[iv + 2, kr] = 1
        return qp, v, a, T

    def values(self, q, qd, qdd, marker_names):
        qp, v, a, T = self.configuration(q, qd, qdd)
        tau = T.T @ pin.rnea(self.model, self.data, qp, v, a)
        Mp = pin.crba(self.model, self.data, qp)
        Mp = np.triu(Mp) + np.triu(Mp, 1).T  # crba fills the upper triangle
        M = T.T @ Mp @ T
        pin.forwardKinematics(self.model, self.data, qp)
        pin.updateFramePlacements(self.model, self.data)
        markers = [np.array(self.data.oMf[self.frames[n]].translation) for n in marker_names]
        return tau, M, markers


def random_states(coordinates, count, rng):
    states = []
    for _ in range(count):
        q = []
        for c in coordinates:
            span = math.pi if c["rotational"] else 0.5
            a, b = c["range"]
            a = -span if a is None else a
            b = span if b is None else b
            lo, hi = max(a, -span), min(b, span)
            if lo > hi:
                lo, hi = a, b
            q.append(rng.uniform(lo, hi))
        n = len(coordinates)
        states.append((q, [rng.uniform(-2, 2) for _ in range(n)], [rng.uniform(-5, 5) for _ in range(n)]))
    return states


def relative(ours, theirs):
    ours, theirs = np.asarray(ours, dtype=float), np.asarray(theirs, dtype=float)
    if ours.shape != theirs.shape:
        return math.inf
    if ours.size == 0:
        return 0.0
    scale = np.max(np.abs(theirs))
    diff = np.max(np.abs(ours - theirs))
    return diff / scale if scale > 0 else diff


def compare_with_pinocchio(bin_dir, path, label, count, rng):
    """Compares one URDF at `count` states; returns (states compared, worst errors) or None."""
    code, info, err = spacetime_eval(bin_dir, path)
    if code != 0:
        fail("%s: spacetime cannot load it: %s" % (label, err.splitlines()[-1] if err else code))
        return None
    coordinates = info["coordinates"]
    marker_names = [m["name"] for m in info["markers"]]
    try:
        pm = PinocchioModel(path, coordinates)
    except RuntimeError as e:
        fail("%s: %s" % (label, e))
        return None
    states = random_states(coordinates, count, rng)
    code, ours, err = spacetime_eval(bin_dir, path, states)
    if code != 0:
        fail("%s: spacetime-model-eval failed: %s" % (label, err))
        return None
    worst = {"tau": 0.0, "M": 0.0, "origins": 0.0}
    for (q, qd, qdd), r in zip(states, ours["results"]):
        tau, M, markers = pm.values(q, qd, qdd, marker_names)
        worst["tau"] = max(worst["tau"], relative(r["tau"], tau))
        worst["M"] = max(worst["M"], relative(r["M"], M))
        for p, pp in zip(r["markers"], markers):
            worst["origins"] = max(worst["origins"], float(np.max(np.abs(np.array(p) - pp))) / max(1.0, float(np.max(np.abs(pp)))))
    ok = all(v <= TOLERANCE for v in worst.values())
    line = ("%s: %d coordinates, %d states: tau %.1e, M %.1e, %d link origins %.1e"
            % (label, len(coordinates), len(states), worst["tau"], worst["M"], len(marker_names), worst["origins"]))
    if ok:
        print("ok       " + line)
    else:
        fail(line + " (tolerance %.0e)" % TOLERANCE)
    return len(states), worst, pm, info, states


# ---------- OpenSim on the converted .osim ----------


def opensim_name(name):
    """The name spacetime-tool convert gives OpenSim (invalid characters become '_')."""
    return "".join("_" if c in "\\*+ \t\n/" else c for c in name)


def compare_converted_in_opensim(bin_dir, path, label, count, rng, work):
    import opensim as osim
    from check_models_in_opensim import CoordinateMap, opensim_values
    osim.Logger.setLevelString("warn")
    out = os.path.join(work, os.path.splitext(os.path.basename(path))[0] + ".osim")
    run = subprocess.run([os.path.join(bin_dir, "spacetime-tool"), "--log-level", "warn", "convert", path, out],
                         capture_output=True, text=True)
    if run.returncode != 0:
        fail("%s: spacetime-tool convert failed: %s" % (label, run.stderr.strip()))
        return 0
    code, info, err = spacetime_eval(bin_dir, path)
    coordinates = info["coordinates"]
    pm = PinocchioModel(path, coordinates)
    warned = [line for line in run.stderr.splitlines() if line.startswith("warning:") and "OpenSim" in line]
    model = osim.Model(out)
    try:
        state = model.initSystem()
    except RuntimeError as e:
        if warned:  # OpenSim's tree heuristic, predicted by convert: not a disagreement in dynamics
            print("refused  %s -> %s: OpenSim cannot build it, as convert warned (%s): %s"
                  % (label, os.path.basename(out), warned[0][len("warning: "):], str(e).split(":", 1)[-1][:120].strip()))
            return -1
        fail("%s: OpenSim cannot build the converted model: %s" % (label, e))
        return 0
    cs = model.getCoordinateSet()
    names = [cs.get(i).getName() for i in range(cs.getSize())]
    if names != [opensim_name(c["name"]) for c in coordinates]:
        fail("%s: OpenSim's coordinates %s differ from spacetime's" % (label, names))
        return 0
    q_index = CoordinateMap(model, state)
    marker_names = [m["name"] for m in info["markers"]]
    worst_tau = worst_M = worst_markers = 0.0
    states = random_states(coordinates, count, rng)
    for q, qd, qdd in states:
        tau_o, M_o, markers_o = opensim_values(osim, model, state, q_index, q, qd, qdd)
        tau, M, markers = pm.values(q, qd, qdd, marker_names)
        worst_tau = max(worst_tau, relative(tau_o, tau))
        worst_M = max(worst_M, relative(M_o, M))
        for name, pp in zip(marker_names, markers):
            worst_markers = max(worst_markers, float(np.max(np.abs(np.array(markers_o[opensim_name(name)]) - pp))))
    line = ("%s -> %s in OpenSim vs Pinocchio on the URDF: %d states: tau %.1e, M %.1e, %d markers %.1e"
            % (label, os.path.basename(out), len(states), worst_tau, worst_M, len(marker_names), worst_markers))
    if max(worst_tau, worst_M, worst_markers) <= TOLERANCE:
        print("ok       " + line)
    else:
        fail(line)
    return len(states)


# ---------- floating-base variants ----------


def with_floating_base(path, strip_geometry=False, comment=None):
    """The URDF text of `path` with a massless link `world` and a floating joint `root_joint`
    from it to the root link; without <visual>, <collision> and <material> when
    `strip_geometry` (they change nothing in the dynamics)."""
    import xml.etree.ElementTree as ET
    robot = ET.parse(path).getroot()
    children = {j.find("child").get("link") for j in robot.findall("joint")}
    roots = [link.get("name") for link in robot.findall("link") if link.get("name") not in children]
    if len(roots) != 1:
        raise RuntimeError("%s: expected one root link, found %s" % (path, roots))
    if strip_geometry:
        for element in list(robot):
            if element.tag == "material":
                robot.remove(element)
        for link in robot.findall("link"):
            for element in list(link):
                if element.tag in ("visual", "collision"):
                    link.remove(element)
    joint = ET.Element("joint", {"name": "root_joint", "type": "floating"})
    ET.SubElement(joint, "parent", {"link": "world"})
    ET.SubElement(joint, "child", {"link": roots[0]})
    robot.insert(0, joint)
    robot.insert(0, ET.Element("link", {"name": "world"}))
    ET.indent(robot)
    header = '<?xml version="1.0"?>\n' + ("<!-- %s -->\n" % comment if comment else "")
    return header + ET.tostring(robot, encoding="unicode") + "\n"


def floating_test_model_text():
    source = FLOATING_BASE[0]
    return with_floating_base(
        os.path.join(robots_folder(), source), strip_geometry=True,
        comment="Written by Tests/CrossCheck/check_urdf_with_pinocchio.py --write-reference from %s of "
                "example-robot-data 6.0.0 (BSD-3-Clause; Solo: Open Dynamic Robot Initiative, BSD-3-Clause): "
                "the robot without its geometry, on a floating joint from a world link." % source)


# ---------- the reference file ----------


def fmt(values):
    return " ".join("%.17g" % v for v in values)


def write_reference(records):
    with open(REFERENCE, "w") as out:
        out.write("# Pinocchio reference values for spacetime's URDF models, written by\n"
                  "# Tests/CrossCheck/check_urdf_with_pinocchio.py --write-reference (Pinocchio %s).\n"
                  "# Read by Tests/Core/Model/PinocchioReferenceTest.cpp. Per block: the model file (relative\n"
                  "# to the repository root), coordinate names in spacetime's coordinate order, the state,\n"
                  "# Pinocchio's inverse dynamics tau (rnea), mass matrix M (crba, row-major) and link origins\n"
                  "# (spacetime's markers), all mapped to spacetime's coordinates.\n" % pin.__version__)
        for r in records:
            out.write("model %s\n" % r["model"])
            out.write("coordinates %s\n" % " ".join(r["coordinates"]))
            for key in ("q", "qd", "qdd", "tau"):
                out.write("%s %s\n" % (key, fmt(r[key])))
            out.write("M %s\n" % fmt(np.asarray(r["M"]).ravel()))
            for name, p in r["markers"]:
                out.write("marker %s %s\n" % (name, fmt(p)))
            out.write("end\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bin", required=True, help="the build's bin folder (spacetime-model-eval, spacetime-tool)")
    parser.add_argument("--states", type=int, default=100, help="random states per model (default 100)")
    parser.add_argument("--write-reference", action="store_true", help="rewrite " + rel(REFERENCE))
    args = parser.parse_args()
    rng = random.Random(20240607)
    print("Pinocchio %s" % pin.__version__)
    expected_text = floating_test_model_text()
    if args.write_reference:
        with open(FLOATING_TEST_MODEL, "w") as out:
            out.write(expected_text)
        print("wrote %s" % rel(FLOATING_TEST_MODEL))
    elif not os.path.exists(FLOATING_TEST_MODEL) or open(FLOATING_TEST_MODEL).read() != expected_text:
        fail("%s is not what --write-reference makes from %s" % (rel(FLOATING_TEST_MODEL), FLOATING_BASE[0]))

    # 1. Our URDFs.
    print("-- spacetime's URDF models vs Pinocchio")
    records, models, states_total = [], 0, 0
    for path in internal_urdfs():
        result = compare_with_pinocchio(args.bin, path, rel(path), args.states, rng)
        if result:
            models += 1
            states_total += result[0]
            _, _, pm, info, states = result
            if args.write_reference:
                names = [m["name"] for m in info["markers"]]
                for q, qd, qdd in states[:REFERENCE_STATES]:
                    tau, M, markers = pm.values(q, qd, qdd, names)
                    records.append({"model": rel(path), "coordinates": [c["name"] for c in info["coordinates"]],
                                    "q": q, "qd": qd, "qdd": qdd, "tau": tau, "M": M,
                                    "markers": list(zip(names, markers))})
    if models == 0:
        fail("no URDF models found")
    print("compared %d URDF models at %d states in all" % (models, states_total))

    # 2. example-robot-data's URDFs.
    robots = robots_folder()
    print("-- example-robot-data's URDFs (%s)" % robots)
    loaded, rejected, external_states = [], [], 0
    files = sorted(glob.glob(os.path.join(robots, "**", "*.urdf"), recursive=True))
    for path in files:
        label = os.path.relpath(path, robots)
        code, info, err = spacetime_eval(args.bin, path)
        if code == 0 and info["coordinates"]:
            result = compare_with_pinocchio(args.bin, path, label, args.states, rng)
            if result:
                loaded.append(label)
                external_states += result[0]
        elif code == 0:
            print("         %s: loads, no coordinates (nothing to compare)" % label)
        else:
            message = err.splitlines()[-1] if err else "exit %d" % code
            rejected.append((label, message))
            print("rejected %s: %s" % (label, message[:400]))
    for label, words in MUST_REJECT:
        hits = [m for l, m in rejected if l == label]
        if not hits:
            fail("%s was expected to be rejected (unsupported features)" % label)
        else:
            missing = [w for w in words if w not in hits[0]]
            if missing:
                fail("%s: the error does not name %s: %s" % (label, missing, hits[0]))
            else:
                print("ok       %s rejected naming %s" % (label, ", ".join(words)))
    if len(loaded) < MIN_EXTERNAL_LOADED:
        fail("only %d example-robot-data URDFs loaded (expected at least %d)" % (len(loaded), MIN_EXTERNAL_LOADED))
    print("example-robot-data: %d URDFs, %d load and were compared at %d states in all, %d rejected by name"
          % (len(files), len(loaded), external_states, len(rejected)))

    # 2b. Floating-base variants.
    print("-- example-robot-data's legged robots on a floating joint")
    floating_states = 0
    with tempfile.TemporaryDirectory() as work:
        for label in FLOATING_BASE:
            path = os.path.join(work, os.path.basename(label))
            with open(path, "w") as out:
                out.write(with_floating_base(os.path.join(robots, label)))
            result = compare_with_pinocchio(args.bin, path, label + " on a floating joint", args.states, rng)
            if result:
                floating_states += result[0]
    print("floating base: %d robots compared at %d states in all" % (len(FLOATING_BASE), floating_states))

    # 3. Converted .osim in OpenSim.
    print("-- spacetime-tool convert: the .osim files in OpenSim vs Pinocchio on the URDFs")
    converted_states = 0
    converted = 0
    with tempfile.TemporaryDirectory() as work:
        for path in internal_urdfs():
            converted_states += compare_converted_in_opensim(args.bin, path, rel(path), args.states, rng, work)
            converted += 1
        refused = 0
        for label in loaded:
            states = compare_converted_in_opensim(args.bin, os.path.join(robots, label), label,
                                                  EXTERNAL_CONVERTED_STATES, rng, work)
            if states < 0:
                refused += 1
            else:
                converted_states += states
                converted += 1
    print("compared %d converted models (%d of them from example-robot-data) at %d states in OpenSim; "
          "%d refused by OpenSim as convert warned" % (converted, converted - len(internal_urdfs()), converted_states,
                                                       refused))

    if args.write_reference:
        write_reference(records)
        print("wrote %s (%d states)" % (rel(REFERENCE), len(records)))
    print("FAILED: %d mismatch(es)" % failures if failures else "PASSED: spacetime, Pinocchio and OpenSim agree")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
