"""The results report: ``python -m spacetime.report RESULTS_DIR`` writes ``RESULTS_DIR/report.html``.

One self-contained HTML file (no network: plots are base64 PNG images drawn by matplotlib, the
script and its data are inline) showing what a run of ``spacetime-tool`` (or
``SpacetimeTool.run``) wrote into its results folder:

- the summary (status, objective and its breakdown, iterations, the verifier's verdict);
- plots of the coordinates, the generalized forces, the contact forces (when the setup has
  contact), the convergence history (history.csv) and the verifier's deviation over time
  (verification.sto: |solution q - replayed q| per coordinate, with the tolerance);
- the backward error over time as a share of the weight, with max_backward_error and the verdict;
- for a walk of a gait model (OpenSim's names hip_flexion_r, knee_angle_r, ankle_angle_r, and
  right-foot markers ending in _r): the right side's angles and ground force over the percent of
  the cycle, beside a reference stride when ``--gait-reference`` gives one;
- an animation of the model as a stick figure, drawn from the body frames, the joints and the
  markers (positions computed with the model bindings), projected on the vertical plane of the
  motion, with play/pause, a speed choice and a time slider; contact forces are drawn as arrows.

The model is the one summary.json names (``--model`` overrides it).
"""
import argparse
import base64
import csv
import io
import json
import os
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from . import Model, marker_force_column, read_sto  # noqa: E402

FRAMES_PER_SECOND = 30
MAX_FRAMES = 900


# ---- Reading the results folder --------------------------------------------------------------------

def read_history(path):
    """history.csv as {column: NumPy array} (empty dict when the file has no rows)."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return {}
    return {key: np.array([float(r[key]) for r in rows]) for key in rows[0]}


def columns_with_suffix(trajectory, suffix):
    """[(label, column)] for the labels ending with `suffix`, in file order."""
    return [(label, trajectory.column(label)) for label in trajectory.labels if label.endswith(suffix)]


def coordinate_name(label):
    """'/jointset/shoulder/q1/value' -> 'q1'."""
    parts = label.strip("/").split("/")
    return parts[-2] if len(parts) >= 2 else label


# ---- Plots --------------------------------------------------------------------------------------------

def figure_to_png(fig):
    """The figure as base64 PNG text (and closes it)."""
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=100, bbox_inches="tight")
    plt.close(fig)
    return base64.b64encode(buffer.getvalue()).decode("ascii")


def plot_coordinates(solution, rotational):
    labels = columns_with_suffix(solution, "/value")
    groups = [("rad", [(l, c) for l, c in labels if rotational.get(l[: -len("/value")], True)]),
              ("m", [(l, c) for l, c in labels if not rotational.get(l[: -len("/value")], True)])]
    groups = [g for g in groups if g[1]]
    fig, axes = plt.subplots(len(groups), 1, figsize=(8, 2.8 * len(groups)), sharex=True, squeeze=False)
    for ax, (unit, columns) in zip(axes[:, 0], groups):
        for label, column in columns:
            ax.plot(solution.times, column, label=coordinate_name(label))
        ax.set_ylabel(f"value ({unit})")
        ax.legend(loc="best", fontsize="small")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time (s)")
    axes[0, 0].set_title("Coordinates")
    return figure_to_png(fig)


def plot_lines(times, lines, title, ylabel, legend_size="small"):
    """One plot of [(legend label, values over `times`)]."""
    fig, ax = plt.subplots(figsize=(8, 3.2))
    for label, values in lines:
        ax.plot(times, values, label=label)
    ax.set_title(title)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.legend(loc="best", fontsize=legend_size)
    ax.grid(alpha=0.3)
    return figure_to_png(fig)


def plot_generalized_forces(solution, rotational):
    lines = []
    for label, column in columns_with_suffix(solution, "/generalized_force"):
        unit = "N m" if rotational.get(label[: -len("/generalized_force")], True) else "N"
        lines.append((f"{coordinate_name(label)} ({unit})", column))
    return plot_lines(solution.times, lines, "Generalized forces (inverse dynamics of the motion)", "tau (N m or N)")


def marker_force_labels(solution):
    """The solution's marker force columns (SolutionColumns.h: <group>/<marker>/force_<axis>)."""
    return [label for label in solution.labels if marker_force_column(label) is not None]


