"""spacetime: predictive simulation of motion by spacetime trajectory optimization.

The C++ core (setups, models, the transcription, Ipopt, the forward-dynamics verifier) bound with
pybind11, plus components written in Python::

    import spacetime
    tool = spacetime.load_setup("Setups/double_pendulum_swingup.xml")
    tool["num_threads"] = 2                       # properties by name: typed values or XML text
    result = tool.run("/tmp/out")                 # solution.sto, summary.json, ... written there
    print(result.objective, result.q.shape, result.verification["passed"])

An objective written in Python (registered under its class name, usable from setup files)::

    class SquaredTorque(spacetime.Objective):
        \"\"\"Integral of the squared generalized forces.\"\"\"
        properties = {"scale": spacetime.Property("number", 1.0, "Multiplies the integrand.")}
        def integrand(self, point):
            return self["scale"] * float(point.tau @ point.tau)
    spacetime.register(SquaredTorque)

Its derivatives come from the Objective base's point-local central differences (as for a C++
objective that gives only its integrand); define ``integrand_gradient(point)`` returning
``{"tau": ...}`` (any of q, qd, qdd, tau) to give them exactly.
"""
from ._spacetime import (  # noqa: F401  (re-exported)
    Component,
    Coordinate,
    Error,
    InputError,
    Marker,
    Model,
    Point,
    ProblemInfo,
    Result,
    SpacetimeStudy,
    SpacetimeTool,
    Trajectory,
    __version__,
    list_types,
    load_library,
    load_setup,
    load_study,
    marker_force_column,
    read_sto,
    set_log_level,
    type_names,
    write_sto,
)
from . import _spacetime

__all__ = [
    "Component", "Coordinate", "Error", "InputError", "Interrupted", "Marker", "Model", "MultiPointConstraint", "Objective",
    "PathConstraint", "Point", "PointConstraint", "ProblemInfo", "Property", "Result", "SpacetimeStudy", "SpacetimeTool",
    "Trajectory", "create", "list_types", "load_library", "load_setup", "load_study", "read_sto", "register", "run_study",
    "set_log_level", "type_names", "write_sto",
]



class Interrupted(KeyboardInterrupt):
    """Ctrl-C (or SIGTERM) stopped :meth:`SpacetimeTool.run` at the end of a solver iteration.

    The results were written as they stood, with status ``Interrupted``; ``result`` is that
    :class:`Result` (its ``status`` is ``"Interrupted"``, ``interrupted_during`` says which solve).
    A ``KeyboardInterrupt``, so code that does not look for it stops as on any other Ctrl-C."""

    result = None


# Property types a Python component may declare, as the C++ Property<T> they become.
PROPERTY_TYPES = ("number", "int", "bool", "string", "numbers", "ints", "bools", "strings")


class Property:
    """A property of a Python-defined component, declared in its class's ``properties`` dict.

    ``type`` is one of PROPERTY_TYPES (number = float, numbers = list of floats, ...); ``size`` is
    the exact count a list must have (-1: any). In XML it is a child element like any other:
    ``<scale>2</scale>``.
    """

    def __init__(self, type, default=None, doc="", required=False, size=-1):
        if type not in PROPERTY_TYPES:
            raise ValueError(f"unknown property type {type!r}; expected one of {', '.join(PROPERTY_TYPES)}")
        self.type = type
        self.default = default
        self.doc = doc
        self.required = required
        self.size = size


def _declared_properties(cls):
    """The ``properties`` of a class and its bases, bases first, in declaration order."""
    merged = {}
    for klass in reversed(cls.__mro__):
        merged.update(klass.__dict__.get("properties", {}))
    return merged


def _setup_python_component(self, name, values):
    cls = type(self)
    self._set_tag(cls.__dict__.get("tag", cls.__name__))
    for prop_name, prop in _declared_properties(cls).items():
        self._add_property(prop_name, prop.type, prop.default, prop.doc, prop.required, prop.size)
    if name is not None:
        self.name = name
    for key, value in values.items():
        self[key] = value


class Objective(_spacetime.Objective):
    """Base of objectives written in Python: J = weight * (integral of integrand dt + endpoint).

    Override ``integrand(self, point)`` (a float from point.q, qd, qdd, tau, time); optionally
    ``initialize(self, info)`` (resolve names against info.model), ``integrand_gradient(self,
    point)`` (dict of q/qd/qdd/tau derivatives), ``integrand_uses_tau(self)``, ``has_integral(self)``,
    ``endpoint(self, t0, tf)``, ``endpoint_derivative(self, t0, tf)``, ``validate(self)``. Declare
    properties in a class dict ``properties`` of :class:`Property`; read them with ``self["name"]``.
    The XML tag is the class name (or a class attribute ``tag``).
    """

    properties = {}

    def __init__(self, name=None, **values):
        super().__init__()
        _setup_python_component(self, name, values)


