#include "PythonComponents.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <mutex>

#include "Core/Common/Error.h"

namespace spacetime::python {

// ---- References and ownership --------------------------------------------------------------------

bool pythonAlive() { return Py_IsInitialized() && !_Py_IsFinalizing(); }

namespace {
/// The C++ value and holder of a pybind11 object of one bound (single-inheritance) class.
py::detail::value_and_holder valueAndHolder(py::handle object) {
  auto* inst = reinterpret_cast<py::detail::instance*>(object.ptr());
  const auto& types = py::detail::all_type_info(Py_TYPE(object.ptr()));
  if (types.size() != 1) throw Error("a component's Python class must derive from exactly one spacetime class");
  return inst->get_value_and_holder(types[0]);
}
}  // namespace

PythonRef::PythonRef(py::handle object) : object_(object) { object_.inc_ref(); }

PythonRef::~PythonRef() {
  if (!pythonAlive()) return;  // at process exit: leak rather than touch a dead interpreter
  py::gil_scoped_acquire gil;
  object_.dec_ref();
}

void PythonComponent::adopt(py::handle instance) { self_ = std::make_unique<PythonRef>(instance); }

Component* deadObjective() {
  static PyObjective* dead = new PyObjective();  // never deleted: Python objects may point at it
  return dead;
}

Component* deadPathConstraint() {
  static PyPathConstraint* dead = new PyPathConstraint();
  return dead;
}

Component* deadPointConstraint() {
  static PyPointConstraint* dead = new PyPointConstraint();
  return dead;
}

Component* deadMultiPointConstraint() {
  static PyMultiPointConstraint* dead = new PyMultiPointConstraint();
  return dead;
}

bool isDeadComponent(const Component* c) {
  return c == deadObjective() || c == deadPathConstraint() || c == deadPointConstraint() ||
         c == deadMultiPointConstraint();
}

void PythonComponent::release(void* deadValue) {
  if (!self_) return;
  if (!pythonAlive()) {
    (void)self_.release();  // leaked on purpose (see PythonRef)
    return;
  }
  py::gil_scoped_acquire gil;
  // The Python object may outlive this C++ object (another variable refers to it): point it at a
  // placeholder that is never deleted (componentRef raises for it) instead of freed memory. (A
  // null value pointer would not do: pybind11 allocates a fresh, uninitialized one on use.)
  auto* inst = reinterpret_cast<py::detail::instance*>(self_->get().ptr());
  py::detail::value_and_holder vh = valueAndHolder(self_->get());
  if (vh.value_ptr()) {
    if (vh.instance_registered()) {
      py::detail::deregister_instance(inst, vh.value_ptr(), vh.type);
      vh.set_instance_registered(false);
    }
    vh.value_ptr() = deadValue;
  }
  self_.reset();
}

void checkOwnedByPython(py::handle object) {
  Component* component = object.cast<Component*>();
  if (!component) throw Error("expected a component, got None");
  py::detail::value_and_holder vh = valueAndHolder(object);
  // Every bound component class uses a std::unique_ptr holder: one pointer, whatever its T.
  if (!vh.holder_constructed() || !vh.holder<std::unique_ptr<Component>>())
    throw Error("the component '" + component->name() +
                "' already belongs to a setup (or is a reference into one): remove it from there first, or "
                "create a new one");
}

std::unique_ptr<Component> takeOwnership(py::handle object) {
  checkOwnedByPython(object);
  Component* component = object.cast<Component*>();
  auto* inst = reinterpret_cast<py::detail::instance*>(object.ptr());
  py::detail::value_and_holder vh = valueAndHolder(object);
  (void)vh.holder<std::unique_ptr<Component>>().release();
  inst->owned = false;
  if (auto* python = dynamic_cast<PythonComponent*>(component)) python->adopt(object);
  return std::unique_ptr<Component>(component);
}

py::object returnOwnership(std::unique_ptr<Component> component) {
  auto* python = dynamic_cast<PythonComponent*>(component.get());
  // A reference cast finds the Python object already registered for this component, if any.
  py::object object = python && python->instance() ? py::reinterpret_borrow<py::object>(python->instance())
                                                   : py::cast(component.get(), py::return_value_policy::reference);
  auto* inst = reinterpret_cast<py::detail::instance*>(object.ptr());
  py::detail::value_and_holder vh = valueAndHolder(object);
  if (vh.holder_constructed()) {
    vh.holder<std::unique_ptr<Component>>().reset(component.release());  // the one takeOwnership emptied
  } else {
    new (std::addressof(vh.holder<std::unique_ptr<Component>>())) std::unique_ptr<Component>(component.release());
    vh.set_holder_constructed();
  }
  inst->owned = true;
  if (python) python->disown();  // after `object` took its own reference
  return object;
}

py::object componentToPython(Component* component, py::handle parent) {
  if (auto* python = dynamic_cast<PythonComponent*>(component))
    if (python->instance()) return py::reinterpret_borrow<py::object>(python->instance());
  return py::cast(component, py::return_value_policy::reference_internal, parent);
}

// ---- Python errors raised inside a solve --------------------------------------------------------

namespace {
std::exception_ptr pendingError;  // guarded by the GIL
}  // namespace

void rememberCurrentError() {
  if (!pendingError) pendingError = std::current_exception();
}

void clearPendingError() { pendingError = nullptr; }

void raisePendingError() {
  if (!pendingError) return;
  std::exception_ptr error = pendingError;
  pendingError = nullptr;
  std::rethrow_exception(error);
}

namespace {

/// Runs `f` (which calls into Python) with the GIL held. An exception is remembered (Ipopt
/// swallows exceptions thrown through it) so that `run` can raise it afterwards; a Python one
/// continues as an Error naming the component and the method.
template <class F>
auto withPython(const Component& component, const char* method, F&& f) -> decltype(f()) {
  py::gil_scoped_acquire gil;
  try {
    return f();
  } catch (py::error_already_set& e) {
    rememberCurrentError();
    throw Error("Python " + component.kind() + " '" + component.name() + "' (" + component.typeName() + ")." + method +
                ": " + e.what());
  } catch (...) {  // an Error, or py::cast_error for a wrong return type
    rememberCurrentError();
    throw;
  }
}

}  // namespace

// ---- What Python terms see ------------------------------------------------------------------------

PythonPoint toPythonPoint(const PointState& point) {
  PythonPoint p;
  p.time = point.time;
  p.q = point.q;
  p.qd = point.qd;
  p.qdd = point.qdd;
  p.tau = point.tau;
  p.model = &point.model;
  p.data = &point.data;
  return p;
}

PythonProblemInfo toPythonProblemInfo(const ProblemInfo& info) {
  PythonProblemInfo p;
  p.model = ModelHandle::view(info.model, nullptr);
  p.initialTime = info.initialTime;
  p.finalTime = info.finalTime;
  p.freeFinalTime = info.freeFinalTime;
  p.evaluationTimes = info.evaluationTimes;
  return p;
}

// ---- Properties declared in Python ------------------------------------------------------------------

namespace {
template <class T>
void addTyped(Component& owner, PythonComponent& python, const std::string& name, py::handle value,
              const std::string& doc, bool required, int size) {
  const T initial = value.is_none() ? T{} : value.cast<T>();
  python.dynamicProperties.push_back(std::make_unique<Property<T>>(
      &owner, name, initial, doc, required ? Required::Yes : Required::No, size));
}
}  // namespace

void addDynamicProperty(Component& owner, PythonComponent& python, const std::string& name, const std::string& type,
                        py::handle defaultValue, const std::string& doc, bool required, int size) {
  if (name.empty() || name == "name") throw Error("a property cannot be called '" + name + "'");
  if (owner.findProperty(name)) throw Error("'" + owner.typeName() + "' already has a property '" + name + "'");
  if (type == "number") addTyped<double>(owner, python, name, defaultValue, doc, required, size);
  else if (type == "int") addTyped<int>(owner, python, name, defaultValue, doc, required, size);
  else if (type == "bool") addTyped<bool>(owner, python, name, defaultValue, doc, required, size);
  else if (type == "string") addTyped<std::string>(owner, python, name, defaultValue, doc, required, size);
  else if (type == "numbers") addTyped<std::vector<double>>(owner, python, name, defaultValue, doc, required, size);
  else if (type == "ints") addTyped<std::vector<int>>(owner, python, name, defaultValue, doc, required, size);
  else if (type == "bools") addTyped<std::vector<bool>>(owner, python, name, defaultValue, doc, required, size);
  else if (type == "strings") addTyped<std::vector<std::string>>(owner, python, name, defaultValue, doc, required, size);
  else
    throw Error("unknown property type '" + type +
                "' (expected number, int, bool, string, numbers, ints, bools or strings)");
}

// ---- What every trampoline does -----------------------------------------------------------------------

namespace {
/// validate() and initialize(info) of a Python component of kind `Kind`: its Python method if it
/// has one, else nothing.
template <class Kind>
void validateInPython(const Kind& self) {
  withPython(self, "validate", [&] {
    if (py::function f = py::get_override(&self, "validate")) f();
  });
}

template <class Kind>
void initializeInPython(const Kind& self, const ProblemInfo& info) {
  withPython(self, "initialize", [&] {
    if (py::function f = py::get_override(&self, "initialize")) f(toPythonProblemInfo(info));
  });
}
}  // namespace

// ---- PyObjective --------------------------------------------------------------------------------------

PyObjective::~PyObjective() {
  if (this != deadObjective()) release(static_cast<Objective*>(static_cast<PyObjective*>(deadObjective())));
}

void PyObjective::validate() const { validateInPython<Objective>(*this); }

void PyObjective::initialize(const ProblemInfo& info) { initializeInPython<Objective>(*this, info); }

bool PyObjective::hasIntegral() const {
  return withPython(*this, "has_integral", [&] {
    py::function f = py::get_override(static_cast<const Objective*>(this), "has_integral");
    return f ? f().cast<bool>() : Objective::hasIntegral();
  });
}

double PyObjective::integrand(const PointState& point) const {
  return withPython(*this, "integrand", [&] {
    py::function f = py::get_override(static_cast<const Objective*>(this), "integrand");
    if (!f) throw Error("a Python Objective with an integral must define integrand(self, point)");
    return f(toPythonPoint(point)).cast<double>();
  });
}

void PyObjective::integrandGradient(const PointState& point, PointJacobian& gradient) const {
  withPython(*this, "integrand_gradient", [&] {
    py::function f = py::get_override(static_cast<const Objective*>(this), "integrand_gradient");
    if (!f) {
      Objective::integrandGradient(point, gradient);  // central differences of integrand()
      return;
    }
    // A dict with any of q, qd, qdd, tau: d integrand / d that input (n numbers); others are zero.
    const int n = static_cast<int>(point.q.size());
    gradient.resize(1, n);
    const py::dict blocks = f(toPythonPoint(point)).cast<py::dict>();
    Eigen::MatrixXd* targets[4] = {&gradient.q, &gradient.qd, &gradient.qdd, &gradient.tau};
    const char* names[4] = {"q", "qd", "qdd", "tau"};
    for (const auto& [key, value] : blocks) {
      const std::string k = key.cast<std::string>();
      int b = 0;
      while (b < 4 && k != names[b]) ++b;
      if (b == 4) throw Error("integrand_gradient returned the key '" + k + "' (expected q, qd, qdd or tau)");
      const Eigen::VectorXd v = value.cast<Eigen::VectorXd>();
      if (v.size() != n)
        throw Error("integrand_gradient['" + k + "'] has " + std::to_string(v.size()) + " entries, expected " +
                    std::to_string(n));
      targets[b]->row(0) = v.transpose();
    }
  });
}

bool PyObjective::integrandUsesTau() const {
  return withPython(*this, "integrand_uses_tau", [&] {
    py::function f = py::get_override(static_cast<const Objective*>(this), "integrand_uses_tau");
    return f ? f().cast<bool>() : Objective::integrandUsesTau();
  });
}

double PyObjective::endpoint(double initialTime, double finalTime) const {
  return withPython(*this, "endpoint", [&] {
    py::function f = py::get_override(static_cast<const Objective*>(this), "endpoint");
    return f ? f(initialTime, finalTime).cast<double>() : Objective::endpoint(initialTime, finalTime);
  });
}

double PyObjective::endpointDerivative(double initialTime, double finalTime) const {
  return withPython(*this, "endpoint_derivative", [&] {
    py::function f = py::get_override(static_cast<const Objective*>(this), "endpoint_derivative");
    if (f) return f(initialTime, finalTime).cast<double>();
    if (!py::get_override(static_cast<const Objective*>(this), "endpoint")) return 0.0;
    // Central difference of endpoint() in the final time.
    const double h = 6e-6 * std::max(1.0, std::abs(finalTime));
    return (endpoint(initialTime, finalTime + h) - endpoint(initialTime, finalTime - h)) / (2 * h);
  });
}

// ---- Python constraints -----------------------------------------------------------------------------

template <class Kind>
void PyConstraintOf<Kind>::validate() const {
  validateInPython<Kind>(*this);
}

template <class Kind>
void PyConstraintOf<Kind>::initialize(const ProblemInfo& info) {
  numRows_ = -1;
  initializeInPython<Kind>(*this, info);
}

template <class Kind>
int PyConstraintOf<Kind>::numRows() const {
  if (numRows_ >= 0) return numRows_;
  numRows_ = withPython(*this, "num_rows", [&] {
    py::function f = py::get_override(static_cast<const Kind*>(this), "num_rows");
    if (!f) throw Error("a Python constraint must define num_rows(self)");
    return f().template cast<int>();
  });
  return numRows_;
}

template <class Kind>
void PyConstraintOf<Kind>::bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  const int rows = numRows();
  withPython(*this, "bounds", [&] {
    py::function f = py::get_override(static_cast<const Kind*>(this), "bounds");
    if (!f) throw Error("a Python constraint must define bounds(self) -> (lower, upper)");
    const py::tuple pair = f().template cast<py::tuple>();
    if (pair.size() != 2) throw Error("bounds() must return (lower, upper)");
    lower = pair[0].template cast<Eigen::VectorXd>();
    upper = pair[1].template cast<Eigen::VectorXd>();
    if (lower.size() != rows || upper.size() != rows)
      throw Error("bounds() returned " + std::to_string(lower.size()) + " and " + std::to_string(upper.size()) +
                  " numbers, expected num_rows() = " + std::to_string(rows));
  });
}

