"""The report (python -m spacetime.report, spacetime-tool report): its content, and the page in
headless Debian chromium (no console messages, the plots decoded, the animation advancing)."""
import base64
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

import matplotlib.image
import numpy as np
import pytest

import spacetime
import spacetime.report
from conftest import SOURCE_DIR

CHROMIUM = shutil.which("chromium")
PLOTS = ["coordinates", "generalized-forces", "history", "verification", "backward-error"]


@pytest.fixture(scope="module")
def report(double_pendulum_result):
    """report.html of the double pendulum's results, written by python -m spacetime.report."""
    folder = double_pendulum_result.results_directory
    done = subprocess.run([sys.executable, "-m", "spacetime.report", folder], capture_output=True, text=True,
                          env=os.environ.copy())
    assert done.returncode == 0, done.stderr
    path = os.path.join(folder, "report.html")
    assert done.stdout.strip() == f"report: {path}"
    return path


def animation_data(html):
    match = re.search(r'<script id="animation-data" type="application/json">(.*?)</script>', html, re.S)
    assert match
    return json.loads(match.group(1))


def test_the_report_is_self_contained_with_every_plot(report):
    html = open(report, encoding="utf-8").read()
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", html)  # nothing fetched
    assert "<script src" not in html and "<link" not in html
    for plot in PLOTS:
        match = re.search(rf'<figure class="plot" id="plot-{plot}"><img alt="[^"]*" src="data:image/png;base64,([^"]+)"',
                          html)
        assert match, plot
        assert base64.b64decode(match.group(1))[:8] == b"\x89PNG\r\n\x1a\n"
    assert 'id="plot-contact-forces"' not in html  # the double pendulum has no contact
    assert 'id="plot-mesh"' not in html  # nor mesh refinement
    assert "Solve_Succeeded" in html and "542.49607" in html


def test_the_stick_figure_follows_the_solution(report, double_pendulum_result):
    data = animation_data(open(report, encoding="utf-8").read())
    times = np.array(data["times"])
    assert times[0] == 0 and times[-1] == pytest.approx(1.0) and len(times) == 31  # 30 frames per second
    points = np.array(data["points"])  # frames x points x (horizontal, vertical)
    tip = data["markers"][data["marker_names"].index("tip")]
    # Hanging at the start, upright at the end (links of 1 m, pivot at the origin).
    assert points[0, tip] == pytest.approx([0, -2], abs=1e-6)
    assert points[-1, tip] == pytest.approx([0, 2], abs=1e-6)
    # In between, where the model puts the tip for the solution's q at that time.
    model = spacetime.Model(str(SOURCE_DIR / "Models" / "double_pendulum.osim"))
    r = double_pendulum_result
    k = 12
    q = [np.interp(times[k], r.times, r.q[:, j]) for j in range(2)]
    assert points[k, tip] == pytest.approx(model.marker_position(np.array(q), "tip")[:2], abs=1e-6)
    assert len(data["segments"]) >= 2 and data["pivots"] and not data["arrows"]