def plot_contact_forces(solution):
    # Components that stay zero (out of the plane of a planar model) are left out; each line is
    # named by the group's last segment (the constraint), the marker and the axis.
    lines = [("/".join(label.split("/")[-3:]), solution.column(label)) for label in marker_force_labels(solution)
             if np.any(solution.column(label) != 0)]
    return plot_lines(solution.times, lines, "Contact forces (ground frame)", "force (N)", "x-small")


GAIT_ANGLES = [("hip_flexion_r", "hip flexion", 1), ("knee_angle_r", "knee flexion", -1),
               ("ankle_angle_r", "ankle dorsiflexion", 1)]


def gait_columns(solution):
    """The right leg's angle columns and right-foot force columns of a gait model (OpenSim's gait
    names: hip_flexion_r, knee_angle_r with flexion negative, ankle_angle_r; markers ending in _r),
    or None when the solution is not a walk of such a model."""
    angles = {}
    for label in solution.labels:
        if label.endswith("/value") and coordinate_name(label) in {name for name, _, _ in GAIT_ANGLES}:
            angles[coordinate_name(label)] = label
    forces = [label for label in marker_force_labels(solution)
              if marker_force_column(label)["marker"].endswith("_r") and marker_force_column(label)["axis"] in (0, 1)]
    if len(angles) < len(GAIT_ANGLES) or not forces:
        return None
    return angles, forces


def read_gait_reference(path):
    """A reference stride (Tests/data/winter2009_walking_stride.csv's columns: percent, ankle_deg,
    knee_deg, hip_deg, grf_x_N, grf_y_N; '#' comments, whose 'Body mass M kg' gives the weight)."""
    mass = None
    rows = []
    with open(path) as f:
        for number, line in enumerate(f, start=1):
            try:
                if line.startswith("#"):
                    words = line.replace(",", " ").split()
                    if "Body" in words and "mass" in words:
                        mass = float(words[words.index("mass") + 1])
                    continue
                if line.strip() and not line.startswith("percent"):
                    values = [float(v) for v in line.split(",")]
                    if len(values) != 6:
                        raise ValueError(f"{len(values)} values")
                    rows.append(values)
            except (ValueError, IndexError) as e:
                raise ValueError(f"{path}:{number}: expected 6 numbers (percent, ankle_deg, knee_deg, hip_deg, "
                                 f"grf_x_N, grf_y_N) or a '# ... Body mass M kg' comment: {e}") from None
    if mass is None or not rows:
        raise ValueError(f"{path}: expected a '# ... Body mass M kg' comment and rows of percent,ankle_deg,knee_deg,"
                         f"hip_deg,grf_x_N,grf_y_N")
    data = np.array(rows)
    weight = mass * 9.81
    return {"percent": data[:, 0], "ankle dorsiflexion": data[:, 1], "knee flexion": data[:, 2],
            "hip flexion": data[:, 3], "fore-aft force": data[:, 4] / weight, "vertical force": data[:, 5] / weight}


def plot_gait(solution, columns, weight, reference=None):
    """The right side over the percent of the cycle (the solution's time range): hip, knee and ankle
    angles in degrees and the right foot's ground force in body weights, beside a reference stride."""
    angles, forces = columns
    times = np.asarray(solution.times)
    percent = 100 * (times - times[0]) / (times[-1] - times[0])
    curves = [(title, sign * np.degrees(solution.column(angles[name])), "degrees") for name, title, sign in GAIT_ANGLES]
    for axis, title in ((1, "vertical force"), (0, "fore-aft force")):
        total = np.zeros(len(times))
        for label in forces:
            if marker_force_column(label)["axis"] == axis:
                total += np.asarray(solution.column(label))
        curves.append((title, total / weight, "body weights"))
    fig, axes = plt.subplots(2, 3, figsize=(11, 5.5), squeeze=False)
    for ax, (title, values, unit) in zip(axes.flat, curves):
        ax.plot(percent, values, label="this walk")
        if reference is not None:
            ax.plot(reference["percent"], reference[title], "k--", label="reference stride")
        ax.set_title(title, fontsize="medium")
        ax.set_xlabel("% of the cycle")
        ax.set_ylabel(unit)
        ax.grid(alpha=0.3)
    axes.flat[0].legend(loc="best", fontsize="small")
    axes.flat[-1].axis("off")
    fig.suptitle("Gait: the right side over the cycle")
    fig.tight_layout()
    return figure_to_png(fig)