template <class Kind>
std::string PyConstraintOf<Kind>::rowName(int row) const {
  return withPython(*this, "row_name", [&] {
    py::function f = py::get_override(static_cast<const Kind*>(this), "row_name");
    return f ? f(row).template cast<std::string>() : Kind::rowName(row);
  });
}

template class PyConstraintOf<PathConstraint>;
template class PyConstraintOf<PointConstraint>;
template class PyConstraintOf<MultiPointConstraint>;

namespace {
/// A Python constraint's evaluate(makeArgument()) (the argument made under the GIL): its values,
/// checked to be as many as `values`.
template <class Kind, class MakeArgument>
void evaluateInPython(const Kind& self, MakeArgument makeArgument, Eigen::Ref<Eigen::VectorXd> values) {
  withPython(self, "evaluate", [&] {
    py::function f = py::get_override(&self, "evaluate");
    if (!f) throw Error("a Python constraint must define evaluate(self, ...)");
    const Eigen::VectorXd v = f(makeArgument()).template cast<Eigen::VectorXd>();
    if (v.size() != values.size())
      throw Error("evaluate() returned " + std::to_string(v.size()) + " values, expected " +
                  std::to_string(values.size()));
    values = v;
  });
}

/// A Python constraint's times(): "start", "end" or seconds. `kindName` names its kind in errors.
template <class Kind>
std::vector<TimePoint> timesInPython(const Kind& self, const char* kindName) {
  return withPython(self, "times", [&] {
    std::vector<TimePoint> out;
    py::function f = py::get_override(&self, "times");
    if (!f) throw Error(std::string("a Python ") + kindName + " must define times(self)");
    for (py::handle item : f()) {
      TimePoint t;
      if (py::isinstance<py::str>(item)) {
        if (!TimePoint::parse(item.cast<std::string>(), t))
          throw Error("times() returned '" + item.cast<std::string>() + "' (expected start, end or seconds)");
      } else {
        t.kind = TimePoint::Kind::Seconds;
        t.seconds = item.cast<double>();
      }
      out.push_back(t);
    }
    return out;
  });
}
}  // namespace

