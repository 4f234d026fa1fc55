"""Objectives and constraints written in Python: registered under a tag, used from setup files and
from Python, differentiated by the same point-local central differences as C++ components."""
import gc

import numpy as np
import pytest

import spacetime
from conftest import DOUBLE_PENDULUM, SOURCE_DIR

MODEL = SOURCE_DIR / "Models" / "double_pendulum.osim"


@spacetime.register
class PythonEffort(spacetime.Objective):
    """Integral of the squared generalized forces (written in Python; C++: Effort)."""

    properties = {"coordinates": spacetime.Property("strings", [], "Coordinates whose force counts; empty: actuated.")}

    def initialize(self, info):
        names = self["coordinates"]
        model = info.model
        self.indices = ([model.coordinate_index(n) for n in names] if names
                        else [i for i, c in enumerate(model.coordinates) if c.actuated])
        self.calls = 0

    def integrand(self, point):
        self.calls += 1
        tau = point.tau
        return float(sum(tau[i] * tau[i] for i in self.indices))


@spacetime.register
class PythonTorqueLimit(spacetime.PathConstraint):
    """|tau_i| <= limit at every evaluation point (written in Python; C++: GeneralizedForceBounds)."""

    properties = {"limit": spacetime.Property("number", 100.0, "Largest |tau| (N m).", required=True)}

    def num_rows(self):
        return 2

    def bounds(self):
        return [-self["limit"]] * 2, [self["limit"]] * 2

    def evaluate(self, point):
        return point.tau


@spacetime.register
class PythonMidPose(spacetime.PointConstraint):
    """q_i(time) = value at one time (written in Python; C++: PoseAtTime)."""

    properties = {"time": spacetime.Property("number", 0.5, "When (s)."),
                  "coordinate": spacetime.Property("string", "q1", "Which coordinate."),
                  "value": spacetime.Property("number", 0.0, "Its value there.")}

    def initialize(self, info):
        self.index = info.model.coordinate_index(self["coordinate"])

    def times(self):
        return [self["time"]]

    def num_rows(self):
        return 1

    def bounds(self):
        return [self["value"]], [self["value"]]

    def evaluate(self, point):
        return [point.q[self.index]]

    def row_name(self, row):
        return self["coordinate"] + " value"


@spacetime.register
class PythonTipAbove(spacetime.PointConstraint):
    """The tip marker at least `height` high at the end (uses the point's model)."""

    properties = {"height": spacetime.Property("number", 1.9, "Lowest height (m).")}

    def times(self):
        return ["end"]

    def num_rows(self):
        return 1

    def bounds(self):
        return [self["height"]], [np.inf]

    def evaluate(self, point):
        assert point.model.num_coordinates == 2
        return [point.marker_position("tip")[1]]


@spacetime.register
class PythonTurn(spacetime.MultiPointConstraint):
    """q1(time) - q1(start) = turn, over both points together (the kind of C++'s Periodicity)."""

    properties = {"time": spacetime.Property("number", 0.5, "When the turn is measured (s)."),
                  "turn": spacetime.Property("number", 0.0, "q1(time) - q1(start) (rad).")}

    def initialize(self, info):
        self.calls = 0

    def times(self):
        return ["start", self["time"]]

    def num_rows(self):
        return 1

    def bounds(self):
        return [self["turn"]], [self["turn"]]

    def evaluate(self, points):
        self.calls += 1
        assert len(points) == 2 and points[0].time == 0 and points[1].time == pytest.approx(self["time"])
        return [points[1].q[0] - points[0].q[0]]


class ExactPythonEffort(PythonEffort):
    """PythonEffort with its exact gradient (the Hessian is still differences of it)."""

    def integrand_gradient(self, point):
        gradient = np.zeros(len(point.tau))
        gradient[self.indices] = 2 * point.tau[self.indices]
        return {"tau": gradient}


def python_setup(tmp_path, objective_xml, extra_constraints=""):
    """The double pendulum setup with its objective replaced (and constraints added), written
    where the model path still resolves."""
    text = (DOUBLE_PENDULUM.read_text()
            .replace("../Models/double_pendulum.osim", str(MODEL))
            .replace('<Effort name="effort"/>', objective_xml)
            .replace("</constraints>", extra_constraints + "</constraints>"))
    path = tmp_path / "setup.xml"
    path.write_text(text)
    return str(path)


def test_a_python_effort_in_a_setup_file_gets_the_cpp_answer(double_pendulum_result, tmp_path):
    tool = spacetime.load_setup(python_setup(tmp_path, '<PythonEffort name="effort"><coordinates>q1 q2</coordinates>'
                                                       '</PythonEffort>'))
    objective = tool["objectives"][0]
    assert isinstance(objective, PythonEffort) and objective["coordinates"] == ["q1", "q2"]
    tool["num_threads"] = 2  # Python terms run on the solving thread; the point threads need no GIL
    result = tool.run(str(tmp_path / "results"))
    # Central differences of the integrand leave the dual infeasibility near 1e-7, so Ipopt may
    # stop at its acceptable level rather than at 1e-8; the optimum is the same.
    assert result.status in ("Solve_Succeeded", "Solved_To_Acceptable_Level")
    assert result.objective == pytest.approx(double_pendulum_result.objective, rel=1e-6)
    assert np.allclose(result.q, double_pendulum_result.q, atol=1e-4)
    assert result.verification["passed"]
    assert objective.calls > 1000  # the default derivatives evaluate the Python integrand per point