def plot_history(history):
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    top.plot(history["iteration"], history["objective"], marker=".", color="C0")
    top.set_ylabel("objective")
    top.set_title("Convergence (history.csv)")
    top.grid(alpha=0.3)
    floor = 1e-300  # zeros would vanish from a log axis
    bottom.semilogy(history["iteration"], np.maximum(history["primal_infeasibility"], floor), marker=".",
                    label="primal infeasibility")
    bottom.semilogy(history["iteration"], np.maximum(history["dual_infeasibility"], floor), marker=".",
                    label="dual infeasibility")
    bottom.set_xlabel("iteration")
    bottom.legend(loc="best", fontsize="small")
    bottom.grid(alpha=0.3)
    return figure_to_png(fig)


def semilogy_over_time(times, curves, limit, limit_label, title, ylabel):
    """One log-scale plot over time: (values, label, colour) curves and a dashed limit line."""
    fig, ax = plt.subplots(figsize=(8, 3.2))
    for values, label, color in curves:
        ax.semilogy(times, np.maximum(values, 1e-16), label=label, color=color)  # zeros would vanish
    if limit:
        ax.axhline(limit, color="k", linestyle="--", linewidth=1, label=limit_label)
    ax.set_title(title)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.legend(loc="best", fontsize="small")
    ax.grid(alpha=0.3, which="both")
    return figure_to_png(fig)


def plot_verification(verification, tolerance):
    curves = []
    for label in verification.labels:
        if label.endswith("/replayed_value"):
            stem = label[: -len("/replayed_value")]
            deviation = np.abs(verification.column(stem + "/value") - verification.column(label))
            curves.append((deviation, coordinate_name(stem + "/x"), None))
    return semilogy_over_time(verification.times, curves, tolerance, f"tolerance {tolerance:g}" if tolerance else "",
                              "Forward-dynamics replay: |solution q - replayed q|", "deviation (rad or m)")


def plot_backward_error(verification, max_share, passed):
    """The backward error over time: the largest generalized force the motion lacks, each
    coordinate's as a share of its scale (M g unactuated, the largest actuated force actuated)."""
    share = 100 * np.asarray(verification.column("backward_error_share"), dtype=float)
    return semilogy_over_time(verification.times, [(share, "force the motion lacks", "C0" if passed else "C3")],
                              100 * max_share if max_share else None,
                              f"max_backward_error {100 * max_share:g}%" if max_share else "",
                              "Backward error: " + ("passed" if passed else "failed"),
                              "% of its scale (M g or largest actuated force)")


def plot_mesh(final_mesh, residual_tolerance, defect_tolerance):
    """The refined mesh: each interval's length, and its errors against the tolerances."""
    knots = np.asarray(final_mesh["knots"], dtype=float)
    lengths = np.diff(knots)
    floor = 1e-16  # zeros would vanish from a log axis
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    top.stairs(lengths, knots, color="C0")
    top.set_yscale("log")
    top.set_ylabel("interval length (s)")
    top.set_title(f"Refined mesh: {len(lengths)} intervals")
    top.grid(alpha=0.3, which="both")
    for key, label, tolerance, color in (("max_residual_share", "residual", residual_tolerance, "C1"),
                                         ("max_kinematic_defect_share", "kinematic defect", defect_tolerance, "C2")):
        values = np.array([np.nan if v is None else v for v in final_mesh[key]], dtype=float)
        bottom.stairs(np.maximum(values, floor), knots, color=color, label=label)
        if tolerance:
            bottom.axhline(tolerance, color=color, linestyle="--", linewidth=1, label=f"{label} tolerance {tolerance:g}")
    bottom.set_yscale("log")
    bottom.set_xlabel("time (s)")
    bottom.set_ylabel("share of the scale (M g)")
    bottom.legend(loc="best", fontsize="small")
    bottom.grid(alpha=0.3, which="both")
    return figure_to_png(fig)