PyPathConstraint::~PyPathConstraint() {
  if (this != deadPathConstraint())
    release(static_cast<PathConstraint*>(static_cast<PyPathConstraint*>(deadPathConstraint())));
}

void PyPathConstraint::evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const {
  evaluateInPython<PathConstraint>(*this, [&] { return toPythonPoint(point); }, values);
}

bool PyPathConstraint::appliesAt(double time, Side side) const {
  return withPython(*this, "applies_at", [&] {
    py::function f = py::get_override(static_cast<const PathConstraint*>(this), "applies_at");
    return f ? f(time).cast<bool>() : PathConstraint::appliesAt(time, side);
  });
}

PyPointConstraint::~PyPointConstraint() {
  if (this != deadPointConstraint())
    release(static_cast<PointConstraint*>(static_cast<PyPointConstraint*>(deadPointConstraint())));
}

std::vector<TimePoint> PyPointConstraint::times() const {
  return timesInPython<PointConstraint>(*this, "PointConstraint");
}

void PyPointConstraint::evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const {
  evaluateInPython<PointConstraint>(*this, [&] { return toPythonPoint(point); }, values);
}

PyMultiPointConstraint::~PyMultiPointConstraint() {
  if (this != deadMultiPointConstraint())
    release(static_cast<MultiPointConstraint*>(static_cast<PyMultiPointConstraint*>(deadMultiPointConstraint())));
}

std::vector<TimePoint> PyMultiPointConstraint::times() const {
  return timesInPython<MultiPointConstraint>(*this, "MultiPointConstraint");
}

void PyMultiPointConstraint::evaluate(const std::vector<PointState>& points,
                                      Eigen::Ref<Eigen::VectorXd> values) const {
  const auto pythonPoints = [&] {
    py::list list;
    for (const PointState& p : points) list.append(toPythonPoint(p));
    return list;
  };
  evaluateInPython<MultiPointConstraint>(*this, pythonPoints, values);
}

}  // namespace spacetime::python
