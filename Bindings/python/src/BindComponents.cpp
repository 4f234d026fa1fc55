/// @file Python bindings of components, properties, the registry, setups and their runs.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "Bindings.h"
#include "Core/Common/Error.h"
#include "Core/Common/Interruption.h"
#include "Core/Common/Text.h"
#include "Core/Component/ComponentPath.h"
#include "Core/Component/PropertyText.h"
#include "Core/Component/Registry.h"
#include "Core/Component/XmlIO.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Core/Trajectory/SolutionColumns.h"
#include "Core/Verification/ForwardDynamicsVerifier.h"
#include "PythonComponents.h"

namespace spacetime::python {

namespace {

// ---- Properties by name -------------------------------------------------------------------------------

/// The C++ component of a Python object; raises for the Python object of a component written in
/// Python after the setup that owned it was deleted.
Component& componentRef(py::handle self) {
  Component* c = self.cast<Component*>();
  if (!c || isDeadComponent(c)) throw Error("this component was deleted with the setup that owned it");
  return *c;
}

PropertyBase& propertyOf(const Component& c, const std::string& name) {
  if (PropertyBase* p = c.findProperty(name)) return *p;
  std::vector<std::string> names{"name"};
  for (const PropertyBase* p : c.properties()) names.push_back(p->name());
  std::string hint = didYouMean(name, names);
  if (hint.empty()) hint = "; its properties: " + joinNames(names);
  throw Error("'" + c.typeName() + "' has no property '" + name + "'" + hint);
}

template <class T>
bool getTyped(PropertyBase& p, py::object& out) {
  if (auto* v = dynamic_cast<Property<T>*>(&p)) {
    out = py::cast(v->get());
    return true;
  }
  return false;
}

/// A property's value as a Python value: float, int, bool, str, list of those, a path's text,
/// a component or a tuple of components (references into this component; a tuple, not a list,
/// since changing it would not change the property: assignment, add and remove do).
py::object getProperty(Component& c, const std::string& name, py::handle self) {
  if (name == "name") return py::cast(c.name());
  PropertyBase& p = propertyOf(c, name);
  py::object out;
  if (getTyped<double>(p, out) || getTyped<int>(p, out) || getTyped<bool>(p, out) || getTyped<std::string>(p, out) ||
      getTyped<std::vector<double>>(p, out) || getTyped<std::vector<int>>(p, out) ||
      getTyped<std::vector<bool>>(p, out) || getTyped<std::vector<std::string>>(p, out))
    return out;
  if (auto* path = dynamic_cast<PathProperty*>(&p)) return py::cast(path->text());
  if (auto* held = dynamic_cast<ComponentPropertyBase*>(&p)) {
    const std::vector<Component*> components = held->components();
    if (held->isList()) {
      py::tuple items(components.size());
      for (size_t i = 0; i < components.size(); ++i) items[i] = componentToPython(components[i], self);
      return items;
    }
    return components.empty() ? py::none() : componentToPython(components[0], self);
  }
  throw Error("property '" + name + "' of '" + c.typeName() + "' has a type the bindings do not know");
}

/// Sets Property<T> from a Python value of type T, or from XML text (a str for a non-string T).
template <class T>
bool setTyped(PropertyBase& p, py::handle value) {
  auto* v = dynamic_cast<Property<T>*>(&p);
  if (!v) return false;
  if (py::isinstance<py::str>(value) && !std::is_same_v<T, std::string>) {
    const std::string problem = v->setFromText(value.cast<std::string>());
    if (!problem.empty())
      throw Error("property '" + p.name() + "': " + problem);
    return true;
  }
  T typed;
  try {
    typed = value.cast<T>();
  } catch (const py::cast_error&) {
    throw Error("property '" + p.name() + "' is " + p.typeDescription() + ", got a " +
                std::string(py::str(value.get_type().attr("__name__"))));
  }
  if constexpr (!std::is_same_v<T, double> && !std::is_same_v<T, int> && !std::is_same_v<T, bool> &&
                !std::is_same_v<T, std::string>) {
    if (v->requiredSize() >= 0 && static_cast<int>(typed.size()) != v->requiredSize())
      throw Error("property '" + p.name() + "' is " + p.typeDescription() + ", got " + std::to_string(typed.size()));
  }
  v->set(std::move(typed));
  return true;
}

/// The folder relative paths set from Python resolve against: the component's file, else the
/// working directory.
std::string baseFolderOf(const Component& c) {
  if (!c.source().file.empty()) return std::filesystem::absolute(c.source().file).parent_path().string();
  return std::filesystem::current_path().string();
}

// ---- Components held by components ------------------------------------------------------------

/// A property that holds components (one, or a list), whatever their kind: what placing,
/// removing and replacing them needs.
class HeldComponents {
 public:
  virtual ~HeldComponents() = default;
  virtual const ComponentPropertyBase& property() const = 0;
  virtual bool accepts(const Component& c) const = 0;
  /// Appends to the list, or sets the one component.
  virtual void put(std::unique_ptr<Component> c) = 0;
  /// Takes out item `i` of the list, or the one component (i = 0).
  virtual std::unique_ptr<Component> take(int i) = 0;
};

template <class T>
class HeldOf : public HeldComponents {
 public:
  HeldOf(ComponentProperty<T>* single, ComponentListProperty<T>* list) : single_(single), list_(list) {}
  const ComponentPropertyBase& property() const override {
    return single_ ? static_cast<const ComponentPropertyBase&>(*single_) : *list_;
  }
  bool accepts(const Component& c) const override { return dynamic_cast<const T*>(&c) != nullptr; }
  void put(std::unique_ptr<Component> c) override {
    std::unique_ptr<T> typed(dynamic_cast<T*>(c.release()));
    if (single_) single_->set(std::move(typed));
    else list_->add(std::move(typed));
  }
  std::unique_ptr<Component> take(int i) override { return single_ ? single_->take() : list_->take(i); }

