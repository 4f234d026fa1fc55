"""Studies on Dask (spacetime.run_study, spacetime-tool study): variants on a LocalCluster and on a
real scheduler with a worker killed mid-study, --resume, continuation, and study.html in headless
chromium."""
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import pytest

import spacetime
from conftest import SOURCE_DIR

CHROMIUM = shutil.which("chromium")
TOOL = os.environ.get("SPACETIME_TOOL", str(SOURCE_DIR / "build" / "bin" / "spacetime-tool"))


def write_study(folder, body, setup="pendulum_swingup"):
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "study.xml"
    path.write_text(f'<SpacetimeStudy name="study">\n  <setup_file>{SOURCE_DIR}/Setups/{setup}.xml</setup_file>\n'
                    f"{body}</SpacetimeStudy>\n")
    return str(path)


MASS_SWEEP = ('  <sweeps><Sweep name="mass"><path>model:bodyset/link/mass</path><values>1; 2; 3</values></Sweep>'
              "</sweeps>\n")


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def mass_study(tmp_path_factory):
    """The pendulum swept over its mass on a LocalCluster of one worker."""
    path = write_study(tmp_path_factory.mktemp("mass"), MASS_SWEEP)
    return path, spacetime.run_study(path, workers=1, progress=False)


def test_a_mass_sweep_gives_the_pendulums_known_answer(mass_study):
    _, out = mass_study
    rows = read_rows(out["csv"])
    assert [r["model:bodyset/link/mass"] for r in rows] == ["1", "2", "3"]
    assert all(r["status"] == "Solve_Succeeded" and r["verified"] == "True" for r in rows)
    # tau = m (l^2 q'' + g l cos q): the same optimal motion, an effort m^2 times the first.
    objectives = [float(r["objective"]) for r in rows]
    assert objectives[1] / objectives[0] == pytest.approx(4, rel=1e-6)
    assert objectives[2] / objectives[0] == pytest.approx(9, rel=1e-6)
    for r in rows:
        summary = json.load(open(os.path.join(r["folder"], "summary.json")))
        assert repr(summary["objective"]) == r["objective"]  # to the last bit
    assert len(out["optima"]) == 3


def test_resume_runs_only_the_variants_not_finished(mass_study, tmp_path):
    path, out = mass_study
    folders = [r["folder"] for r in out["rows"]]
    os.remove(os.path.join(folders[1], "summary.json"))  # as if its worker died before writing it
    kept = {name: os.stat(os.path.join(folders[0], name)).st_mtime_ns for name in os.listdir(folders[0])}
    again = spacetime.run_study(path, workers=1, resume=True, progress=False)
    assert {name: os.stat(os.path.join(folders[0], name)).st_mtime_ns for name in os.listdir(folders[0])} == kept
    assert os.path.isfile(os.path.join(folders[1], "summary.json"))
    assert [r["objective"] for r in again["rows"]] == [r["objective"] for r in out["rows"]]


def test_continuation_starts_each_mass_from_the_previous_solution(tmp_path):
    plain = spacetime.run_study(write_study(tmp_path / "plain", MASS_SWEEP), workers=1, progress=False)
    continued = spacetime.run_study(write_study(tmp_path / "continued", MASS_SWEEP + "  <continuation>true</continuation>\n"),
                                    workers=1, progress=False)
    started = [json.load(open(os.path.join(r["folder"], "variant.json")))["started_from"] for r in continued["rows"]]
    folders = [r["folder"] for r in continued["rows"]]
    assert started == ["", os.path.join(folders[0], "solution.sto"), os.path.join(folders[1], "solution.sto")]
    assert all(json.load(open(os.path.join(r["folder"], "variant.json")))["started_from"] == "" for r in plain["rows"])
    for a, b in zip(plain["rows"], continued["rows"]):
        assert b["status"] == "Solve_Succeeded"
        assert float(b["objective"]) == pytest.approx(float(a["objective"]), rel=1e-7)


