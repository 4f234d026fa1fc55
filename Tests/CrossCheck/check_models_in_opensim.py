#!/usr/bin/env python3
"""Cross-checks spacetime's model files in OpenSim itself (optional; not part of the core build).

For every shipped model (Models/*.osim) and the test models Tests/Core/Model/data/conventions.osim
and free_and_ball.osim (FreeJoint, BallJoint), this script
  1. loads it with opensim.Model(path) and calls initSystem() (so every model file is proven to
     load unchanged in OpenSim 4.x),
  2. checks OpenSim's coordinate order against the file's joint order,
  3. computes, at a few fixed pseudo-random states, OpenSim's inverse dynamics
     (InverseDynamicsSolver: M qdd + C - G), mass matrix (calcM) and marker positions, in
     coordinate order and in spacetime's speeds (the coordinates' derivatives: OpenSim's speeds
     for BallJoint and FreeJoint angles are the angular velocity in the parent frame, mapped
     exactly by euler_angles.py),
  4. compares them with the closed-form formulas the model files claim (point-mass pendulums,
     particle, sliding blocks), and
  5. compares them with the stored reference values Tests/Core/Model/data/opensim_reference.txt,
     which the C++ test OpenSimReference.* compares with spacetime's own Model. Together:
     OpenSim == reference == spacetime.

Usage:
  python3 -m venv /tmp/osimvenv && /tmp/osimvenv/bin/pip install opensim
  /tmp/osimvenv/bin/python Tests/CrossCheck/check_models_in_opensim.py            # check
  /tmp/osimvenv/bin/python Tests/CrossCheck/check_models_in_opensim.py --write-reference

Prints what it compared; exits 0 when everything agrees, 1 on a mismatch, 2 when OpenSim is not
installed.
"""
import argparse
import math
import os
import random
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import euler_angles  # noqa: E402 (next to this script)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REFERENCE = os.path.join(ROOT, "Tests", "Core", "Model", "data", "opensim_reference.txt")
TOLERANCE = 1e-9
G = 9.81

# ---------- closed forms (same formulas as Tests/Core/Model/ModelTest.cpp) ----------


def double_pendulum(q, qd, qdd):
    """Point-mass two-link arm, m1 = m2 = 1 kg, L1 = L2 = 1 m, angles from +x, gravity -g y."""
    c1, s2, c2 = math.cos(q[0]), math.sin(q[1]), math.cos(q[1])
    c12 = math.cos(q[0] + q[1])
    M = [[3 + 2 * c2, 1 + c2], [1 + c2, 1.0]]
    coriolis = [-s2 * (2 * qd[0] * qd[1] + qd[1] ** 2), s2 * qd[0] ** 2]
    gravity = [2 * G * c1 + G * c12, G * c12]
    tau = [sum(M[i][j] * qdd[j] for j in range(2)) + coriolis[i] + gravity[i] for i in range(2)]
    markers = {
        "elbow_point": [math.cos(q[0]), math.sin(q[0]), 0.0],
        "tip": [math.cos(q[0]) + c12, math.sin(q[0]) + math.sin(q[0] + q[1]), 0.0],
    }
    return tau, M, markers


def pendulum(q, qd, qdd):
    return ([qdd[0] + G * math.cos(q[0])], [[1.0]],
            {"tip": [math.cos(q[0]), math.sin(q[0]), 0.0]})


def particle(q, qd, qdd):
    return [qdd[0], qdd[1] + G], [[1.0, 0.0], [0.0, 1.0]], {"particle_point": [q[0], q[1], 0.0]}


def sliding_mass(q, qd, qdd):
    return [2 * qdd[0]], [[2.0]], {"block_center": [q[0], 0.0, 0.0]}


def block(q, qd, qdd):
    return [qdd[0]], [[1.0]], {"block_center": [q[0], 0.0, 0.0]}


def cartpole(q, qd, qdd):
    """Cart M = 1 kg on x, point mass m = 0.5 kg on a massless L = 0.5 m pole, angle from +x."""
    M, m, L = 1.0, 0.5, 0.5
    s, c = math.sin(q[1]), math.cos(q[1])
    mass = [[M + m, -m * L * s], [-m * L * s, m * L * L]]
    tau = [(M + m) * qdd[0] - m * L * s * qdd[1] - m * L * c * qd[1] ** 2,
           -m * L * s * qdd[0] + m * L * L * qdd[1] + m * G * L * c]
    return tau, mass, {"tip": [q[0] + L * c, L * s, 0.0]}