def test_spacetime_tool_report_writes_the_same_page(double_pendulum_result, tmp_path):
    folder = tmp_path / "copy"
    shutil.copytree(double_pendulum_result.results_directory, folder)
    done = subprocess.run([os.environ["SPACETIME_TOOL"], "report", str(folder)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert (folder / "report.html").is_file()
    missing = subprocess.run([os.environ["SPACETIME_TOOL"], "report", str(tmp_path / "nothing")],
                             capture_output=True, text=True)
    assert missing.returncode == 2 and "summary.json does not exist" in missing.stderr


def chromium(*arguments):
    """Runs headless chromium (in a fresh profile) and returns (stdout, stderr)."""
    assert CHROMIUM, "chromium is not installed (setup.sh installs it: apt-get install chromium)"
    with tempfile.TemporaryDirectory() as profile:
        done = subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                               "--no-first-run", f"--user-data-dir={profile}", "--enable-logging=stderr", "--v=0",
                               *arguments], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return done.stdout, done.stderr


def test_the_page_runs_in_chromium_without_console_messages(report):
    url = "file://" + report
    doms = {}
    for budget in (400, 900):
        dom, log = chromium(f"--virtual-time-budget={budget}", "--dump-dom", url)
        # The page writes nothing to the console; an uncaught error would be a CONSOLE line.
        assert [line for line in log.splitlines() if "CONSOLE" in line] == []
        assert re.search(r'<body[^>]* data-ready="1"', dom) and not re.search(r"<html[^>]* data-errors=", dom)
        assert re.search(rf'<body[^>]* data-plots-loaded="{len(PLOTS)}"', dom)
        doms[budget] = int(re.search(r'<canvas id="animation"[^>]* data-frames-drawn="(\d+)"', dom).group(1))
    # Playing at 30 frames per second it draws a new frame at every tick (about 12 in 0.4 s, 27 in
    # 0.9 s). The count of frames drawn only grows, where the frame shown loops (31 frames), so a
    # page load slowed by a busy machine cannot make a playing animation look still.
    assert doms[400] >= 4 and doms[900] >= 4, doms
    # "#t=0.5" opens paused at t = 0.5 s (what the time slider does): frame 15 of 0..30, still there later.
    dom, _ = chromium("--virtual-time-budget=1500", "--dump-dom", url + "#t=0.5")
    assert re.search(r'<canvas id="animation"[^>]* data-frame="15"', dom)
    assert re.search(r'<span id="time-label">t = 0\.500 s</span>', dom)


def test_an_error_in_the_page_would_be_seen(report, tmp_path):
    """The checks above can fail: the same page with a call to an undefined function."""
    broken = tmp_path / "broken.html"
    broken.write_text(open(report, encoding="utf-8").read().replace("  draw(0);\n", "  draw(0); undefinedFunction();\n", 1))
    dom, log = chromium("--virtual-time-budget=400", "--dump-dom", "file://" + str(broken))
    assert any("CONSOLE" in line and "undefinedFunction is not defined" in line for line in log.splitlines())
    assert re.search(r'<html[^>]* data-errors="1"', dom) and not re.search(r'<body[^>]* data-ready="1"', dom)


def test_the_animation_advances_between_two_screenshots(report, tmp_path):
    url = "file://" + report + "#animation"  # the canvas alone, at the top left
    shots = []
    for budget in (300, 700):
        path = tmp_path / f"shot_{budget}.png"
        chromium("--window-size=800,450", f"--virtual-time-budget={budget}", f"--screenshot={path}", url)
        shots.append(matplotlib.image.imread(str(path))[:, :, :3])
    a, b = shots
    assert a.shape == b.shape
    assert a.std() > 0.01  # something is drawn
    changed = np.any(np.abs(a - b) > 0.1, axis=2)
    changed[:40, :260] = False  # leave out the time printed on the canvas
    assert changed.sum() > 400  # the figure moved


@pytest.fixture(scope="module")
def luxo_report(tmp_path_factory):
    """The Luxo jump (Setups/luxo_jump.xml) solved in Python and its report."""
    tool = spacetime.load_setup(str(SOURCE_DIR / "Setups" / "luxo_jump.xml"))
    result = tool.run(str(tmp_path_factory.mktemp("luxo_jump")))
    return result, spacetime.report.write_report(result.results_directory)


def test_the_luxo_report_shows_the_jump(luxo_report):
    result, path = luxo_report
    html = open(path, encoding="utf-8").read()
    assert 'id="plot-contact-forces"' in html and result.contact_forces
    assert re.search(r'<figure class="plot" id="plot-mesh"><img alt="Mesh refinement: interval lengths and errors per '
                     r'interval" src="data:image/png;base64,', html)
    assert re.search(r'<figure class="plot" id="plot-backward-error"><img alt="Backward error over time \(the verdict\)" '
                     r'src="data:image/png;base64,', html)
    data = animation_data(html)
    points = np.array(data["points"])
    times = np.array(data["times"])
    heel = data["markers"][data["marker_names"].index("heel")]
    # On its ground points at the start and after landing (the setup's ContactPhase ground_points),
    # in the air in between.
    assert points[0, heel] == pytest.approx([-0.1, 0], abs=1e-6)
    assert points[-1, heel] == pytest.approx([0.3, 0], abs=1e-6)
    flight = (times > 0.45) & (times < 0.75)
    assert points[flight, heel, 1].min() > 0.001  # the least-effort hop keeps the heel low
    # Contact force arrows while on the ground, none in flight.
    forces = np.array([a["force"] for a in data["arrows"]])  # arrows x frames x 2
    assert forces.shape[0] == 4 and data["ground"] and not data["pivots"]
    assert np.abs(forces[:, flight]).max() == 0 and np.abs(forces[:, times < 0.35]).max() > 1
    dom, log = chromium("--virtual-time-budget=900", "--dump-dom", "file://" + path)
    assert [line for line in log.splitlines() if "CONSOLE" in line] == []
    assert re.search(r'<body[^>]* data-plots-loaded="7"', dom)


def test_a_body_whose_points_coincide_is_drawn_as_a_block():
    # The cart-pole's cart: its slider and the pole's hinge both at its origin, so no segment.
    class HeldAtDefaults:
        times = np.array([0.0, 1.0])
        labels = []

        def has_column(self, label):
            return False

    model = spacetime.Model(str(SOURCE_DIR / "Models" / "cartpole.osim"))
    data = spacetime.report.stick_figure(model, HeldAtDefaults())
    assert len(data["blocks"]) == 1
    cart = data["blocks"][0]
    assert np.array(data["points"])[0, cart] == pytest.approx([0, 0], abs=1e-9)  # the cart at x = 0
    assert len(data["segments"]) >= 1  # the pole, from the hinge at the cart
    links = spacetime.report.stick_figure(spacetime.Model(str(SOURCE_DIR / "Models" / "double_pendulum.osim")),
                                          HeldAtDefaults())
    assert links["blocks"] == []  # bodies drawn as segments need no block


def test_a_walk_gets_gait_plots_beside_the_reference_stride_and_other_motions_none(tmp_path, report):
    # A made-up stride of the planar human: the right knee flexing once, the right foot loaded for
    # the first 60% of the cycle. The gait plot is drawn with the reference stride; a results
    # folder without a gait model's columns gets none, and asking it for a reference is an error.
    model = spacetime.Model(str(SOURCE_DIR / "Models" / "human2d.osim"))
    times = np.linspace(0, 1.1, 45)
    labels = [c.path + "/value" for c in model.coordinates] + ["/contactset/right_stance/heel_r/force_y"]
    trajectory = spacetime.Trajectory(labels)
    for t in times:
        values = [0.0] * model.num_coordinates
        values[model.coordinate_index("pelvis_ty")] = 0.94
        values[model.coordinate_index("knee_angle_r")] = -np.radians(30) * (1 - np.cos(2 * np.pi * t / 1.1))
        load = 735.75 * np.sin(np.pi * t / 0.66) if t <= 0.66 else 0.0
        trajectory.append_row(t, values + [load])
    spacetime.write_sto(trajectory, str(tmp_path / "solution.sto"))
    (tmp_path / "summary.json").write_text(json.dumps({"name": "a_walk", "model": str(SOURCE_DIR / "Models" /
                                                                                      "human2d.osim")}))
    reference = str(SOURCE_DIR / "Tests" / "data" / "winter2009_walking_stride.csv")
    page = open(spacetime.report.write_report(str(tmp_path), gait_reference=reference)).read()
    assert 'id="plot-gait"' in page and "beside the reference stride (winter2009_walking_stride.csv)" in page
    stride = spacetime.report.read_gait_reference(reference)
    assert stride["vertical force"].max() == pytest.approx(604.5 / (56.7 * 9.81))
    assert stride["knee flexion"].max() == pytest.approx(66.5)
    assert 'id="plot-gait"' not in open(report).read()  # the double pendulum does not walk
    bad = tmp_path / "bad_stride.csv"
    bad.write_text("# Body mass 56.7 kg\npercent,ankle_deg,knee_deg,hip_deg,grf_x_N,grf_y_N\n0,1,2,3,4\n")
    with pytest.raises(ValueError, match="bad_stride.csv:3: expected 6 numbers"):
        spacetime.report.read_gait_reference(str(bad))
    with pytest.raises(ValueError, match="no gait"):
        spacetime.report.write_report(os.path.dirname(report), output=str(tmp_path / "other.html"),
                                      gait_reference=reference)