def chromium_dom(url):
    assert CHROMIUM, "chromium is not installed (setup.sh installs it: apt-get install chromium)"
    with tempfile.TemporaryDirectory() as profile:
        done = subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                               f"--user-data-dir={profile}", "--enable-logging=stderr", "--v=0",
                               "--virtual-time-budget=1000", "--dump-dom", url], capture_output=True, text=True,
                              timeout=120)
    assert done.returncode == 0, done.stderr
    assert [line for line in done.stderr.splitlines() if "CONSOLE" in line] == []
    return done.stdout


def test_the_study_page_shows_every_plot_decoded_in_chromium(mass_study):
    _, out = mass_study
    html = open(out["html"], encoding="utf-8").read()
    assert 'id="plot-objective-0"' in html and 'id="plot-optima"' in html and 'id="plot-motions"' in html
    dom = chromium_dom("file://" + out["html"])
    plots = re.search(r'<body[^>]* data-plots="(\d+)"', dom)
    loaded = re.search(r'<body[^>]* data-plots-loaded="(\d+)"', dom)
    assert plots and loaded and plots.group(1) == loaded.group(1) == "3", dom[:400]
    # The check can fail: a plot whose image data is cut short does not decode.
    broken = out["html"].replace("study.html", "broken.html")
    open(broken, "w").write(re.sub(r'(src="data:image/png;base64,)[^"]{200}', r"\1", html, count=1))
    dom = chromium_dom("file://" + broken)
    assert re.search(r'<body[^>]* data-plots-loaded="2"', dom)


def start_process(arguments, log):
    return subprocess.Popen(arguments, stdout=log, stderr=subprocess.STDOUT, env=os.environ.copy(),
                            start_new_session=True)


@pytest.fixture
def scheduler_and_two_workers(tmp_path):
    """A real `dask scheduler` and two `dask worker` processes (no nanny: killing one ends it) on localhost."""
    scheduler_file = tmp_path / "scheduler.json"
    log = open(tmp_path / "dask.log", "w")
    processes = [start_process([shutil.which("dask"), "scheduler", "--host", "127.0.0.1", "--port", "0",
                                "--no-dashboard", "--scheduler-file", str(scheduler_file)], log)]
    deadline = time.time() + 60
    while not scheduler_file.exists() and time.time() < deadline:
        time.sleep(0.2)
    assert scheduler_file.exists(), open(tmp_path / "dask.log").read()
    workers = [start_process([shutil.which("dask"), "worker", "--scheduler-file", str(scheduler_file), "--nthreads",
                              "1", "--no-nanny", "--no-dashboard"], log) for _ in range(2)]
    processes += workers
    from dask.distributed import Client
    client = Client(scheduler_file=str(scheduler_file))
    client.wait_for_workers(2, timeout=60)
    yield client, workers
    client.close()
    for p in processes:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
        p.wait()
    log.close()