 private:
  ComponentProperty<T>* single_;
  ComponentListProperty<T>* list_;
};

template <class T>
std::unique_ptr<HeldComponents> heldTyped(PropertyBase& p) {
  auto* single = dynamic_cast<ComponentProperty<T>*>(&p);
  auto* list = dynamic_cast<ComponentListProperty<T>*>(&p);
  if (!single && !list) return nullptr;
  return std::make_unique<HeldOf<T>>(single, list);
}

/// The components `p` holds, or nullptr for a value property.
std::unique_ptr<HeldComponents> heldOf(PropertyBase& p) {
  if (!dynamic_cast<ComponentPropertyBase*>(&p)) return nullptr;
  std::unique_ptr<HeldComponents> held;
  if ((held = heldTyped<TrajectoryParameterization>(p)) || (held = heldTyped<Objective>(p)) ||
      (held = heldTyped<Constraint>(p)) || (held = heldTyped<Solver>(p)) || (held = heldTyped<MeshRefinement>(p)) ||
      (held = heldTyped<ForwardDynamicsVerifier>(p)))
    return held;
  throw Error("property '" + p.name() + "' holds components of a kind the bindings do not know");
}

/// The component of a Python object that `held` can take: not None, of its kind.
Component& checkedComponent(const Component& owner, const HeldComponents& held, py::handle value) {
  const ComponentPropertyBase& p = held.property();
  Component* c = value.cast<Component*>();
  if (!c) throw Error("property '" + p.name() + "' needs a " + p.kind() + ", got None");
  if (!held.accepts(*c))
    throw Error("property '" + p.name() + "' of '" + owner.typeName() + "' holds kind " + p.kind() + "; '" +
                c->name() + "' (" + c->typeName() + ") is of kind " + c->kind());
  return *c;
}

/// Moves a component (taken from its Python object) into `held`.
void placeComponent(const Component& owner, HeldComponents& held, py::handle value, py::handle self) {
  Component& c = checkedComponent(owner, held, value);
  if (held.property().isList())
    for (const Component* item : held.property().components())
      if (item->name() == c.name())
        throw Error("'" + held.property().name() + "' already has a component named '" + c.name() +
                    "' (names must be unique)");
  std::unique_ptr<Component> owned = takeOwnership(value);
  // A C++ component's Python object is now a reference: it keeps its new owner alive. (A
  // Python-defined one is kept by the tree instead and detached when the tree deletes it.)
  if (!dynamic_cast<PythonComponent*>(&c)) py::detail::keep_alive_impl(value, self);
  held.put(std::move(owned));
}

/// The index of the list's component named `name`; KeyError naming the others if none is.
int indexOfNamed(const Component& owner, const HeldComponents& held, const std::string& name) {
  const std::vector<Component*> items = held.property().components();
  std::vector<std::string> names;
  for (size_t i = 0; i < items.size(); ++i) {
    if (items[i]->name() == name) return static_cast<int>(i);
    names.push_back(items[i]->name());
  }
  std::string hint = didYouMean(name, names);
  if (hint.empty()) hint = names.empty() ? "; it is empty" : "; it has " + joinNames(names);
  throw py::key_error("'" + held.property().name() + "' of '" + owner.name() + "' has no component named '" + name +
                      "'" + hint);
}

/// Assigning to a component property: the new component(s) take the place of the old, which
/// go back to their Python objects (deleted with the last reference). A list property takes a
/// list; an optional single one also None. Checked before anything changes.
void replaceComponents(Component& owner, HeldComponents& held, py::handle value, py::handle self) {
  const ComponentPropertyBase& p = held.property();
  const std::vector<Component*> current = p.components();
  std::vector<py::handle> incoming;
  if (p.isList()) {
    if (!py::isinstance<py::list>(value) && !py::isinstance<py::tuple>(value))
      throw Error("'" + p.name() + "' is a list of " + p.kind() + ": assign a list (it replaces the items), or use add('" +
                  p.name() + "', component)");
    for (py::handle item : value) incoming.push_back(item);
  } else if (value.is_none()) {
    if (p.required()) throw Error("'" + p.name() + "' is required: assign another " + p.kind() + " in its place");
  } else {
    incoming.push_back(value);
  }
  std::vector<std::string> names;
  for (py::handle item : incoming) {
    Component& c = checkedComponent(owner, held, item);
    if (std::find(names.begin(), names.end(), c.name()) != names.end())
      throw Error("'" + p.name() + "' would have two components named '" + c.name() + "' (names must be unique)");
    names.push_back(c.name());
    // One of the current components may stay: it is free by the time it is placed again.
    if (std::find(current.begin(), current.end(), &c) == current.end()) checkOwnedByPython(item);
  }
  py::list old;  // alive until the new ones are in, since some may be among them
  for (size_t i = 0; i < current.size(); ++i) old.append(returnOwnership(held.take(0)));
  for (py::handle item : incoming) placeComponent(owner, held, item, self);
}

/// Sets a property: a typed value, XML text (str), a path, or component(s) in place of the
/// old ones (their ownership moves into this component).
void setProperty(Component& c, const std::string& name, py::handle value, py::handle self) {
  if (name == "name") {
    c.setName(value.cast<std::string>());
    return;
  }
  PropertyBase& p = propertyOf(c, name);
  if (setTyped<double>(p, value) || setTyped<int>(p, value) || setTyped<bool>(p, value) ||
      setTyped<std::string>(p, value) || setTyped<std::vector<double>>(p, value) ||
      setTyped<std::vector<int>>(p, value) || setTyped<std::vector<bool>>(p, value) ||
      setTyped<std::vector<std::string>>(p, value))
    return;
  if (auto* path = dynamic_cast<PathProperty*>(&p)) {
    path->set(py::str(value).cast<std::string>(), baseFolderOf(c));
    return;
  }
  if (std::unique_ptr<HeldComponents> held = heldOf(p)) {
    replaceComponents(c, *held, value, self);
    return;
  }
  throw Error("property '" + name + "' of '" + c.typeName() + "' has a type the bindings do not know");
}

/// The list property `name` of `c`; Error for any other property.
std::unique_ptr<HeldComponents> listOf(Component& c, const std::string& name) {
  std::unique_ptr<HeldComponents> held = heldOf(propertyOf(c, name));
  if (!held || !held->property().isList()) {
    if (held)
      throw Error("'" + name + "' holds one component: assign another in its place" +
                  std::string(held->property().required() ? "" : ", or None"));
    throw Error("'" + name + "' is not a list of components");
  }
  return held;
}

Component& componentAtOrRaise(const Component& c, const std::string& path) {
  if (Component* found = componentAt(c, path)) return *found;
  throw py::key_error("'" + c.name() + "' has no component '" + path + "'" + componentPathHint(c, path));
}

/// A value property's XML text (a path's as written; a component property's components as XML).
std::string propertyText(const Component& c, const std::string& name) {
  if (name == "name") return c.name();
  const PropertyBase& p = propertyOf(c, name);
  if (std::optional<std::string> text = propertyValueText(p)) return *text;
  std::string out;
  if (const auto* held = dynamic_cast<const ComponentPropertyBase*>(&p)) {
    for (const Component* child : held->components()) out += toXmlString(*child);
    return out;
  }
  return out;
}

py::list propertyInfo(const Component& c) {
  py::list out;
  for (const PropertyBase* p : c.properties()) {
    py::dict d;
    d["name"] = p->name();
    d["type"] = p->typeDescription();
    d["required"] = p->required();
    d["doc"] = p->doc();
    d["is_set"] = p->isSet();
    out.append(d);
  }
  return out;
}

/// Checks a tree built in Python as reading a file would: required properties given, then each
/// component's validate().
void checkTree(const Component& c) {
  for (const PropertyBase* p : c.properties()) {
    if (p->required() && !p->isSet())
      throw Error("'" + c.typeName() + "' named '" + c.name() + "': missing required property '" + p->name() + "' (" +
                  p->typeDescription() + ")");
    if (const auto* held = dynamic_cast<const ComponentPropertyBase*>(p))
      for (const Component* child : held->components()) checkTree(*child);
  }
  c.validate();
}

/// Runs `f` (which may call Python components) and raises the first error a Python component
/// raised inside it, in preference to what it became on its way through C++.
template <class F>
auto callCore(F&& f) -> decltype(f()) {
  clearPendingError();
  try {
    if constexpr (std::is_void_v<decltype(f())>) {
      f();
      raisePendingError();
    } else {
      auto result = f();
      raisePendingError();
      return result;
    }
  } catch (py::error_already_set&) {
    throw;
  } catch (...) {
    raisePendingError();
    throw;
  }
}

// ---- Runs ---------------------------------------------------------------------------------------------

/// What SpacetimeTool.run returns to Python.
struct PythonResult {
  SpacetimeTool::Result result;
  std::string verificationJson;  ///< empty when the verifier did not run
  Trajectory verificationTrajectory;
};

/// The indices of the columns of `t` whose labels end with `suffix`.
std::vector<int> columnIndicesEndingWith(const Trajectory& t, const std::string& suffix) {
  std::vector<int> columns;
  for (int j = 0; j < t.numColumns(); ++j) {
    const std::string& label = t.labels()[j];
    if (label.size() >= suffix.size() && label.compare(label.size() - suffix.size(), suffix.size(), suffix) == 0)
      columns.push_back(j);
  }
  return columns;
}

/// The columns of `t` whose labels end with `suffix`, side by side (rows x matches).
Eigen::MatrixXd columnsEndingWith(const Trajectory& t, const std::string& suffix) {
  const std::vector<int> columns = columnIndicesEndingWith(t, suffix);
  Eigen::MatrixXd out(t.numRows(), columns.size());
  for (size_t k = 0; k < columns.size(); ++k) out.col(static_cast<int>(k)) = t.column(columns[k]);
  return out;
}

py::dict historyDict(const std::vector<IterationRecord>& history) {
  const int n = static_cast<int>(history.size());
  Eigen::VectorXd iteration(n), objective(n), primal(n), dual(n), elapsed(n);
  for (int i = 0; i < n; ++i) {
    iteration[i] = history[i].iteration;
    objective[i] = history[i].objective;
    primal[i] = history[i].primalInfeasibility;
    dual[i] = history[i].dualInfeasibility;
    elapsed[i] = history[i].elapsedSeconds;
  }
  py::dict d;
  d["iteration"] = iteration;
  d["objective"] = objective;
  d["primal_infeasibility"] = primal;
  d["dual_infeasibility"] = dual;
  d["elapsed_seconds"] = elapsed;
  return d;
}

/// Raises spacetime.`typeName` with `message`, carrying the run's Result as `.result`.
[[noreturn]] void raiseWithResult(const char* typeName, const std::string& message, PythonResult&& out) {
  const py::object type = py::module_::import("spacetime").attr(typeName);
  const py::object error = type(message);
  error.attr("result") = py::cast(std::move(out));
  PyErr_SetObject(type.ptr(), error.ptr());
  throw py::error_already_set();
}

PythonResult runTool(SpacetimeTool& tool, const std::string& resultsDirectory, bool overwrite) {
  PythonResult out = callCore([&] {
    checkTree(tool);
    PythonResult solved;
    // Ctrl-C stops the solve as it does the command line's (Python sees no signal while the solve
    // holds the thread); only the main thread may own the process's signal handlers.
    const bool mainThread = py::module_::import("threading").attr("current_thread")().is(
        py::module_::import("threading").attr("main_thread")());
    std::optional<InterruptionHandler> interruption;
    clearInterruption();
    if (mainThread) interruption.emplace();
    {
      // The solve runs without the GIL; Python components take it for each call.
      py::gil_scoped_release release;
      solved.result = tool.run(resultsDirectory, overwrite);
      if (solved.result.verified) {
        solved.verificationJson = verificationJson(solved.result.verification);
        solved.verificationTrajectory = verificationTrajectory(solved.result.verification);
      }
    }
    return solved;
  });
  if (!out.result.writeError.empty())
    raiseWithResult("Error", "the results could not be written: " + out.result.writeError, std::move(out));
  if (out.result.interrupted())  // a KeyboardInterrupt, as Ctrl-C is anywhere else in Python
    raiseWithResult("Interrupted",
                    "interrupted during " + out.result.interruptedDuring + " at iteration " +
                        std::to_string(out.result.interruptedAtIteration) + "; results written to " +
                        out.result.resultsDirectory + " with status Interrupted",
                    std::move(out));
  return out;
}

void bindResult(py::module_& m) {
  py::class_<PythonResult>(m, "Result", "What SpacetimeTool.run produced (the files are in results_directory).")
      .def_property_readonly("success", [](const PythonResult& r) { return r.result.solver.success; })
      .def_property_readonly(
          "status",
          [](const PythonResult& r) { return r.result.interrupted() ? std::string("Interrupted") : r.result.solver.status; },
          "summary.json's status: the solver's word, or Interrupted after Ctrl-C.")
      .def_property_readonly(
          "interrupted_during", [](const PythonResult& r) { return r.result.interruptedDuring; },
          "After Ctrl-C: the solve it stopped ('the solve', 'mesh refinement on 84 intervals'); '' otherwise.")
      .def_property_readonly("objective", [](const PythonResult& r) { return r.result.solver.objective; })
      .def_property_readonly("iterations", [](const PythonResult& r) { return r.result.solver.iterations; })
      .def_property_readonly("solve_seconds", [](const PythonResult& r) { return r.result.solver.seconds; })
      .def_property_readonly("primal_infeasibility",
                             [](const PythonResult& r) { return r.result.solver.primalInfeasibility; })
      .def_property_readonly("x", [](const PythonResult& r) { return r.result.solver.x; }, "The decision variables.")
      .def_property_readonly("objective_breakdown",
                             [](const PythonResult& r) {
                               py::dict d;
                               for (const auto& [name, value] : r.result.objectiveBreakdown) d[py::str(name)] = value;
                               return d;
                             })
      .def_property_readonly("num_variables", [](const PythonResult& r) { return r.result.numVariables; })
      .def_property_readonly("num_constraints", [](const PythonResult& r) { return r.result.numConstraints; })
      .def_property_readonly("final_time", [](const PythonResult& r) { return r.result.finalTime; })
      .def_property_readonly(
          "warnings", [](const PythonResult& r) { return r.result.warnings; },
          "What to know about the problem before trusting the solve (summary.json's warnings).")
      .def_property_readonly("results_directory", [](const PythonResult& r) { return r.result.resultsDirectory; })
      .def_property_readonly("solution", [](const PythonResult& r) { return r.result.solution; },
                             "solution.sto as a Trajectory (a copy).")
      .def_property_readonly("times", [](const PythonResult& r) {
        const auto& t = r.result.solution.times();
        return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(t.data(), static_cast<int>(t.size())));
      })
      .def_property_readonly(
          "coordinate_names",
          [](const PythonResult& r) {
            // A coordinate's columns are <its path>/value, /speed, /accel, /generalized_force, its
            // path ending in its name: the same order in all four.
            std::vector<std::string> names;
            for (int j : columnIndicesEndingWith(r.result.solution, "/value")) {
              const std::string& label = r.result.solution.labels()[j];
              const std::string path = label.substr(0, label.size() - std::string("/value").size());
              names.push_back(path.substr(path.rfind('/') + 1));
            }
            return names;
          },
          "The coordinates' names, in the order of the columns of q, qd, qdd and tau.")
      .def_property_readonly("q", [](const PythonResult& r) { return columnsEndingWith(r.result.solution, "/value"); },
                             "Coordinate values, rows = times, columns = coordinates (coordinate_names).")
      .def_property_readonly("qd", [](const PythonResult& r) { return columnsEndingWith(r.result.solution, "/speed"); })
      .def_property_readonly("qdd", [](const PythonResult& r) { return columnsEndingWith(r.result.solution, "/accel"); })
      .def_property_readonly(
          "tau", [](const PythonResult& r) { return columnsEndingWith(r.result.solution, "/generalized_force"); },
          "Generalized forces, rows = times, columns = coordinates.")
      .def_property_readonly(
          "contact_forces",
          [](const PythonResult& r) {
            py::dict d;
            const Trajectory& t = r.result.solution;
            MarkerForceColumn column;
            for (int j = 0; j < t.numColumns(); ++j)
              if (parseMarkerForceColumn(t.labels()[j], column)) d[py::str(t.labels()[j])] = t.column(j);
            return d;
          },
          "{'<group>/<marker>/force_<axis>': values over `times`} for every marker force column (a "
          "ContactPhase's group: /contactset/<its name>)")
      .def_property_readonly("history", [](const PythonResult& r) { return historyDict(r.result.solver.history); },
                             "Per iteration: iteration, objective, primal_infeasibility, dual_infeasibility, "
                             "elapsed_seconds (NumPy arrays).")
      .def_property_readonly("verified", [](const PythonResult& r) { return r.result.verified; })
      .def_property_readonly("verification",
                             [](const PythonResult& r) -> py::object {
                               if (!r.result.verified) return py::none();
                               return py::module_::import("json").attr("loads")(r.verificationJson);
                             },
                             "The verifier's report (summary.json's `verification`), or None.")
      .def_property_readonly("verification_trajectory",
                             [](const PythonResult& r) -> py::object {
                               if (!r.result.verified) return py::none();
                               return py::cast(r.verificationTrajectory);
                             },
                             "verification.sto: per coordinate the solution's value and the replay's.")
      .def("__repr__", [](const PythonResult& r) {
        return "<Result " + r.result.solver.status + ", objective " + formatDouble(r.result.solver.objective) + ", " +
               std::to_string(r.result.solver.iterations) + " iterations>";
      });
}

py::list listTypes() {
  const Registry& registry = Registry::global();
  py::list out;
  for (const std::string& tag : registry.typeNames()) {
    const Registry::Entry* e = registry.find(tag);
    py::dict d;
    d["type"] = e->typeName;
    d["kind"] = e->kind;
    d["doc"] = e->doc;
    d["library"] = e->library;
    d["properties"] = propertyInfo(*e->prototype);
    out.append(d);
  }
  return out;
}

/// The base class Python subclasses of a kind derive from: constructible (as its trampoline), with
/// the hooks spacetime/__init__.py uses to set the tag and declare properties.
template <class Kind, class Trampoline>
void bindPythonKind(py::module_& m, const char* name, const char* doc) {
  py::class_<Kind, Trampoline, Component>(m, name, doc)
      .def(py::init_alias<>())
      .def("_set_tag", [](Kind& c, const std::string& tag) { dynamic_cast<PythonComponent&>(c).tag = tag; })
      .def("_add_property", [](Kind& c, const std::string& property, const std::string& type, py::object value,
                               const std::string& propertyDoc, bool required, int size) {
        addDynamicProperty(c, dynamic_cast<PythonComponent&>(c), property, type, value, propertyDoc, required, size);
      });
}


/// Point and ProblemInfo: what a Python term sees of one point and of the problem.
void bindPointViews(py::module_& m) {
  py::class_<PythonPoint>(m, "Point",
                          "The motion at one point, as an objective or constraint sees it: time, q, qd, qdd, "
                          "tau (inverse dynamics of q, qd, qdd). Valid only during the call it is passed to.")
      .def_readonly("time", &PythonPoint::time)
      .def_readonly("q", &PythonPoint::q)
      .def_readonly("qd", &PythonPoint::qd)
      .def_readonly("qdd", &PythonPoint::qdd)
      .def_readonly("tau", &PythonPoint::tau)
      .def_property_readonly("model", [](const PythonPoint& p) { return ModelHandle::view(*p.model, p.data); })
      .def(
          "marker_position",
          [](const PythonPoint& p, const std::string& marker) {
            return p.model->markerPosition(*p.data, p.q, p.model->markerIndex(marker));
          },
          py::arg("marker"), "Position in ground of a marker at this point's q.");

  py::class_<PythonProblemInfo>(m, "ProblemInfo", "What initialize() learns about the problem.")
      .def_readonly("model", &PythonProblemInfo::model, "The model (valid during initialize()).")
      .def_readonly("initial_time", &PythonProblemInfo::initialTime)
      .def_readonly("final_time", &PythonProblemInfo::finalTime, "(the guess when the final time is free)")
      .def_readonly("free_final_time", &PythonProblemInfo::freeFinalTime)
      .def_readonly("evaluation_times", &PythonProblemInfo::evaluationTimes);
}

/// Component: name, properties by name, lists, validation and XML, shared by every kind.
void bindComponentClass(py::module_& m) {
  py::class_<Component>(m, "Component",
                        "A piece of a setup. Properties by name: c['weight'], c['weight'] = 2 (a typed value "
                        "or its XML text); components: c.add('objectives', other), c.remove('objectives', "
                        "'effort'), c['objectives'] = [...], c.component('objectives/effort').")
      .def_property(
          "name", [](py::handle self) { return componentRef(self).name(); },
          [](py::handle self, const std::string& name) { componentRef(self).setName(name); })
      .def_property_readonly(
          "type_name", [](py::handle self) { return componentRef(self).typeName(); }, "The XML tag.")
      .def_property_readonly("kind", [](py::handle self) { return componentRef(self).kind(); })
      .def_property_readonly("property_names",
                             [](py::handle self) {
                               std::vector<std::string> names;
                               for (const PropertyBase* p : componentRef(self).properties()) names.push_back(p->name());
                               return names;
                             })
      .def_property_readonly(
          "property_info", [](py::handle self) { return propertyInfo(componentRef(self)); },
          "Per property: name, type, required, doc, is_set.")
      .def(
          "get", [](py::handle self, const std::string& name) { return getProperty(componentRef(self), name, self); },
          py::arg("name"))
      .def(
          "set",
          [](py::handle self, const std::string& name, py::object value) {
            setProperty(componentRef(self), name, value, self);
          },
          py::arg("name"), py::arg("value"))
      .def("__getitem__",
           [](py::handle self, const std::string& name) { return getProperty(componentRef(self), name, self); })
      .def("__setitem__",
           [](py::handle self, const std::string& name, py::object value) {
             setProperty(componentRef(self), name, value, self);
           })
      .def("__contains__",
           [](py::handle self, const std::string& name) {
             return name == "name" || componentRef(self).findProperty(name) != nullptr;
           })
      .def(
          "text", [](py::handle self, const std::string& name) { return propertyText(componentRef(self), name); },
          py::arg("name"), "The property's value as its XML text.")
      .def(
          "add",
          [](py::handle self, const std::string& name, py::object component) {
            Component& c = componentRef(self);
            placeComponent(c, *listOf(c, name), component, self);
            return component;
          },
          py::arg("property"), py::arg("component"),
          "Appends a component to a list property (its ownership moves here); returns it.")
      .def(
          "remove",
          [](py::handle self, const std::string& name, const std::string& componentName) {
            Component& c = componentRef(self);
            std::unique_ptr<HeldComponents> held = listOf(c, name);
            return returnOwnership(held->take(indexOfNamed(c, *held, componentName)));
          },
          py::arg("property"), py::arg("name"),
          "Takes the component of that name out of a list property and returns it, its own again (to add "
          "elsewhere; deleted with its last reference). KeyError if there is none.")
      .def(
          "component",
          [](py::handle self, const std::string& path) {
            return componentToPython(&componentAtOrRaise(componentRef(self), path), self);
          },
          py::arg("path"),
          "The component at a path of property names and, in lists, component names: "
          "'objectives/effort', 'solver'. KeyError if there is none.")
      .def(
          "validate", [](py::handle self) { callCore([&] { checkTree(componentRef(self)); }); },
          "Checks required properties and each component's consistency (as reading a file does).")
      .def(
          "to_xml", [](py::handle self, bool docs) { return toXmlString(componentRef(self), docs); },
          py::arg("docs") = false)
      .def(
          "write",
          [](py::handle self, const std::string& path) {
            const Component& c = componentRef(self);
            if (const auto* tool = dynamic_cast<const SpacetimeTool*>(&c)) writeSetup(*tool, path);
            else writeComponentFile(c, path);
          },
          py::arg("path"),
          "Writes the component as an XML file (atomically), its relative file paths rewritten against the "
          "file's folder: the file names the same files wherever it is written and from wherever it is read.")
      .def_property_readonly("source_file", [](py::handle self) { return componentRef(self).source().file; })
      .def("__repr__", [](py::handle self) {
        const Component* c = self.cast<Component*>();
        if (!c || isDeadComponent(c)) return std::string("<deleted component>");
        return "<" + c->typeName() + " name='" + c->name() + "'>";
      });
}

/// The kinds a Python class derives from: Objective and the three constraint kinds.
void bindTermKinds(py::module_& m) {
  bindPythonKind<Objective, PyObjective>(
      m, "Objective", "Base of objectives written in Python (use spacetime.Objective, which declares `properties`).");
  bindPythonKind<PathConstraint, PyPathConstraint>(
      m, "PathConstraint", "Base of path constraints written in Python (use spacetime.PathConstraint).");
  bindPythonKind<PointConstraint, PyPointConstraint>(
      m, "PointConstraint", "Base of point constraints written in Python (use spacetime.PointConstraint).");
  bindPythonKind<MultiPointConstraint, PyMultiPointConstraint>(
      m, "MultiPointConstraint",
      "Base of multi-point constraints written in Python (use spacetime.MultiPointConstraint).");
}

/// SpacetimeTool: run and verify a setup.
void bindTool(py::module_& m) {
  py::class_<SpacetimeTool, Component>(m, "SpacetimeTool",
                                       "A setup: model, time range, parameterization, objectives, constraints, "
                                       "solver. load_setup() reads one; SpacetimeTool() starts an empty one.")
      .def(py::init<>())
      .def("run", &runTool, py::arg("results_directory") = "", py::arg("overwrite") = false,
           "Solves, verifies and writes the results (solution.sto, summary.json, history.csv, verification.sto) "
           "into results_directory (default: the setup's). Raises on bad input, and on a results folder that "
           "holds another setup file's results unless overwrite is True (the command line's --overwrite); a "
           "failed solve is a Result with success False.")
      .def(
          "verify",
          [](SpacetimeTool& tool, const std::string& solution, const std::string& output) {
            return callCore([&] {
              const VerificationReport report = tool.verifySolution(solution, output);
              return py::module_::import("json").attr("loads")(verificationJson(report));
            });
          },
          py::arg("solution") = "", py::arg("output_directory") = "",
          "`spacetime-tool verify`: replays a written solution; returns the report as a dict.")
      .def_property_readonly("resolved_results_directory", &SpacetimeTool::resolvedResultsDirectory);
}

/// The registry's functions: read a setup, create, list and register types, load a library, log level.
void bindRegistry(py::module_& m) {
  m.def(
      "load_setup",
      [](const std::string& path) { return callCore([&] { return readSetup(path, Registry::global()); }); },
      py::arg("path"), "Reads a setup file (its <plugins> first), strictly.");
  m.def(
      "_create", [](const std::string& tag) { return Registry::global().create(tag); }, py::arg("type"),
      "A new default component of a registered C++ type.");
  m.def("list_types", &listTypes,
        "Every registered component type: dicts with type, kind, doc, library and properties.");
  m.def(
      "type_names", [](const std::string& kind) { return Registry::global().typeNames(kind); },
      py::arg("kind") = "", "Registered tags, of one kind if given.");
  m.def(
      "load_library", [](const std::string& path) { Registry::global().loadLibrary(path); }, py::arg("path"),
      "Loads a C++ plugin library (as --library does).");
  m.def(
      "_register",
      [](py::function factory, const std::string& doc) {
        // Shared: copies of the factory (the registry copies its entries) need no GIL.
        auto cls = std::make_shared<PythonRef>(factory);
        Registry::global().add(
            [cls]() -> std::unique_ptr<Component> {
              py::gil_scoped_acquire gil;
              try {
                py::object instance = py::reinterpret_borrow<py::object>(cls->get())();
                return takeOwnership(instance);
              } catch (py::error_already_set& e) {
                rememberCurrentError();
                throw Error(std::string("creating a Python component: ") + e.what());
              }
            },
            doc);
      },
      py::arg("factory"), py::arg("doc"));
  m.def(
      "set_log_level", [](const std::string& level) { spdlog::set_level(spdlog::level::from_str(level)); },
      py::arg("level"), "trace, debug, info, warn, error or off.");
}

}  // namespace

void bindComponents(py::module_& m) {
  py::object error = py::register_exception<Error>(m, "Error", PyExc_RuntimeError);
  py::register_exception<InputError>(m, "InputError", error);

  bindPointViews(m);
  bindComponentClass(m);
  bindTermKinds(m);
  bindResult(m);
  bindTool(m);
  bindRegistry(m);
}

}  // namespace spacetime::python
