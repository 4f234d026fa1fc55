"""The Python bindings of setups, properties, runs, results and the model."""
import json
import math
import os
import re
import subprocess
import sys

import numpy as np
import pytest

import spacetime
from conftest import DOUBLE_PENDULUM, SOURCE_DIR

HALF_PI = math.pi / 2


def test_list_types_names_every_kind_with_documented_properties():
    types = {t["type"]: t for t in spacetime.list_types()}
    for tag, kind in [("Effort", "Objective"), ("PoseAtTime", "Constraint"), ("BSpline", "TrajectoryParameterization"),
                      ("IpoptSolver", "Solver"), ("SpacetimeTool", "Tool"), ("ForwardDynamicsVerifier", "Verifier")]:
        assert types[tag]["kind"] == kind
        assert types[tag]["doc"]
    pose = {p["name"]: p for p in types["PoseAtTime"]["properties"]}
    assert pose["coordinates"]["required"] and pose["coordinates"]["type"].startswith("list of")
    assert all(p["doc"] for p in pose.values())
    assert "Effort" in spacetime.type_names("Objective") and "Effort" not in spacetime.type_names("Constraint")


def test_properties_of_a_loaded_setup_read_and_change_by_name():
    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    assert tool.name == "double_pendulum_swingup" and tool.type_name == "SpacetimeTool"
    assert tool["time_range"] == [0.0, 1.0]
    assert tool.text("time_range") == "0 1"
    assert tool["model_file"] == "../Models/double_pendulum.osim"
    # Nested components are references into the tree.
    mesh = tool["parameterization"]
    assert mesh.type_name == "BSpline" and mesh["num_control_points"] == 53
    assert [c.name for c in tool["constraints"]] == ["hanging_at_rest", "upright_at_rest", "torque_limits"]
    limits = tool["constraints"][2]
    limits["upper"] = [150, 150]  # typed
    limits["lower"] = "-150 -150"  # XML text
    assert tool["constraints"][2]["upper"] == [150.0, 150.0] and limits["lower"] == [-150.0, -150.0]
    assert "<upper>150 150</upper>" in tool.to_xml()
    tool["num_threads"] = 2
    assert tool["num_threads"] == 2
    with pytest.raises(spacetime.Error, match="did you mean 'time_range'"):
        tool["tim_range"] = [0, 2]
    with pytest.raises(spacetime.Error, match="time_range"):
        tool["time_range"] = "0 x"
    with pytest.raises(spacetime.Error, match="2 numbers"):
        tool["time_range"] = [0, 1, 2]
    with pytest.raises(spacetime.Error, match="integer"):
        tool["num_threads"] = "two"
    with pytest.raises(spacetime.Error, match="holds kind Constraint"):
        tool.add("constraints", spacetime.create("Effort"))