def test_a_python_effort_built_in_python_gets_the_cpp_answer(double_pendulum_result, tmp_path):
    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    tool.remove("objectives", "effort")
    tool.add("objectives", PythonEffort("python_effort"))
    result = tool.run(str(tmp_path))
    assert list(result.objective_breakdown) == ["python_effort"]
    assert result.objective == pytest.approx(double_pendulum_result.objective, rel=1e-6)


def test_a_python_path_constraint_gets_the_cpp_answer(tmp_path):
    """The torque limit of 30 N m is active (the unbounded optimum needs about 40 N m)."""
    cpp = spacetime.load_setup(str(DOUBLE_PENDULUM))
    cpp["constraints"][2]["lower"] = [-30, -30]
    cpp["constraints"][2]["upper"] = [30, 30]
    expected = cpp.run(str(tmp_path / "cpp"))
    assert expected.success and expected.objective > 542.6

    tool = spacetime.load_setup(python_setup(tmp_path, '<Effort name="effort"/>',
                                             '<PythonTorqueLimit name="python_limit"><limit>30</limit>'
                                             '</PythonTorqueLimit>'))
    result = tool.run(str(tmp_path / "python"))
    assert result.status in ("Solve_Succeeded", "Solved_To_Acceptable_Level")
    assert result.objective == pytest.approx(expected.objective, rel=1e-6)
    # The same motion and forces (the bound holds at the evaluation points; the rows of
    # solution.sto include the nodes too).
    assert np.allclose(result.tau, expected.tau, atol=1e-3)
    assert np.max(np.abs(expected.tau)) > 29.99


def test_a_python_point_constraint_gets_the_cpp_answer(tmp_path):
    """The swing-up passing q1 = 0.3 rad at t = 0.5 s: PoseAtTime in C++, PythonMidPose in Python."""
    cpp = spacetime.load_setup(str(DOUBLE_PENDULUM))
    cpp.add("constraints", spacetime.create("PoseAtTime", "middle", time="0.5", coordinates=["q1"], values=[0.3]))
    expected = cpp.run(str(tmp_path / "cpp"))
    assert expected.success
    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    tool.add("constraints", spacetime.create("PythonMidPose", "middle", time=0.5, coordinate="q1", value=0.3))
    tool.add("constraints", PythonTipAbove("tip_above"))  # inactive: the tip ends upright at 2 m
    result = tool.run(str(tmp_path / "python"))
    # Second differences of the tip's height leave Ipopt at its acceptable level at worst.
    assert result.status in ("Solve_Succeeded", "Solved_To_Acceptable_Level")
    assert result.objective == pytest.approx(expected.objective, rel=1e-6)
    assert expected.objective > 542.6  # the constraint changed the motion
    row = int(np.argmin(np.abs(result.times - 0.5)))
    assert result.times[row] == pytest.approx(0.5, abs=1e-12) and result.q[row, 0] == pytest.approx(0.3, abs=1e-8)


def test_a_python_multi_point_constraint_gets_the_cpp_answer(tmp_path):
    """q1(0.5) - q1(0) = 0.3 + pi/2 from the hanging start is the point constraint q1(0.5) = 0.3."""
    cpp = spacetime.load_setup(str(DOUBLE_PENDULUM))
    cpp.add("constraints", spacetime.create("PoseAtTime", "middle", time="0.5", coordinates=["q1"], values=[0.3]))
    expected = cpp.run(str(tmp_path / "cpp"))
    assert expected.success and expected.objective > 542.6  # the constraint changed the motion
    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    turn = tool.add("constraints", PythonTurn("turn", time=0.5, turn=0.3 + np.pi / 2))
    result = tool.run(str(tmp_path / "python"))
    assert result.status in ("Solve_Succeeded", "Solved_To_Acceptable_Level")
    assert result.objective == pytest.approx(expected.objective, rel=1e-6)
    assert turn.calls > 0


def test_an_exact_python_gradient_gives_the_same_optimum(double_pendulum_result, tmp_path):
    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    tool["objectives"] = [ExactPythonEffort("exact")]
    result = tool.run(str(tmp_path))
    assert result.success
    assert result.objective == pytest.approx(double_pendulum_result.objective, rel=1e-9)


class PythonFinalTime(spacetime.Objective):
    """The duration tf - t0 (an endpoint term, no integral; C++: FinalTime)."""

    def has_integral(self):
        return False

    def endpoint(self, initial_time, final_time):
        return final_time - initial_time