# (path relative to the repository root, coordinates in file order, closed form or None)
CASES = [
    ("Models/double_pendulum.osim", ["q1", "q2"], double_pendulum),
    ("Models/pendulum.osim", ["q"], pendulum),
    ("Models/particle.osim", ["tx", "ty"], particle),
    ("Models/sliding_mass.osim", ["x"], sliding_mass),
    ("Models/block.osim", ["x"], block),
    ("Tests/Core/Model/data/conventions.osim",
     ["slide_x", "base_rz", "base_tx", "base_ty", "arm_q"], None),
    ("Models/luxo.osim", ["base_rz", "base_tx", "base_ty", "q_lower", "q_upper", "q_head"], None),
    ("Tests/Core/Model/data/free_and_ball.osim",
     ["base_rx", "base_ry", "base_rz", "base_tx", "base_ty", "base_tz", "shoulder_rx", "shoulder_ry", "shoulder_rz",
      "wrist_rx", "wrist_ry", "wrist_rz", "hand_q", "load_rx", "load_ry", "load_rz", "load_tx", "load_ty", "load_tz",
      "tail_rz", "tail_tx", "tail_ty"], None),
    ("Models/luxo_heavy_base.osim", ["base_rz", "base_tx", "base_ty", "q_lower", "q_upper", "q_head"], None),
    ("Models/cartpole.osim", ["x", "theta"], cartpole),
    ("Models/human2d.osim", ["pelvis_tilt", "pelvis_tx", "pelvis_ty", "hip_flexion_r", "knee_angle_r",
                             "ankle_angle_r", "hip_flexion_l", "knee_angle_l", "ankle_angle_l"], None),
]
STATES_PER_MODEL = 3

# ---------- OpenSim side ----------


class CoordinateMap:
    """Where each coordinate (OpenSim's coordinate order) sits in Simbody's state, and which of
    them are the Euler angles of a BallJoint or FreeJoint, whose OpenSim speeds are the angular
    velocity in the parent frame rather than the angles' derivatives (see euler_angles.py)."""

    def __init__(self, model, state):
        self.q_index = simbody_q_index(model, state)
        self.u_index = simbody_u_index(model, state)
        coordinates = model.getCoordinateSet()
        position = {coordinates.get(i).getName(): i for i in range(coordinates.getSize())}
        self.euler = []  # index triples (coordinate order) of the three angles of such a joint
        joints = model.getJointSet()
        for j in range(joints.getSize()):
            joint = joints.get(j)
            if joint.getConcreteClassName() in ("BallJoint", "FreeJoint"):
                self.euler.append([position[joint.get_coordinates(k).getName()] for k in range(3)])

    def speeds(self, q, qd, qdd):
        """OpenSim's u and u' for (q, q', q''), and T with u = T q' (so tau = T^T tau_OpenSim)."""
        n = len(q)
        T = np.eye(n)
        u, udot = np.array(qd, dtype=float), np.array(qdd, dtype=float)
        for idx in self.euler:
            angles, rates = [q[k] for k in idx], [qd[k] for k in idx]
            W, dW = euler_angles.parent_frame_rates(angles, rates)
            u[idx] = W @ np.array(rates)
            udot[idx] = W @ np.array([qdd[k] for k in idx]) + dW @ np.array(rates)
            T[np.ix_(idx, idx)] = W
        return u, udot, T


def opensim_values(osim, model, state, index, q, qd, qdd):
    """OpenSim's tau, M (coordinate order) and marker positions at (q, qd, qdd), in spacetime's
    coordinates' derivatives (mapped from OpenSim's speeds by `index`, a CoordinateMap)."""
    coordinates = model.getCoordinateSet()
    n = coordinates.getSize()
    u, udot_ours, T = index.speeds(q, qd, qdd)
    for i in range(n):
        coordinates.get(i).setValue(state, q[i], False)
        coordinates.get(i).setSpeedValue(state, u[i])
    model.realizeVelocity(state)
    udot = osim.Vector(state.getNU(), 0.0)
    for i in range(n):
        udot.set(index.u_index[i], udot_ours[i])
    residual = osim.InverseDynamicsSolver(model).solve(state, udot)
    tau = T.T @ np.array([residual.get(index.u_index[i]) for i in range(n)])
    mass = osim.Matrix()
    model.getMatterSubsystem().calcM(state, mass)
    M = T.T @ np.array([[mass.get(index.u_index[i], index.u_index[j]) for j in range(n)] for i in range(n)]) @ T
    markers = {}
    marker_set = model.getMarkerSet()
    for k in range(marker_set.getSize()):
        p = marker_set.get(k).getLocationInGround(state)
        markers[marker_set.get(k).getName()] = [p.get(0), p.get(1), p.get(2)]
    return list(tau), [list(row) for row in M], markers