def test_a_study_on_a_real_scheduler_completes_when_a_worker_is_killed(scheduler_and_two_workers, tmp_path):
    client, workers = scheduler_and_two_workers
    study = write_study(tmp_path, '  <multi_start><MultiStart name="starts"><starts>6</starts></MultiStart></multi_start>\n',
                        setup="studies/double_pendulum_hermite_simpson")
    root = tmp_path / "results" / "study"
    run = subprocess.Popen([TOOL, "study", study, "--scheduler", client.scheduler.address], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    pid_of = client.run(os.getpid)  # {worker address: its process id}
    # Once a variant has finished, kill a worker that is running one.
    deadline = time.time() + 120
    killed = None
    while killed is None and time.time() < deadline and run.poll() is None:
        done = list(root.glob("variant_*/summary.json")) if root.exists() else []
        busy = [address for address, keys in client.processing().items() if keys]
        if done and busy:
            killed = pid_of[busy[0]]
            finished_at_kill = len(done)
            os.kill(killed, signal.SIGKILL)
        time.sleep(0.05)
    out, err = run.communicate(timeout=300)
    assert killed is not None, "no worker was running a variant after the first finished"
    assert finished_at_kill < 6
    assert any(w.pid == killed and w.wait(timeout=30) is not None for w in workers)
    assert run.returncode == 0, err
    rows = read_rows(root / "study.csv")
    assert len(rows) == 6 and all(r["status"] == "Solve_Succeeded" for r in rows), rows
    # Every variant's results are complete and the same, to the last bit, as a run of its setup here.
    loaded = spacetime.load_study(study)
    for variant, row in zip(loaded.variants, rows):
        folder = tmp_path / "serial" / variant["name"]
        serial = loaded.variant_setup(variant["index"], str(folder)).run(str(folder))
        assert repr(serial.objective) == row["objective"], variant["name"]
        for name in ("solution.sto", "summary.json", "history.csv", "verification.sto", "variant.json"):
            assert os.path.getsize(os.path.join(row["folder"], name)) > 0
    assert "optimum 542.4959" in out or "optimum 589.0954" in out


def test_ctrl_c_keeps_the_finished_variants_lists_every_one_in_study_csv_and_resume_runs_the_rest(tmp_path):
    study = write_study(tmp_path, '  <multi_start><MultiStart name="starts"><starts>6</starts></MultiStart></multi_start>\n',
                        setup="studies/double_pendulum_hermite_simpson")
    root = tmp_path / "results" / "study"
    # A session of its own, so that the signal reaches the study and its workers, as a terminal's Ctrl-C does.
    run = subprocess.Popen([TOOL, "study", study, "--workers", "1"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True, start_new_session=True)
    deadline = time.time() + 120
    while time.time() < deadline and run.poll() is None and not list(root.glob("variant_*/summary.json")):
        time.sleep(0.05)
    assert run.poll() is None, "the study ended before the first variant had finished"
    os.killpg(run.pid, signal.SIGINT)
    out, err = run.communicate(timeout=120)
    assert run.returncode == 130, err
    assert "--resume runs the rest" in err
    rows = read_rows(root / "study.csv")
    assert len(rows) == 6
    finished = [r for r in rows if r["status"] != "not run"]
    assert 1 <= len(finished) < 6, rows
    assert all(r["status"] == "Solve_Succeeded" for r in finished), rows
    resumed = subprocess.run([TOOL, "study", study, "--workers", "1", "--resume"], capture_output=True, text=True,
                             timeout=300)
    assert resumed.returncode == 0, resumed.stderr
    again = read_rows(root / "study.csv")
    assert all(r["status"] == "Solve_Succeeded" for r in again), again
    # The variants that had finished were kept as they were.
    assert [r["objective"] for r in again if r["variant"] in {f["variant"] for f in finished}] == \
        [r["objective"] for r in finished]


def test_a_moved_study_folder_runs_again_and_resumes_over_its_own_results(tmp_path):
    # The study and its base setup side by side, as a user keeps them; the folder then moved.
    before = tmp_path / "before"
    before.mkdir()
    setup = (SOURCE_DIR / "Setups" / "pendulum_swingup.xml").read_text()
    (before / "setup.xml").write_text(setup.replace("../Models/", f"{SOURCE_DIR}/Models/"))
    (before / "study.xml").write_text('<SpacetimeStudy name="study">\n  <setup_file>setup.xml</setup_file>\n'
                                      f"{MASS_SWEEP}</SpacetimeStudy>\n")
    first = spacetime.run_study(str(before / "study.xml"), workers=1, progress=False)
    after = tmp_path / "after"
    shutil.move(str(before), str(after))
    folders = [str(after / "results" / "study" / os.path.basename(r["folder"])) for r in first["rows"]]
    kept = {f: os.stat(os.path.join(f, "summary.json")).st_mtime_ns for f in folders}
    resumed = spacetime.run_study(str(after / "study.xml"), workers=1, resume=True, progress=False)
    assert {f: os.stat(os.path.join(f, "summary.json")).st_mtime_ns for f in folders} == kept  # nothing ran again
    assert [r["objective"] for r in resumed["rows"]] == [r["objective"] for r in first["rows"]]
    again = spacetime.run_study(str(after / "study.xml"), workers=1, progress=False)
    assert all(r["status"] == "Solve_Succeeded" for r in again["rows"])
    assert [r["objective"] for r in again["rows"]] == [r["objective"] for r in first["rows"]]
    for f in folders:
        assert os.stat(os.path.join(f, "summary.json")).st_mtime_ns != kept[f]  # run again, into its own folder
        assert json.load(open(os.path.join(f, "summary.json")))["setup"] == str(after / "setup.xml")