# ---- The stick figure -------------------------------------------------------------------------------

def stick_figure(model, solution, fps=FRAMES_PER_SECOND):
    """Frames of the model drawn as a stick figure, projected on the vertical plane of the motion.

    Each body is drawn as segments from the point where it hangs on its parent (the joint frame)
    to its other points of interest: its origin, the joints of its children, its markers; a body
    whose points all coincide (a cart on a slider, its pole hinged at its origin) is drawn as a
    block there. Returns a dict for the page's script: times, points per frame (2D), segments
    (point index pairs), block, marker and pivot point indices, contact force arrows per frame, the
    drawing bounds.
    """
    t = solution.times
    num_frames = int(min(MAX_FRAMES, max(2, round((t[-1] - t[0]) * fps) + 1)))
    frame_times = np.linspace(t[0], t[-1], num_frames)
    coordinates = model.coordinates
    q_columns = []
    for c in coordinates:
        label = c.path + "/value"
        q_columns.append(np.interp(frame_times, t, solution.column(label)) if solution.has_column(label)
                         else np.full(num_frames, c.default_value))
    Q = np.array(q_columns).T  # frames x coordinates

    bodies = model.body_names
    joints = model.joints
    # Points of interest: (body or "ground", location in its frame); segment pairs between them.
    points, segments, pivots, blocks = [], [], [], []

    def point(body, location):
        location = tuple(float(v) for v in location)
        for i, p in enumerate(points):
            if p[0] == body and np.allclose(p[1], location, atol=1e-12):
                return i
        points.append((body, location))
        return len(points) - 1

    for body in bodies:
        attach = next((point(j["child_body"], j["child_location"]) for j in joints if j["child_body"] == body),
                      point(body, (0, 0, 0)))
        others = [point(body, (0, 0, 0))]
        others += [point(body, j["parent_location"]) for j in joints if j["parent_body"] == body]
        others += [point(body, m.location) for m in model.markers if m.body == body]
        for other in others:
            if other != attach and (attach, other) not in segments:
                segments.append((attach, other))
        if all(other == attach for other in others):
            blocks.append(attach)
    for j in joints:  # fixed pivots (a floating base's planar or free joint has none)
        if j["parent_body"] == "ground" and j["type"] in ("pin", "slider", "weld"):
            pivots.append(point("ground", j["parent_location"]))
    marker_points = [point(m.body, m.location) for m in model.markers]

    # Positions in ground over the frames.
    body_index = {name: i for i, name in enumerate(bodies)}
    positions = np.zeros((num_frames, len(points), 3))
    for f in range(num_frames):
        poses = [model.body_pose(Q[f], b) for b in range(len(bodies))]
        for i, (body, location) in enumerate(points):
            if body == "ground":
                positions[f, i] = location
            else:
                p, R = poses[body_index[body]]
                positions[f, i] = p + R @ np.array(location)

    # The drawing plane: vertical = against gravity; horizontal = the other ground axis along
    # which the figure moves or extends most.
    gravity = np.array(model.gravity)
    up = int(np.argmax(np.abs(gravity))) if np.linalg.norm(gravity) > 0 else 1
    up_sign = -np.sign(gravity[up]) if gravity[up] != 0 else 1.0
    others = [a for a in range(3) if a != up]
    extents = [np.ptp(positions[:, :, a]) for a in others]
    across = others[int(np.argmax(extents))]
    plane = np.stack([positions[:, :, across], up_sign * positions[:, :, up]], axis=2)  # frames x points x 2

    # Contact forces at their markers, projected the same way.
    arrows = []
    marker_names = [m.name for m in model.markers]
    axis_names = "xyz"
    for label in marker_force_labels(solution):
        if not label.endswith("/force_" + axis_names[across]):
            continue
        stem = label[: -len("/force_" + axis_names[across])]
        marker = stem.split("/")[-1]
        vertical_label = stem + "/force_" + axis_names[up]
        if marker not in marker_names or not solution.has_column(vertical_label):
            continue
        fx = np.interp(frame_times, t, solution.column(label))
        fy = up_sign * np.interp(frame_times, t, solution.column(vertical_label))
        arrows.append({"point": marker_points[marker_names.index(marker)],
                       "force": np.round(np.stack([fx, fy], axis=1), 6).tolist()})
    max_force = max([float(np.max(np.hypot(*np.array(a["force"]).T))) for a in arrows] + [0.0])

    low = plane.reshape(-1, 2).min(axis=0)
    high = plane.reshape(-1, 2).max(axis=0)
    if arrows:
        low[1] = min(low[1], 0.0)  # the ground is in view
    return {
        "times": np.round(frame_times, 9).tolist(),
        "points": np.round(plane, 6).tolist(),
        "segments": segments,
        "blocks": blocks,
        "markers": marker_points,
        "marker_names": marker_names,
        "pivots": pivots,
        "arrows": arrows,
        "max_force": max_force,
        "ground": bool(arrows),
        "bounds": [float(low[0]), float(low[1]), float(high[0]), float(high[1])],
        "axes": [axis_names[across], axis_names[up]],
    }