class PathConstraint(_spacetime.PathConstraint):
    """Base of path constraints written in Python: lower <= evaluate(point) <= upper at every
    evaluation point.

    Override ``num_rows(self)``, ``bounds(self)`` -> (lower, upper) and ``evaluate(self, point)``
    -> num_rows values; optionally ``applies_at(self, t)`` (False: not at the point at t seconds),
    ``row_name(self, r)``, ``initialize(self, info)``, ``validate(self)``. Its derivatives are
    point-local central differences, as for a C++ constraint that gives only its values.
    """

    properties = {}

    def __init__(self, name=None, **values):
        super().__init__()
        _setup_python_component(self, name, values)


class PointConstraint(_spacetime.PointConstraint):
    """Base of point constraints written in Python: lower <= evaluate(point) <= upper at each of
    ``times(self)``, a list of "start", "end" or seconds.

    Override ``times(self)``, ``num_rows(self)``, ``bounds(self)`` and ``evaluate(self, point)``;
    optionally ``row_name(self, r)``, ``initialize(self, info)``, ``validate(self)``, as for
    :class:`PathConstraint`.
    """

    properties = {}

    def __init__(self, name=None, **values):
        super().__init__()
        _setup_python_component(self, name, values)


class MultiPointConstraint(_spacetime.MultiPointConstraint):
    """Base of multi-point constraints written in Python: lower <= evaluate(points) <= upper once
    over all of ``times(self)`` together (e.g. q(end) - q(start) = 0).

    Override ``times(self)``, ``num_rows(self)``, ``bounds(self)`` and ``evaluate(self, points)``
    (``points``: one per time, in that order); optionally ``row_name(self, r)``,
    ``initialize(self, info)``, ``validate(self)``, as for :class:`PathConstraint`.
    """

    properties = {}

    def __init__(self, name=None, **values):
        super().__init__()
        _setup_python_component(self, name, values)


_CONSTRAINT_KINDS = (PathConstraint, PointConstraint, MultiPointConstraint)
_python_types = {}  # tag -> class registered from Python


def register(cls, doc=None):
    """Registers a Python Objective, PathConstraint, PointConstraint or MultiPointConstraint
    subclass under its tag (class name, or ``tag``), so setup files and :func:`create` can use it.
    Registering the same class again does nothing. Returns the class (usable as a decorator)."""
    if not (isinstance(cls, type) and issubclass(cls, (Objective,) + _CONSTRAINT_KINDS)):
        raise TypeError("register() takes a subclass of spacetime.Objective, PathConstraint, PointConstraint or "
                        "MultiPointConstraint")
    tag = cls.__dict__.get("tag", cls.__name__)
    if _python_types.get(tag) is cls:
        return cls
    if doc is None:
        doc = (cls.__doc__ or "").strip().splitlines()[0] if (cls.__doc__ or "").strip() else "(written in Python)"
    _spacetime._register(cls, doc)
    _python_types[tag] = cls
    return cls


def _result_dataframe(self):
    """The solution as a pandas DataFrame: one row per time (the index, named "time"), columns
    labelled (quantity, name): ("q", coordinate), likewise "qd", "qdd" and "tau", and
    ("contact_forces", column label) for each marker force. ``frame["q"]`` is q with its
    coordinates' names. Raises ImportError when pandas is not installed."""
    try:
        import pandas
    except ImportError as e:
        raise ImportError("Result.dataframe() needs pandas, which is not installed (Debian: apt install "
                          "python3-pandas; else pip install pandas); the arrays q, qd, qdd and tau, with "
                          "coordinate_names, need nothing more") from e
    columns = {}
    for quantity in ("q", "qd", "qdd", "tau"):
        values = getattr(self, quantity)
        for j, name in enumerate(self.coordinate_names):
            columns[(quantity, name)] = values[:, j]
    for label, values in self.contact_forces.items():
        columns[("contact_forces", label)] = values
    return pandas.DataFrame(columns, index=pandas.Index(self.times, name="time"))


# A method of the C++ Result written here: pandas is optional, and easier used from Python.
Result.dataframe = _result_dataframe


def create(type, name=None, **values):
    """A new component of a registered type (C++ or Python), with ``name`` and properties set:
    ``create("Effort", "fuel", weight=2)``."""
    if type in _python_types:
        return _python_types[type](name, **values)
    component = _spacetime._create(type)
    if name is not None:
        component.name = name
    for key, value in values.items():
        component[key] = value
    return component


def run_study(study_file, scheduler=None, workers=None, resume=False, libraries=(), progress=True, log_level="warn"):
    """Runs a study file's variants as tasks on Dask (what ``spacetime-tool study`` does); see
    spacetime.study.run_study. Imported here on first use, so that Dask is needed only by studies."""
    from .study import run_study as run
    return run(study_file, scheduler, workers, resume, libraries, progress, log_level)