def test_a_bad_setup_file_raises_input_error_with_file_and_line(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text(DOUBLE_PENDULUM.read_text().replace("../Models/double_pendulum.osim",
                                                       str(SOURCE_DIR / "Models" / "double_pendulum.osim"))
                   .replace("<degree>3</degree>", "<degre>3</degre>"))
    with pytest.raises(spacetime.InputError, match=r"bad.xml:\d+: error: .*did you mean 'degree'"):
        spacetime.load_setup(str(bad))


def test_run_gives_the_solution_history_and_verification_as_arrays(double_pendulum_result, tmp_path):
    r = double_pendulum_result
    assert r.success and r.status == "Solve_Succeeded"
    # The setup's documented optimum (its comment: 542.50).
    assert r.objective == pytest.approx(542.50, rel=1e-4)
    assert r.objective_breakdown == {"effort": pytest.approx(r.objective, rel=1e-12)}
    assert r.warnings == []  # no constraint with a discontinuity, none inside a mesh interval
    # Arrays agree with the files the run wrote.
    folder = r.results_directory
    written = spacetime.read_sto(folder + "/solution.sto")
    assert np.array_equal(written.times, r.times)
    assert np.allclose(written.data, r.solution.data, rtol=1e-15, atol=0)
    assert r.q.shape == (len(r.times), 2) and r.tau.shape == (len(r.times), 2)
    assert r.q[0] == pytest.approx([-HALF_PI, 0], abs=1e-9) and r.q[-1] == pytest.approx([HALF_PI, 0], abs=1e-9)
    assert np.max(np.abs(r.tau)) <= 200 + 1e-6
    assert np.array_equal(r.solution.column("/jointset/shoulder/q1/generalized_force"), r.tau[:, 0])
    assert r.contact_forces == {}  # no contact in this setup
    summary = json.load(open(folder + "/summary.json"))
    assert summary["objective"] == r.objective and summary["iterations"] == r.iterations
    h = r.history
    assert len(h["iteration"]) == r.iterations + 1 and h["objective"][-1] == pytest.approx(r.objective, rel=1e-12)
    assert r.verified and r.verification["passed"] and r.verification == summary["verification"]
    v = r.verification_trajectory
    deviation = np.abs(v.column("/jointset/shoulder/q1/value") - v.column("/jointset/shoulder/q1/replayed_value"))
    assert deviation.max() == pytest.approx(r.verification["coordinates"]["/jointset/shoulder/q1"]["max_error"], rel=1e-9)
    assert v.times[-1] == pytest.approx(1.0)
    # `spacetime-tool verify` of the written file: the interpolated samples replay too.
    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    report = tool.verify(folder + "/solution.sto", str(tmp_path))
    assert report["passed"] and report["source"] != r.verification["source"]
    assert (tmp_path / "verification.json").is_file()


def test_a_setup_built_from_scratch_solves_like_the_file(double_pendulum_result, tmp_path):
    tool = spacetime.SpacetimeTool()
    tool.name = "from_python"
    tool["model_file"] = str(SOURCE_DIR / "Models" / "double_pendulum.osim")
    tool["time_range"] = [0, 1]
    tool["parameterization"] = spacetime.create("BSpline", "mesh", degree=3, num_control_points=53, points_per_span=2)
    tool.add("objectives", spacetime.create("Effort", "effort"))
    tool.add("constraints", spacetime.create("PoseAtTime", "hanging_at_rest", time="start", coordinates=["q1", "q2"],
                                             values=[-HALF_PI, 0], speeds=[0, 0]))
    tool.add("constraints", spacetime.create("PoseAtTime", "upright_at_rest", time="end", coordinates="q1 q2",
                                             values=[HALF_PI, 0], speeds=[0, 0]))
    tool.add("constraints", spacetime.create("GeneralizedForceBounds", "torque_limits", coordinates=["q1", "q2"],
                                             lower=[-200, -200], upper=[200, 200]))
    tool["solver"] = spacetime.create("IpoptSolver", "ipopt", hessian_approximation="exact")
    result = tool.run(str(tmp_path))
    assert result.success
    assert result.objective == pytest.approx(double_pendulum_result.objective, rel=1e-9)
    # Written out, it reads back as the same setup.
    tool.write(str(tmp_path / "setup.xml"))
    again = spacetime.load_setup(str(tmp_path / "setup.xml"))
    assert again.to_xml() == tool.to_xml()


def test_a_setup_missing_a_required_property_is_refused():
    tool = spacetime.SpacetimeTool()
    tool["time_range"] = [0, 1]
    with pytest.raises(spacetime.Error, match="missing required property 'model_file'"):
        tool.run()


def test_components_added_to_a_setup_keep_it_alive_and_cannot_be_added_twice():
    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    effort = tool.add("objectives", spacetime.create("Effort", "second", weight=2))
    with pytest.raises(spacetime.Error, match="already belongs"):
        spacetime.SpacetimeTool().add("objectives", effort)
    with pytest.raises(spacetime.Error, match="names must be unique"):
        tool.add("objectives", spacetime.create("Effort", "second"))
    del tool
    assert effort["weight"] == 2.0  # the setup lives as long as its components are referenced


def test_model_dynamics_match_the_double_pendulum_formulas():
    """Two 1 kg point masses on massless 1 m links (Models/double_pendulum.osim)."""
    model = spacetime.Model(str(SOURCE_DIR / "Models" / "double_pendulum.osim"))
    assert model.coordinate_names == ["q1", "q2"] and model.num_coordinates == 2
    assert [c.actuated for c in model.coordinates] == [True, True]
    g = -model.gravity[1]
    rng = np.random.default_rng(1)
    for _ in range(5):
        q, qd, qdd = rng.uniform(-2, 2, 2), rng.uniform(-2, 2, 2), rng.uniform(-2, 2, 2)
        c2, s2 = math.cos(q[1]), math.sin(q[1])
        M = model.mass_matrix(q)
        assert M == pytest.approx(np.array([[3 + 2 * c2, 1 + c2], [1 + c2, 1]]), abs=1e-12)
        # Lagrange's equations of the double pendulum (angles from the horizontal x axis).
        coriolis = np.array([-s2 * (2 * qd[0] * qd[1] + qd[1] ** 2), s2 * qd[0] ** 2])
        gravity = g * np.array([2 * math.cos(q[0]) + math.cos(q[0] + q[1]), math.cos(q[0] + q[1])])
        tau = model.inverse_dynamics(q, qd, qdd)
        assert tau == pytest.approx(M @ qdd + coriolis + gravity, abs=1e-10)
        assert model.forward_dynamics(q, qd, tau) == pytest.approx(qdd, abs=1e-9)
        tip = model.marker_position(q, "tip")
        assert tip[:2] == pytest.approx([math.cos(q[0]) + math.cos(q[0] + q[1]),
                                         math.sin(q[0]) + math.sin(q[0] + q[1])], abs=1e-12)
        # A force at the tip enters as -J^T F.
        force = np.array([3.0, -1.0, 0.0])
        J = model.marker_jacobian(q, "tip")
        assert model.inverse_dynamics(q, qd, qdd, {"tip": force}) == pytest.approx(tau - J.T @ force, abs=1e-10)
    joints = model.joints
    assert [(j["name"], j["parent_body"], j["child_body"]) for j in joints] == [
        ("shoulder", "ground", "link1"), ("elbow", "link1", "link2")]
    p, R = model.body_pose(np.array([0.0, 0.0]), "link2")
    assert p[:2] == pytest.approx([2, 0], abs=1e-12) and R == pytest.approx(np.eye(3), abs=1e-12)
    with pytest.raises(spacetime.Error, match="did you mean"):
        model.marker_position(np.zeros(2), "tipp")
    with pytest.raises(spacetime.Error):
        model.mass_matrix(np.zeros(3))


def test_the_readme_script_solves_a_setup_and_prints_its_objective(double_pendulum_result, tmp_path):
    """README.md's Python script, on the double pendulum (its Luxo jump takes minutes)."""
    readme = (SOURCE_DIR / "README.md").read_text()
    section = readme[readme.index("## Python"):]
    script = section[section.index("```python\n") + len("```python\n"):section.index("```\n", 10)]
    assert len(script.strip().splitlines()) <= 10 and '"Setups/luxo_jump.xml"' in script
    script = script.replace('"Setups/luxo_jump.xml"', repr(str(DOUBLE_PENDULUM)))
    done = subprocess.run([sys.executable, "-c", script], cwd=tmp_path, capture_output=True, text=True,
                          env=os.environ.copy())
    assert done.returncode == 0, done.stderr
    first = done.stdout.splitlines()[0].split()
    assert first[0] == "Solve_Succeeded" and first[1] == "objective"
    assert float(first[2]) == pytest.approx(double_pendulum_result.objective, rel=1e-12)
    assert (tmp_path / "results" / "luxo_jump" / "summary.json").is_file()
    assert "verification: passed" in done.stdout


def test_marker_force_columns_are_taken_apart_by_the_core_definition():
    assert spacetime.marker_force_column("/contactset/takeoff/heel/force_y") == {
        "group": "/contactset/takeoff", "marker": "heel", "axis": 1}
    assert spacetime.marker_force_column("/jointset/pin/q/value") is None
    with pytest.raises(spacetime.Error):
        spacetime.marker_force_column("/contactset/takeoff/heel/force_w")


PENDULUM = SOURCE_DIR / "Setups" / "pendulum_swingup.xml"


def test_assigning_a_list_to_a_component_list_replaces_its_items():
    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    upright = tool["constraints"][1]
    tool["constraints"] = [upright, spacetime.create("PoseAtTime", "middle", time="0.5", coordinates=["q1"],
                                                     values=[0.3])]
    assert [c.name for c in tool["constraints"]] == ["upright_at_rest", "middle"]
    assert tool["constraints"][0] is upright  # kept, the same object
    assert "hanging_at_rest" not in tool.to_xml()
    tool["objectives"] = []
    assert tool["objectives"] == ()
    # A refused list leaves the property as it was.
    with pytest.raises(spacetime.Error, match="holds kind Constraint"):
        tool["constraints"] = [spacetime.create("PoseAtTime", "other"), spacetime.create("Effort")]
    with pytest.raises(spacetime.Error, match="two components named 'a'"):
        tool["constraints"] = [spacetime.create("PoseAtTime", "a"), spacetime.create("PoseAtTime", "a")]
    with pytest.raises(spacetime.Error, match="assign a list"):
        tool["constraints"] = spacetime.create("PoseAtTime", "alone")
    assert [c.name for c in tool["constraints"]] == ["upright_at_rest", "middle"]


def test_remove_takes_a_component_out_of_a_list_and_gives_it_back():
    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    limits = tool["constraints"][2]
    removed = tool.remove("constraints", "torque_limits")
    assert removed is limits and removed["upper"] == [200.0, 200.0]
    assert [c.name for c in tool["constraints"]] == ["hanging_at_rest", "upright_at_rest"]
    # It is its own again: it can go into another setup.
    other = spacetime.SpacetimeTool()
    assert other.add("constraints", removed) is removed and other["constraints"] == (removed,)
    with pytest.raises(KeyError, match="did you mean 'hanging_at_rest'"):
        tool.remove("constraints", "hangin_at_rest")
    with pytest.raises(spacetime.Error, match="holds one component: assign another"):
        tool.remove("solver", "ipopt")


def test_a_component_list_reads_as_a_tuple_so_changing_a_copy_raises():
    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    objectives = tool["objectives"]
    assert isinstance(objectives, tuple)
    with pytest.raises(AttributeError):
        objectives.clear()
    with pytest.raises(AttributeError):
        objectives.append(spacetime.create("Effort", "more"))
    with pytest.raises(TypeError):
        del objectives[0]


def test_assigning_a_single_component_replaces_it_and_none_removes_an_optional_one():
    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    old = tool["solver"]
    tool["solver"] = spacetime.create("IpoptSolver", "new_ipopt")
    assert tool["solver"].name == "new_ipopt"
    assert old.name == "ipopt"  # the replaced one is its Python variable's, not freed memory
    tool["verifier"] = spacetime.create("ForwardDynamicsVerifier", "replay")
    tool["verifier"] = None
    assert tool["verifier"] is None and "<verifier>" not in tool.to_xml()
    with pytest.raises(spacetime.Error, match="'solver' is required"):
        tool["solver"] = None


def test_component_finds_a_component_by_its_path_or_suggests_one():
    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    assert tool.component("constraints/upright_at_rest") is tool["constraints"][1]
    assert tool.component("solver").type_name == "IpoptSolver"
    assert tool.component("objectives/effort").type_name == "Effort"
    with pytest.raises(KeyError, match="did you mean 'constraints/torque_limits'"):
        tool.component("constraints/torque_limit")
    with pytest.raises(KeyError, match="did you mean 'objectives/effort'"):
        tool.component("effort")
    with pytest.raises(KeyError, match="its components: parameterization, objectives/effort, "):
        tool.component("nothing/like/it")


def test_a_written_setup_loads_from_anywhere_with_its_paths_naming_the_same_files(tmp_path, monkeypatch):
    original = spacetime.load_setup(str(PENDULUM))
    original["results_directory"] = "results/here"  # relative to the setup's folder, Setups/
    written = tmp_path / "written" / "deeper" / "setup.xml"
    written.parent.mkdir(parents=True)
    original.write(str(written))
    assert original["model_file"] == "../Models/pendulum.osim"  # the setup in memory is unchanged

    third = tmp_path / "third"
    third.mkdir()
    monkeypatch.chdir(third)
    again = spacetime.load_setup(os.path.relpath(written, third))
    model = os.path.normpath(os.path.join(written.parent, again["model_file"]))
    assert again["model_file"] != original["model_file"]
    assert model == os.path.normpath(SOURCE_DIR / "Models" / "pendulum.osim")
    assert again.resolved_results_directory == original.resolved_results_directory
    result = again.run(str(tmp_path / "results"))  # the model loads, from the third folder
    assert result.success and result.objective == pytest.approx(148.123323, rel=1e-6)


def test_result_arrays_are_labelled_by_coordinate_names(double_pendulum_result):
    r = double_pendulum_result
    assert r.coordinate_names == ["q1", "q2"] == spacetime.Model(str(SOURCE_DIR / "Models" /
                                                                     "double_pendulum.osim")).coordinate_names
    assert r.q.shape[1] == r.qd.shape[1] == r.qdd.shape[1] == r.tau.shape[1] == len(r.coordinate_names)
    q2 = r.coordinate_names.index("q2")
    assert np.array_equal(r.q[:, q2], r.solution.column("/jointset/elbow/q2/value"))


def test_result_dataframe_has_a_time_index_and_quantity_coordinate_columns(double_pendulum_result):
    pandas = pytest.importorskip("pandas")
    r = double_pendulum_result
    frame = r.dataframe()
    assert isinstance(frame, pandas.DataFrame) and frame.index.name == "time"
    assert np.array_equal(frame.index.to_numpy(), r.times)
    assert list(frame["q"].columns) == r.coordinate_names
    assert np.array_equal(frame["tau"]["q1"].to_numpy(), r.tau[:, 0])
    assert list(frame.columns.get_level_values(0).unique()) == ["q", "qd", "qdd", "tau"]  # no contact


def test_result_dataframe_without_pandas_raises_an_import_error_saying_so(double_pendulum_result, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)  # what an interpreter without pandas does on import
    with pytest.raises(ImportError, match="needs pandas"):
        double_pendulum_result.dataframe()


# The methods called with nothing: each does something or builds something new. What only reads
# is a property; a method that reads takes what to read (text(name), columns(contains)).
ACTIONS = {"validate", "dataframe"}


def takes_nothing(method):
    """Whether a method has no parameter but self: a Python function by its code, a pybind11 one
    by the signatures its doc starts with (overloads numbered)."""
    if hasattr(method, "__code__"):
        return method.__code__.co_argcount == 1
    only_self = re.compile(rf"^(\d+\. )?{method.__name__}\(self: [\w.]+\) ->")
    return any(only_self.match(line) for line in (method.__doc__ or "").splitlines())


def test_read_only_data_are_properties_and_actions_are_methods():
    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    assert {p["name"] for p in tool.property_info} == set(tool.property_names)
    model = spacetime.Model(str(SOURCE_DIR / "Models" / "double_pendulum.osim"))
    assert [j["name"] for j in model.joints] == ["shoulder", "elbow"] and model.coordinate_names == ["q1", "q2"]
    assert takes_nothing(spacetime.Component.validate) and not takes_nothing(spacetime.Component.to_xml)
    readers = []
    for cls in (spacetime.Component, spacetime.SpacetimeTool, spacetime.Model, spacetime.Trajectory, spacetime.Result,
                spacetime.Coordinate, spacetime.Marker, spacetime.Point, spacetime.ProblemInfo):
        for name in dir(cls):
            attr = getattr(cls, name)
            if not name.startswith("_") and callable(attr) and takes_nothing(attr) and name not in ACTIONS:
                readers.append(f"{cls.__name__}.{name}()")
    assert readers == []


_INTERRUPTED_RUN = """
import json, sys
import spacetime
tool = spacetime.load_setup(sys.argv[1])
try:
    tool.run(sys.argv[2])
    print(json.dumps({"raised": None}))
except spacetime.Interrupted as e:
    r = e.result
    print(json.dumps({"raised": "Interrupted", "keyboard_interrupt": isinstance(e, KeyboardInterrupt),
                      "status": r.status, "during": r.interrupted_during, "iterations": r.iterations,
                      "message": str(e)}))
"""


def test_ctrl_c_stops_run_and_raises_interrupted_with_the_written_result(source_dir, tmp_path):
    """SIGINT to a Python process in tool.run(): the solve stops at the end of its iteration, the
    results are written with status Interrupted, and run() raises spacetime.Interrupted (a
    KeyboardInterrupt) carrying that Result."""
    import json
    import signal
    import subprocess
    import sys
    import time

    script = tmp_path / "run.py"
    script.write_text(_INTERRUPTED_RUN)
    err = tmp_path / "err"
    with open(err, "w") as err_file:
        child = subprocess.Popen([sys.executable, str(script), str(source_dir / "Setups" / "luxo_jump.xml"),
                                  str(tmp_path / "results")], stdout=subprocess.PIPE, stderr=err_file, text=True)
        deadline = time.time() + 60
        while "iter    5" not in err.read_text() and time.time() < deadline and child.poll() is None:
            time.sleep(0.02)
        child.send_signal(signal.SIGINT)
        out, _ = child.communicate(timeout=120)
    assert child.returncode == 0, err.read_text()
    report = json.loads(out.strip().splitlines()[-1])
    assert report["raised"] == "Interrupted" and report["keyboard_interrupt"]
    assert report["status"] == "Interrupted" and report["during"] == "the solve"
    assert report["iterations"] >= 5
    summary = json.loads((tmp_path / "results" / "summary.json").read_text())
    assert summary["status"] == "Interrupted" and summary["iterations"] == report["iterations"]
    assert f"at iteration {report['iterations']}" in report["message"]
