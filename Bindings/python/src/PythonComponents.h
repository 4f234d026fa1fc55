#pragma once
/// @file Components written in Python: the trampoline classes behind `spacetime.Objective`
/// and the three constraint kinds (`spacetime.PathConstraint`, ...), and the ownership rules
/// between Python and the C++ component tree.
///
/// Ownership. A component made in Python (`spacetime.create(...)`, or a Python subclass) is owned
/// by its Python object until it is added to another component (`tool.add("objectives", c)`,
/// `tool["solver"] = s`); then the tree owns it (takeOwnership) and the Python object becomes a
/// reference. Taken out again (`tool.remove(...)`, or replaced), it is its Python object's once
/// more (returnOwnership). A Python-defined component owned by C++ keeps its Python object alive (the
/// overrides live there) and, when C++ deletes it, turns that object into a dead reference (using
/// it raises instead of crashing).
///
/// Threads. SpacetimeProblem calls objectives and constraints only on the thread that solves
/// (ARCHITECTURE.md, "Threads"); `SpacetimeTool.run` releases the GIL and every call into Python
/// here takes it again, so any `num_threads` works with Python components (the point threads
/// only run inverse dynamics, in C++).
///
/// Errors. An exception inside a Python component's method is remembered (rememberCurrentError)
/// and goes on through the solver as a spacetime::Error; `run` raises the original afterwards.
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "Core/Component/Component.h"
#include "Core/Problem/Constraint.h"
#include "Core/Problem/Objective.h"
#include "ModelHandle.h"

namespace spacetime::python {

namespace py = pybind11;

/// Classes holding Python objects are hidden, as pybind11's own are (-fvisibility=hidden).
#define SPACETIME_PYTHON_HIDDEN __attribute__((visibility("hidden")))

/// A strong reference to a Python object that may be dropped from any thread and at process exit
/// (after the interpreter is gone it is leaked instead of decremented).
class SPACETIME_PYTHON_HIDDEN PythonRef {
 public:
  explicit PythonRef(py::handle object);
  ~PythonRef();
  PythonRef(const PythonRef&) = delete;
  PythonRef& operator=(const PythonRef&) = delete;
  py::handle get() const { return object_; }

 private:
  py::handle object_;
};

/// True while the interpreter runs (not before initialization or during/after finalization).
bool pythonAlive();

/// What Python-defined components share: the XML tag, the properties declared in Python, and the
/// strong reference to the Python object while the C++ tree owns it.
class SPACETIME_PYTHON_HIDDEN PythonComponent {
 public:
  virtual ~PythonComponent() = default;
  std::string tag;
  std::vector<std::unique_ptr<PropertyBase>> dynamicProperties;
  /// Called when C++ takes ownership: keep the Python object (and its overrides) alive.
  void adopt(py::handle instance);
  /// Called when C++ gives the component back to its Python object: the reference is dropped.
  void disown() { self_.reset(); }
  /// The Python object, when C++ owns this component (else none).
  py::handle instance() const { return self_ ? self_->get() : py::handle(); }

 protected:
  /// For the destructor of the C++ class: the Python object, if still referenced elsewhere,
  /// becomes a dead reference (its value pointer set to `deadValue`, a placeholder of the bound
  /// class's type); then the strong reference is dropped.
  void release(void* deadValue);