# ---- The page ------------------------------------------------------------------------------------------

PAGE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>spacetime report: {title}</title>
<script>
// First of all: record any error of the page (read back by tests through data-errors).
window.spacetimeErrors = [];
window.addEventListener("error", function (e) {{
  window.spacetimeErrors.push(String(e.message));
  document.documentElement.setAttribute("data-errors", String(window.spacetimeErrors.length));
}});
</script>
<style>
body {{ font-family: sans-serif; margin: 1.5em auto; max-width: 62em; color: #222; }}
h1 {{ font-size: 1.5em; }} h2 {{ font-size: 1.2em; margin-top: 1.6em; }}
table.summary td {{ padding: 0.15em 0.8em 0.15em 0; vertical-align: top; }}
figure.plot {{ margin: 0.8em 0; }} figure.plot img {{ max-width: 100%; }}
#animation {{ border: 1px solid #ccc; background: #fff; max-width: 100%; }}
.controls {{ display: flex; align-items: center; gap: 0.8em; margin: 0.4em 0; }}
#time-slider {{ flex: 1; }}
.pass {{ color: #1a7f37; }} .fail {{ color: #c62828; }}
body.animation-only {{ margin: 0; }}
body.animation-only > :not(#animation) {{ display: none; }}
</style>
</head>
<body>
<h1>{title}</h1>
<table class="summary">{summary_rows}</table>
<h2>Animation</h2>
{animation}
<h2>Plots</h2>
{plots}
<p><small>Written by spacetime.report from {folder}.</small></p>
<script id="animation-data" type="application/json">{animation_json}</script>
<script>
{script}
</script>
</body>
</html>
"""

ANIMATION_HTML = """<canvas id="animation" width="800" height="450" data-frame="0"></canvas>
<div class="controls">
  <button id="play" type="button">Pause</button>
  <input id="time-slider" type="range" min="0" max="{last}" value="0" step="1" aria-label="time">
  <span id="time-label">t = 0.000 s</span>
  <select id="speed" aria-label="speed"><option value="0.25">0.25x</option><option value="0.5">0.5x</option>
  <option value="1" selected>1x</option><option value="2">2x</option></select>
</div>
<p><small>Stick figure of the bodies, joints (grey dots: pivots on the ground) and markers (blue),
in the {axes} plane; red arrows: contact forces.</small></p>"""

# Plays the frames in real time (setTimeout, so that it also runs under a headless browser's
# virtual time), loops, pauses on the slider.
SCRIPT = r"""
(function () {
  "use strict";
  var holder = document.getElementById("animation-data");
  var data = holder ? JSON.parse(holder.textContent) : null;
  var canvas = document.getElementById("animation");
  if (!data || !canvas) { document.body.setAttribute("data-ready", "1"); return; }
  var ctx = canvas.getContext("2d");
  var slider = document.getElementById("time-slider");
  var label = document.getElementById("time-label");
  var button = document.getElementById("play");
  var speedSelect = document.getElementById("speed");
  var n = data.times.length, t0 = data.times[0], duration = data.times[n - 1] - t0;
  var b = data.bounds, margin = 30;
  var spanX = Math.max(b[2] - b[0], 1e-6), spanY = Math.max(b[3] - b[1], 1e-6);
  var scale = Math.min((canvas.width - 2 * margin) / spanX, (canvas.height - 2 * margin) / spanY);
  var offX = (canvas.width - scale * spanX) / 2, offY = (canvas.height - scale * spanY) / 2;
  function X(x) { return offX + (x - b[0]) * scale; }
  function Y(y) { return canvas.height - offY - (y - b[1]) * scale; }
  var arrowScale = data.max_force > 0 ? 0.25 * Math.min(spanX, spanY) * scale / data.max_force : 0;

  function draw(frame) {
    var p = data.points[frame], i, k;
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    if (data.ground) {
      ctx.strokeStyle = "#8d6e63"; ctx.lineWidth = 2; ctx.beginPath();
      ctx.moveTo(0, Y(0)); ctx.lineTo(canvas.width, Y(0)); ctx.stroke();
    }
    ctx.strokeStyle = "#cfd8dc"; ctx.lineWidth = 1;  // marker paths over the whole motion
    for (k = 0; k < data.markers.length; k++) {
      ctx.beginPath();
      for (i = 0; i < n; i++) {
        var q = data.points[i][data.markers[k]];
        if (i === 0) ctx.moveTo(X(q[0]), Y(q[1])); else ctx.lineTo(X(q[0]), Y(q[1]));
      }
      ctx.stroke();
    }
    ctx.strokeStyle = "#37474f"; ctx.lineWidth = 4; ctx.lineCap = "round";
    for (k = 0; k < data.segments.length; k++) {
      var a = p[data.segments[k][0]], c = p[data.segments[k][1]];
      ctx.beginPath(); ctx.moveTo(X(a[0]), Y(a[1])); ctx.lineTo(X(c[0]), Y(c[1])); ctx.stroke();
    }
    ctx.fillStyle = "#37474f";
    for (k = 0; k < data.blocks.length; k++) {
      var b = p[data.blocks[k]];
      ctx.fillRect(X(b[0]) - 12, Y(b[1]) - 7, 24, 14);
    }
    function dot(q, r, color) { ctx.fillStyle = color; ctx.beginPath(); ctx.arc(X(q[0]), Y(q[1]), r, 0, 2 * Math.PI); ctx.fill(); }
    for (k = 0; k < data.pivots.length; k++) dot(p[data.pivots[k]], 6, "#90a4ae");
    for (k = 0; k < data.markers.length; k++) dot(p[data.markers[k]], 4, "#1565c0");
    ctx.strokeStyle = "#c62828"; ctx.lineWidth = 2;
    for (k = 0; k < data.arrows.length; k++) {
      var f = data.arrows[k].force[frame], s = p[data.arrows[k].point];
      if (Math.abs(f[0]) + Math.abs(f[1]) <= 0) continue;
      var x1 = X(s[0]), y1 = Y(s[1]), x2 = x1 + f[0] * arrowScale, y2 = y1 - f[1] * arrowScale;
      ctx.beginPath(); ctx.moveTo(x1, y1); ctx.lineTo(x2, y2); ctx.stroke();
    }
    ctx.fillStyle = "#222"; ctx.font = "14px sans-serif";
    ctx.fillText("t = " + data.times[frame].toFixed(3) + " s", 10, 20);
    canvas.setAttribute("data-frame", String(frame));
    drawn += 1;  // frames drawn since the page opened (for tests: it only grows)
    canvas.setAttribute("data-frames-drawn", String(drawn));
    slider.value = String(frame);
    label.textContent = "t = " + data.times[frame].toFixed(3) + " s";
  }

  var playing = true, elapsed = 0, last = performance.now(), frame = 0, drawn = 0;
  function frameAt(seconds) { return Math.min(n - 1, Math.round((seconds / Math.max(duration, 1e-9)) * (n - 1))); }
  function tick() {
    var now = performance.now();
    if (playing) {
      elapsed += (now - last) / 1000 * parseFloat(speedSelect.value);
      if (elapsed > duration) elapsed = duration > 0 ? elapsed % duration : 0;
      var next = frameAt(elapsed);
      if (next !== frame) { frame = next; draw(frame); }
    }
    last = now;
    setTimeout(tick, 1000 / 30);
  }
  button.addEventListener("click", function () {
    playing = !playing;
    button.textContent = playing ? "Pause" : "Play";
    last = performance.now();
  });
  slider.addEventListener("input", function () {
    playing = false; button.textContent = "Play";
    frame = parseInt(slider.value, 10); elapsed = data.times[frame] - t0; draw(frame);
  });
  // For scripts and tests: jump to a time (s, from the start) without playing.
  window.spacetimeReport = {
    show: function (seconds) { playing = false; button.textContent = "Play"; elapsed = seconds; frame = frameAt(seconds); draw(frame); return frame; },
    frames: n
  };
  draw(0);
  // "#t=SECONDS": open paused at that time; "#animation": show the animation alone; both:
  // "#animation&t=SECONDS".
  var options = window.location.hash.substring(1).split("&");
  for (var o = 0; o < options.length; o++) {
    if (options[o].indexOf("t=") === 0) window.spacetimeReport.show(parseFloat(options[o].substring(2)) || 0);
    if (options[o] === "animation") document.body.className = "animation-only";
  }
  document.body.setAttribute("data-ready", "1");
  setTimeout(tick, 1000 / 30);
})();
// How many plots the browser decoded (for tests: data-plots-loaded on the body).
window.addEventListener("load", function () {
  var images = document.querySelectorAll("figure.plot img"), loaded = 0;
  for (var i = 0; i < images.length; i++) if (images[i].complete && images[i].naturalWidth > 0) loaded++;
  document.body.setAttribute("data-plots-loaded", String(loaded));
});
"""


def html_escape(text):
    return (str(text).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace('"', "&quot;"))


def summary_rows(summary):
    """The summary table's rows as HTML."""
    e = html_escape
    rows = [("setup", e(summary.get("setup", ""))), ("status", e(summary.get("status", ""))),
            ("objective", f"{summary.get('objective', float('nan')):.10g}")]
    for name, value in summary.get("objective_breakdown", {}).items():
        rows.append((f"&nbsp;&nbsp;{e(name)}", f"{value:.10g}"))
    rows += [("iterations", e(summary.get("iterations", ""))),
             ("solve time", f"{summary.get('solve_seconds', 0):.3g} s"),
             ("final time", f"{summary.get('final_time', 0):.6g} s"),
             ("variables / constraints", f"{summary.get('num_variables', '')} / {summary.get('num_constraints', '')}")]
    verification = summary.get("verification", {})
    if verification.get("summary"):
        css = "pass" if verification.get("passed") else "fail"
        rows.append(("verification", f'<span class="{css}">{e(verification["summary"])}</span>'))
    return "".join(f"<tr><td>{k}</td><td>{v}</td></tr>" for k, v in rows)


def figure(plot_id, png, caption):
    return (f'<figure class="plot" id="plot-{plot_id}"><img alt="{html_escape(caption)}" '
            f'src="data:image/png;base64,{png}"><figcaption>{html_escape(caption)}</figcaption></figure>')


def write_report(results_dir, output=None, model_file=None, gait_reference=None):
    """Writes the report of a results folder; returns the path of the HTML file. `gait_reference`: a
    reference stride's file (read_gait_reference) drawn beside a walk's gait plots."""
    results_dir = os.path.abspath(results_dir)
    summary_path = os.path.join(results_dir, "summary.json")
    solution_path = os.path.join(results_dir, "solution.sto")
    for path in (summary_path, solution_path):
        if not os.path.isfile(path):
            raise FileNotFoundError(f"{path} does not exist: is {results_dir} a spacetime results folder?")
    with open(summary_path) as f:
        summary = json.load(f)
    solution = read_sto(solution_path)
    history_path = os.path.join(results_dir, "history.csv")
    history = read_history(history_path) if os.path.isfile(history_path) else {}
    verification_path = os.path.join(results_dir, "verification.sto")
    verification = read_sto(verification_path) if os.path.isfile(verification_path) else None

    model_file = model_file or summary.get("model", "")
    model = Model(model_file)
    rotational = {c.path: c.rotational for c in model.coordinates}

    plots = [figure("coordinates", plot_coordinates(solution, rotational), "Coordinates over time"),
             figure("generalized-forces", plot_generalized_forces(solution, rotational), "Generalized forces")]
    if marker_force_labels(solution):
        plots.append(figure("contact-forces", plot_contact_forces(solution), "Contact forces"))
    gait = gait_columns(solution)
    if gait is not None:
        reference = read_gait_reference(gait_reference) if gait_reference else None
        weight = model.total_mass * float(np.linalg.norm(model.gravity))
        caption = "Gait over the cycle" + (f" beside the reference stride ({os.path.basename(gait_reference)})"
                                           if gait_reference else "")
        plots.append(figure("gait", plot_gait(solution, gait, weight, reference), caption))
    elif gait_reference:
        raise ValueError("--gait-reference: the solution has no gait (hip_flexion_r, knee_angle_r, ankle_angle_r "
                         "and right-foot contact forces)")
    if history and len(history.get("iteration", [])):
        plots.append(figure("history", plot_history(history), "Convergence history"))
    if verification is not None and verification.num_rows:
        tolerance = summary.get("verification", {}).get("max_coordinate_error")
        plots.append(figure("verification", plot_verification(verification, tolerance),
                            "Deviation of the forward-dynamics replay"))
        if "backward_error_share" in verification.labels:
            backward = summary.get("verification", {}).get("backward_error", {})
            plots.append(figure("backward-error",
                                plot_backward_error(verification, backward.get("max_share"),
                                                    summary.get("verification", {}).get("passed", False)),
                                "Backward error over time (the verdict)"))

    final_mesh = summary.get("mesh_refinement_final_mesh")
    if final_mesh and len(final_mesh.get("knots", [])) > 1:
        tolerances = summary.get("mesh_refinement_tolerances", {})
        plots.append(figure("mesh", plot_mesh(final_mesh, tolerances.get("residual"), tolerances.get("kinematic_defect")),
                            "Mesh refinement: interval lengths and errors per interval"))

    animation = stick_figure(model, solution)
    page = PAGE.format(
        title=html_escape(summary.get("name", os.path.basename(results_dir))),
        summary_rows=summary_rows(summary),
        animation=ANIMATION_HTML.format(last=len(animation["times"]) - 1, axes="-".join(animation["axes"])),
        plots="\n".join(plots),
        folder=html_escape(results_dir),
        # "</" cannot end the script element early: JSON allows "<\/".
        animation_json=json.dumps(animation, separators=(",", ":")).replace("</", "<\\/"),
        script=SCRIPT,
    )
    output = output or os.path.join(results_dir, "report.html")
    temporary = output + ".tmp"
    with open(temporary, "w", encoding="utf-8") as f:
        f.write(page)
    os.replace(temporary, output)
    return output


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m spacetime.report",
                                     description="Write RESULTS_DIR/report.html: plots and an animation of a "
                                                 "spacetime results folder (self-contained, no network).")
    parser.add_argument("results_dir", help="a folder written by spacetime-tool (solution.sto, summary.json, ...)")
    parser.add_argument("--output", help="the HTML file to write (default RESULTS_DIR/report.html)")
    parser.add_argument("--model", help="the model file (default: the one summary.json names)")
    parser.add_argument("--gait-reference", help="a reference stride (as Tests/data/winter2009_walking_stride.csv) "
                                                 "drawn beside a walk's gait plots")
    args = parser.parse_args(argv)
    try:
        path = write_report(args.results_dir, args.output, args.model, args.gait_reference)
    except (OSError, RuntimeError, ValueError) as e:  # spacetime.Error is a RuntimeError
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"report: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