def simbody_q_index(model, state):
    """Index into State.getQ() of each coordinate (q' = u for the joints used here)."""
    coordinates = model.getCoordinateSet()
    nq = state.getNQ()
    index = []
    for i in range(coordinates.getSize()):
        for k in range(nq):
            state.updQ().set(k, 0.0)
        coordinates.get(i).setValue(state, 1.0, False)
        hits = [k for k in range(nq) if state.getQ().get(k) == 1.0]
        if len(hits) != 1:
            raise RuntimeError("cannot locate coordinate %s in the Simbody state" % coordinates.get(i).getName())
        index.append(hits[0])
    return index


def simbody_u_index(model, state):
    """Index into State.getU() of each coordinate's speed (differs from its q index after a
    FreeJoint or BallJoint: their mobilizers keep a fourth q slot for a quaternion)."""
    coordinates = model.getCoordinateSet()
    nu = state.getNU()
    index = []
    for i in range(coordinates.getSize()):
        for k in range(nu):
            state.updU().set(k, 0.0)
        coordinates.get(i).setSpeedValue(state, 1.0)
        hits = [k for k in range(nu) if state.getU().get(k) == 1.0]
        if len(hits) != 1:
            raise RuntimeError("cannot locate the speed of coordinate %s in the Simbody state"
                               % coordinates.get(i).getName())
        index.append(hits[0])
    return index


# ---------- reference file ----------


def fmt(values):
    return " ".join("%.17g" % v for v in values)


def write_reference(records):
    with open(REFERENCE, "w") as out:
        out.write("# OpenSim reference values for spacetime's models, written by\n"
                  "# Tests/CrossCheck/check_models_in_opensim.py --write-reference (%s).\n"
                  "# Read by Tests/Core/Model/OpenSimReferenceTest.cpp. Per block: the model file\n"
                  "# (relative to the repository root), coordinate names in coordinate order, the state,\n"
                  "# OpenSim's inverse dynamics tau, its mass matrix M (row-major) and marker positions. For\n"
                  "# BallJoint and FreeJoint angles, whose OpenSim speeds are the angular velocity in the parent\n"
                  "# frame (u = W q'), mapped to the angles' derivatives: tau = W^T tau_OpenSim, M = W^T M W.\n"
                  % osim_version)
        for r in records:
            out.write("model %s\n" % r["model"])
            out.write("coordinates %s\n" % " ".join(r["coordinates"]))
            for key in ("q", "qd", "qdd", "tau"):
                out.write("%s %s\n" % (key, fmt(r[key])))
            out.write("M %s\n" % fmt([v for row in r["M"] for v in row]))
            for name in sorted(r["markers"]):
                out.write("marker %s %s\n" % (name, fmt(r["markers"][name])))
            out.write("end\n")


def read_reference():
    records, current = [], None
    with open(REFERENCE) as f:
        for line in f:
            words = line.split()
            if not words or words[0].startswith("#"):
                continue
            key = words[0]
            if key == "model":
                current = {"model": words[1], "markers": {}}
            elif key == "coordinates":
                current["coordinates"] = words[1:]
            elif key in ("q", "qd", "qdd", "tau", "M"):
                current[key] = [float(w) for w in words[1:]]
            elif key == "marker":
                current["markers"][words[1]] = [float(w) for w in words[2:]]
            elif key == "end":
                records.append(current)
    return records


# ---------- comparison ----------
failures = 0