 private:
  std::unique_ptr<PythonRef> self_;
};

/// The placeholders dead Python references point at (see PythonComponent::release).
Component* deadObjective();
Component* deadPathConstraint();
Component* deadPointConstraint();
Component* deadMultiPointConstraint();
bool isDeadComponent(const Component* c);

/// Adds a property declared in Python to `owner`. `type` is one of number, int, bool, string,
/// numbers, ints, bools, strings; `defaultValue` a value of that type. Throws Error.
void addDynamicProperty(Component& owner, PythonComponent& python, const std::string& name, const std::string& type,
                        py::handle defaultValue, const std::string& doc, bool required, int size);

/// Moves the C++ component out of its Python object (which must own it) into a unique_ptr; the
/// Python object stays usable as a reference. Throws Error when it owns nothing (already in a
/// tree, or a reference).
std::unique_ptr<Component> takeOwnership(py::handle object);

/// Raises Error unless the Python object owns its component (a new one, not yet in a tree).
void checkOwnedByPython(py::handle object);

/// The inverse of takeOwnership, for a component taken out of a tree: its Python object (the one
/// Python already has, else a new one) owns it again, as a new component does. Returned so that
/// the component lives on while Python refers to it and is deleted with its last reference.
py::object returnOwnership(std::unique_ptr<Component> component);

/// The Python object for a component of the tree: the Python object of a Python-defined one,
/// else a new reference that keeps `parent` alive.
py::object componentToPython(Component* component, py::handle parent);

/// Remembers the exception being handled, if none is remembered yet (under the GIL): the first
/// error a Python component raised inside a solve.
void rememberCurrentError();
/// Forgets any remembered exception.
void clearPendingError();
/// Rethrows the remembered exception, if any (and forgets it).
void raisePendingError();

/// The Python view of one point of the motion (PointState): time, q, qd, qdd, tau as NumPy
/// arrays, and the model (valid only during the call it is passed to).
struct PythonPoint {
  double time = 0;
  Eigen::VectorXd q, qd, qdd, tau;
  const Model* model = nullptr;
  ModelData* data = nullptr;
};
PythonPoint toPythonPoint(const PointState& point);

/// The Python view of the ProblemInfo passed to initialize(): the model (valid during the call),
/// the time range and the evaluation times.
struct PythonProblemInfo {
  ModelHandle model;
  double initialTime = 0, finalTime = 0;
  bool freeFinalTime = false;
  std::vector<double> evaluationTimes;
};
PythonProblemInfo toPythonProblemInfo(const ProblemInfo& info);

/// `spacetime.Objective`: an Objective whose virtual functions Python subclasses override
/// (`integrand(point)`, optionally `integrand_gradient(point)`, `initialize(info)`,
/// `has_integral()`, `integrand_uses_tau()`, `endpoint(t0, tf)`, `endpoint_derivative(t0, tf)`,
/// `validate()`). Derivatives not given come from the Objective base: point-local central
/// differences of integrand(), the same as for C++ objectives.
class SPACETIME_PYTHON_HIDDEN PyObjective : public Objective, public PythonComponent {
 public:
  ~PyObjective() override;
  std::string typeName() const override { return tag.empty() ? "PythonObjective" : tag; }
  void validate() const override;
  void initialize(const ProblemInfo& info) override;
  bool hasIntegral() const override;
  double integrand(const PointState& point) const override;
  void integrandGradient(const PointState& point, PointJacobian& gradient) const override;
  bool integrandUsesTau() const override;
  double endpoint(double initialTime, double finalTime) const override;
  double endpointDerivative(double initialTime, double finalTime) const override;
};

/// What the Python constraints share: a constraint of kind `Kind` written in Python
/// (`num_rows()`, `bounds()` -> (lower, upper), and optionally `row_name(r)`, `initialize(info)`,
/// `validate()`). Its derivatives come from the kind's central differences.
template <class Kind>
class SPACETIME_PYTHON_HIDDEN PyConstraintOf : public Kind, public PythonComponent {
 public:
  std::string typeName() const override { return tag.empty() ? "PythonConstraint" : tag; }
  void validate() const override;
  void initialize(const ProblemInfo& info) override;
  int numRows() const override;
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  std::string rowName(int row) const override;

 private:
  mutable int numRows_ = -1;  ///< num_rows() cached after the first call
};

/// `spacetime.PathConstraint`: `evaluate(point)` -> values at every evaluation point, or where
/// the optional `applies_at(t)` says.
class SPACETIME_PYTHON_HIDDEN PyPathConstraint : public PyConstraintOf<PathConstraint> {
 public:
  ~PyPathConstraint() override;
  void evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const override;
  bool appliesAt(double time, Side side) const override;
};

/// `spacetime.PointConstraint`: `evaluate(point)` -> values at each of `times()` ("start", "end"
/// or seconds).
class SPACETIME_PYTHON_HIDDEN PyPointConstraint : public PyConstraintOf<PointConstraint> {
 public:
  ~PyPointConstraint() override;
  std::vector<TimePoint> times() const override;
  void evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const override;
};

/// `spacetime.MultiPointConstraint`: `evaluate(points)` -> values once over all of `times()`
/// together (a list of points, one per time, in that order).
class SPACETIME_PYTHON_HIDDEN PyMultiPointConstraint : public PyConstraintOf<MultiPointConstraint> {
 public:
  ~PyMultiPointConstraint() override;
  std::vector<TimePoint> times() const override;
  void evaluate(const std::vector<PointState>& points, Eigen::Ref<Eigen::VectorXd> values) const override;
};

}  // namespace spacetime::python