def test_a_python_endpoint_objective_gets_the_cpp_minimum_time(tmp_path):
    setup = SOURCE_DIR / "Setups" / "sliding_mass_mintime.xml"
    expected = spacetime.load_setup(str(setup)).run(str(tmp_path / "cpp"))
    tool = spacetime.load_setup(str(setup))
    tool["objectives"] = [PythonFinalTime("python_time")]  # its derivative: a central difference in tf
    result = tool.run(str(tmp_path / "python"))
    assert result.success
    assert result.objective == pytest.approx(expected.objective, rel=1e-6)
    assert result.final_time == pytest.approx(expected.final_time, rel=1e-6)


def test_python_component_properties_are_xml_properties(tmp_path):
    effort = spacetime.create("PythonEffort", "e", coordinates=["q2"], weight=3)
    assert effort.type_name == "PythonEffort" and effort.kind == "Objective"
    assert effort.property_names == ["weight", "coordinates"]
    xml = effort.to_xml()
    assert '<PythonEffort name="e">' in xml and "<coordinates>q2</coordinates>" in xml and "<weight>3</weight>" in xml
    types = {t["type"]: t for t in spacetime.list_types()}
    assert types["PythonTorqueLimit"]["kind"] == "Constraint"
    assert types["PythonTorqueLimit"]["doc"].startswith("|tau_i| <= limit")
    with pytest.raises(spacetime.Error, match="missing required property <limit>"):
        spacetime.load_setup(python_setup(tmp_path, '<Effort name="effort"/>',
                                          '<PythonTorqueLimit name="no_limit"/>'))


def test_a_python_exception_inside_the_solve_is_raised_by_run(tmp_path):
    class Failing(spacetime.Objective):
        def integrand(self, point):
            raise ValueError(f"no integrand at t = {point.time:.3f}")

    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    tool.add("objectives", Failing("failing"))
    with pytest.raises(ValueError, match="no integrand at t = "):
        tool.run(str(tmp_path))


def test_a_nan_from_a_python_objective_stops_the_solve_naming_it_and_the_time(tmp_path):
    class NanAfterHalfASecond(spacetime.Objective):
        def integrand(self, point):
            return float("nan") if point.time > 0.5 else 0.0

    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    tool.add("objectives", NanAfterHalfASecond("nan_late"))
    with pytest.raises(spacetime.Error, match=r"objective 'nan_late' \(NanAfterHalfASecond\) returned (a gradient entry )?nan at t = 0\.5\d* s"):
        tool.run(str(tmp_path / "results"))
    assert not (tmp_path / "results" / "summary.json").exists()  # nothing half-true written


def test_a_nan_from_a_python_constraint_stops_the_solve_naming_it_its_row_and_the_time(tmp_path):
    class NanLimitAfterHalfASecond(spacetime.PathConstraint):
        def num_rows(self):
            return 2

        def bounds(self):
            return [-1e3] * 2, [1e3] * 2

        def evaluate(self, point):
            return [point.tau[0], float("nan") if point.time > 0.5 else point.tau[1]]

    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    tool.add("constraints", NanLimitAfterHalfASecond("nan_late"))
    with pytest.raises(spacetime.Error, match=r"constraint 'nan_late' \(NanLimitAfterHalfASecond\) returned nan in its "
                                              r"row 1 at t = 0\.5\d* s, from a finite motion there"):
        tool.run(str(tmp_path / "results"))
    assert not (tmp_path / "results" / "summary.json").exists()  # nothing half-true written


def test_a_python_component_outliving_its_setup_is_a_dead_reference():
    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    effort = tool.add("objectives", PythonEffort("python_effort"))
    assert tool["objectives"][1] is effort  # the same Python object, kept alive by the setup
    del tool
    gc.collect()
    with pytest.raises(spacetime.Error, match="deleted with the setup"):
        effort["weight"]
    assert repr(effort) == "<deleted component>"


@pytest.mark.parametrize("constraint", [PythonTorqueLimit("python_limit"), PythonTipAbove("tip_above"),
                                        PythonTurn("turn")], ids=["path", "point", "multi-point"])
def test_a_python_constraint_of_either_kind_outliving_its_setup_is_a_dead_reference(constraint):
    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    tool.add("constraints", constraint)
    del tool
    gc.collect()
    with pytest.raises(spacetime.Error, match="deleted with the setup"):
        constraint.name
    assert repr(constraint) == "<deleted component>"


def test_a_python_point_constraint_without_times_is_refused(tmp_path):
    class Timeless(spacetime.PointConstraint):
        def num_rows(self):
            return 1

        def bounds(self):
            return [0], [0]

        def evaluate(self, point):
            return [point.q[0]]

    tool = spacetime.load_setup(str(DOUBLE_PENDULUM))
    tool.add("constraints", Timeless("timeless"))
    with pytest.raises(spacetime.Error, match=r"must define times\(self\)"):
        tool.run(str(tmp_path))


def test_register_takes_only_the_python_bases():
    class NotAComponent:
        pass

    with pytest.raises(TypeError, match="PathConstraint, PointConstraint or MultiPointConstraint"):
        spacetime.register(NotAComponent)