def compare(what, ours, theirs):
    global failures
    worst = max((abs(a - b) / max(1.0, abs(b)) for a, b in zip(ours, theirs)), default=0.0)
    ok = len(ours) == len(theirs) and worst <= TOLERANCE
    if not ok:
        failures += 1
    print("  %-58s %s (max rel. diff %.1e)" % (what, "ok" if ok else "MISMATCH", worst))
    if not ok:
        print("    OpenSim:  %s\n    expected: %s" % (fmt(ours), fmt(theirs)))


def main():
    global osim_version
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--write-reference", action="store_true",
                        help="rewrite Tests/Core/Model/data/opensim_reference.txt from OpenSim's values")
    args = parser.parse_args()
    try:
        import opensim as osim
    except ImportError:
        print("OpenSim is not installed (python3 -m venv /tmp/osimvenv && /tmp/osimvenv/bin/pip install opensim)")
        return 2
    osim.Logger.setLevelString("warn")
    osim_version = "OpenSim " + osim.GetVersion()
    print("Using %s" % osim_version)
    rng = random.Random(20240601)
    records = []
    for path, expected_coordinates, closed_form in CASES:
        print("%s" % path)
        model = osim.Model(os.path.join(ROOT, path))
        state = model.initSystem()
        coordinates = model.getCoordinateSet()
        names = [coordinates.get(i).getName() for i in range(coordinates.getSize())]
        global failures
        if names != expected_coordinates:
            failures += 1
            print("  coordinate order MISMATCH: OpenSim %s, file %s" % (names, expected_coordinates))
            continue
        print("  loads and initSystem()s; coordinates in file order: %s" % " ".join(names))
        q_index = CoordinateMap(model, state)
        n = len(names)
        for k in range(STATES_PER_MODEL):
            q = [rng.uniform(-1.5, 1.5) for _ in range(n)]
            qd = [rng.uniform(-2, 2) for _ in range(n)]
            qdd = [rng.uniform(-5, 5) for _ in range(n)]
            tau, M, markers = opensim_values(osim, model, state, q_index, q, qd, qdd)
            records.append({"model": path, "coordinates": names, "q": q, "qd": qd, "qdd": qdd,
                            "tau": tau, "M": M, "markers": markers})
            if closed_form:
                tau_c, M_c, markers_c = closed_form(q, qd, qdd)
                compare("state %d: inverse dynamics vs closed form" % k, tau, tau_c)
                compare("state %d: mass matrix vs closed form" % k,
                        [v for row in M for v in row], [v for row in M_c for v in row])
                for name, p in sorted(markers_c.items()):
                    compare("state %d: marker %s vs closed form" % (k, name), markers[name], p)
    # Every shipped .osim is one of CASES (a new model must be added there, and to the reference).
    import glob
    listed = {path for path, _, _ in CASES}
    for path in sorted(glob.glob(os.path.join(ROOT, "Models", "*.osim"))):
        if os.path.relpath(path, ROOT) not in listed:
            failures += 1
            print("MISSING %s is not in CASES of this script" % os.path.relpath(path, ROOT))
    print("loaded %d models in OpenSim, compared %d states" % (len(CASES), len(records)))
    if args.write_reference:
        write_reference(records)
        print("wrote %s (%d states)" % (REFERENCE, len(records)))
    elif not os.path.exists(REFERENCE):
        print("no reference file %s (run with --write-reference)" % REFERENCE)
        failures += 1
    else:
        stored = read_reference()
        print("stored reference values (%s), which spacetime's C++ tests compare with its Model:" % REFERENCE)
        if len(stored) != len(records):
            failures += 1
            print("  MISMATCH: %d stored states, %d computed" % (len(stored), len(records)))
        for k, (s, r) in enumerate(zip(stored, records)):
            label = "%s state %d" % (os.path.basename(r["model"]), k % STATES_PER_MODEL)
            if s["model"] != r["model"] or s["coordinates"] != r["coordinates"]:
                failures += 1
                print("  %s: MISMATCH in model or coordinates" % label)
                continue
            compare(label + ": state", s["q"] + s["qd"] + s["qdd"], r["q"] + r["qd"] + r["qdd"])
            compare(label + ": inverse dynamics", r["tau"], s["tau"])
            compare(label + ": mass matrix", [v for row in r["M"] for v in row], s["M"])
            for name in sorted(r["markers"]):
                compare(label + ": marker " + name, r["markers"][name], s["markers"].get(name, []))
    print("%s: %d mismatches" % ("FAILED" if failures else "OK", failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
