/// @file Python bindings of the model (spacetime.Model) and of trajectories (spacetime.Trajectory,
/// read_sto, write_sto), apart from the component bindings.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>

#include "Bindings.h"
#include "Core/Common/Error.h"
#include "Core/Model/ModelDescription.h"
#include "Core/Model/OsimReader.h"
#include "Core/Model/UrdfReader.h"
#include "Core/Trajectory/SolutionColumns.h"
#include "Core/Trajectory/StoFile.h"
#include "Core/Trajectory/Trajectory.h"
#include "ModelHandle.h"

namespace spacetime::python {

namespace py = pybind11;

ModelHandle ModelHandle::load(const std::string& path) {
  ModelHandle h;
  h.owned = Model::load(path);
  h.model = h.owned.get();
  h.ownData = h.model->createData();
  h.data = h.ownData.get();
  return h;
}

ModelHandle ModelHandle::view(const Model& model, ModelData* data) {
  ModelHandle h;
  h.model = &model;
  if (data) {
    h.data = data;
  } else {
    h.ownData = model.createData();
    h.data = h.ownData.get();
  }
  return h;
}

namespace {

const Model& modelOf(const ModelHandle& h) {
  if (!h.model) throw Error("this Model is empty");
  return *h.model;
}

/// A marker given by index or name.
int markerArgument(const Model& model, const py::handle& marker) {
  if (py::isinstance<py::str>(marker)) return model.markerIndex(marker.cast<std::string>());
  const int i = marker.cast<int>();
  if (i < 0 || i >= static_cast<int>(model.markers().size()))
    throw Error("marker index " + std::to_string(i) + " out of range (the model has " +
                std::to_string(model.markers().size()) + " markers)");
  return i;
}

/// A body given by index (bodyNames() order) or name.
int bodyArgument(const Model& model, const py::handle& body) {
  const std::vector<std::string> names = model.bodyNames();
  if (py::isinstance<py::str>(body)) {
    const std::string name = body.cast<std::string>();
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    throw Error("the model has no body '" + name + "'");
  }
  const int i = body.cast<int>();
  if (i < 0 || i >= static_cast<int>(names.size()))
    throw Error("body index " + std::to_string(i) + " out of range (the model has " + std::to_string(names.size()) +
                " bodies)");
  return i;
}

/// Marker forces given as {marker: force} or [(marker, force), ...] (marker: index or name,
/// force: 3 numbers in ground).
std::vector<MarkerForce> markerForcesArgument(const Model& model, const py::object& forces) {
  std::vector<MarkerForce> out;
  if (forces.is_none()) return out;
  auto add = [&](py::handle marker, py::handle force) {
    MarkerForce f;
    f.marker = markerArgument(model, marker);
    f.force = force.cast<Eigen::Vector3d>();
    out.push_back(f);
  };
  if (py::isinstance<py::dict>(forces)) {
    for (const auto& [marker, force] : forces.cast<py::dict>()) add(marker, force);
  } else {
    for (py::handle item : forces) {
      const py::tuple pair = item.cast<py::tuple>();
      if (pair.size() != 2) throw Error("expected (marker, force) pairs");
      add(pair[0], pair[1]);
    }
  }
  return out;
}

const char* jointTypeName(JointType type) {
  switch (type) {
    case JointType::Pin: return "pin";
    case JointType::Slider: return "slider";
    case JointType::Planar: return "planar";
    case JointType::Ball: return "ball";
    case JointType::Free: return "free";
    case JointType::Weld: return "weld";
  }
  return "unknown";
}

/// The joints of the model's file (parent and child body, the joint frame in each), read again
/// from the file: what a drawing of the linkage needs and Model does not keep.
py::list jointsOf(const Model& model) {
  const std::string file = model.file();
  const std::string ext = std::filesystem::path(file).extension().string();
  const ModelDescription d = ext == ".urdf" ? readUrdf(file) : readOsim(file);
  py::list out;
  for (const JointDescription& j : d.joints) {
    py::dict joint;
    joint["name"] = j.name;
    joint["type"] = jointTypeName(j.type);
    joint["parent_body"] = j.parent.body;
    joint["parent_location"] = Eigen::Vector3d(j.parent.translation);
    joint["parent_rotation"] = Eigen::Matrix3d(j.parent.rotation);
    joint["child_body"] = j.child.body;
    joint["child_location"] = Eigen::Vector3d(j.child.translation);
    joint["child_rotation"] = Eigen::Matrix3d(j.child.rotation);
    py::list coordinates;
    for (const auto& c : j.coordinates) coordinates.append(c.name);
    joint["coordinates"] = coordinates;
    out.append(joint);
  }
  return out;
}

/// The trajectory's values, rows x columns.
Eigen::MatrixXd dataOf(const Trajectory& t) {
  Eigen::MatrixXd data(t.numRows(), t.numColumns());
  for (int i = 0; i < t.numRows(); ++i) data.row(i) = t.row(i).transpose();
  return data;
}

/// Coordinate and Marker: what a model says of each.
void bindModelParts(py::module_& m) {
  py::class_<CoordinateInfo>(m, "Coordinate", "One generalized coordinate of a model.")
      .def_readonly("name", &CoordinateInfo::name)
      .def_readonly("joint", &CoordinateInfo::joint)
      .def_readonly("path", &CoordinateInfo::path, "/jointset/<joint>/<coordinate>")
      .def_readonly("default_value", &CoordinateInfo::defaultValue)
      .def_readonly("range_min", &CoordinateInfo::rangeMin)
      .def_readonly("range_max", &CoordinateInfo::rangeMax)
      .def_readonly("rotational", &CoordinateInfo::rotational)
      .def_readonly("actuated", &CoordinateInfo::actuated)
      .def_readonly("actuator", &CoordinateInfo::actuator)
      .def_readonly("optimal_force", &CoordinateInfo::optimalForce)
      .def_readonly("min_control", &CoordinateInfo::minControl)
      .def_readonly("max_control", &CoordinateInfo::maxControl)
      .def("__repr__", [](const CoordinateInfo& c) {
        return "<Coordinate " + c.path + (c.actuated ? " actuated>" : " passive>");
      });

  py::class_<MarkerInfo>(m, "Marker", "A point fixed on a body (location in the body frame).")
      .def_readonly("name", &MarkerInfo::name)
      .def_readonly("body", &MarkerInfo::body)
      .def_readonly("location", &MarkerInfo::location)
      .def("__repr__", [](const MarkerInfo& k) { return "<Marker " + k.name + " on " + k.body + ">"; });
}

/// The model's dynamics and kinematics (vectors in coordinate order), its joints and its repr.
void bindModelDynamics(py::class_<ModelHandle>& model) {
  model
      .def(
          "inverse_dynamics",
          [](ModelHandle& h, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
             const py::object& forces) {
            Eigen::VectorXd tau;
            modelOf(h).inverseDynamics(*h.data, q, qd, qdd, markerForcesArgument(modelOf(h), forces), tau);
            return tau;
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"), py::arg("marker_forces") = py::none(),
          "tau = M(q) qdd + C(q, qd) - G(q) - sum J^T F. marker_forces: {marker: force} or [(marker, force)], "
          "forces in ground.")
      .def(
          "mass_matrix",
          [](ModelHandle& h, const Eigen::VectorXd& q) {
            Eigen::MatrixXd M;
            modelOf(h).massMatrix(*h.data, q, M);
            return M;
          },
          py::arg("q"), "The joint-space mass matrix M(q), n x n.")
      .def(
          "forward_dynamics",
          [](ModelHandle& h, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau,
             const py::object& forces) {
            Eigen::VectorXd qdd;
            modelOf(h).forwardDynamics(*h.data, q, qd, tau, markerForcesArgument(modelOf(h), forces), qdd);
            return qdd;
          },
          py::arg("q"), py::arg("qd"), py::arg("tau"), py::arg("marker_forces") = py::none(),
          "The accelerations the generalized forces tau (and marker forces) produce.")
      .def(
          "marker_position",
          [](ModelHandle& h, const Eigen::VectorXd& q, const py::object& marker) {
            return modelOf(h).markerPosition(*h.data, q, markerArgument(modelOf(h), marker));
          },
          py::arg("q"), py::arg("marker"), "Position in ground of a marker (index or name).")
      .def(
          "marker_velocity",
          [](ModelHandle& h, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const py::object& marker) {
            return modelOf(h).markerVelocity(*h.data, q, qd, markerArgument(modelOf(h), marker));
          },
          py::arg("q"), py::arg("qd"), py::arg("marker"))
      .def(
          "marker_jacobian",
          [](ModelHandle& h, const Eigen::VectorXd& q, const py::object& marker) {
            Eigen::MatrixXd J;
            modelOf(h).markerJacobian(*h.data, q, markerArgument(modelOf(h), marker), J);
            return J;
          },
          py::arg("q"), py::arg("marker"), "d(marker position)/dq, 3 x n.")
      .def(
          "body_pose",
          [](ModelHandle& h, const Eigen::VectorXd& q, const py::object& body) {
            Eigen::Vector3d p;
            Eigen::Matrix3d R;
            modelOf(h).bodyPose(*h.data, q, bodyArgument(modelOf(h), body), p, R);
            return py::make_tuple(p, R);
          },
          py::arg("q"), py::arg("body"), "(origin position, rotation) of a body frame in ground.")
      .def_property_readonly("joints", [](const ModelHandle& h) { return jointsOf(modelOf(h)); },
           "The joints as dicts: name, type, parent_body, parent_location, parent_rotation, child_body, "
           "child_location, child_rotation (joint frame in each body), coordinates.")
      .def("__repr__", [](const ModelHandle& h) {
        return h.model ? "<Model " + h.model->name() + ", " + std::to_string(h.model->numCoordinates()) + " coordinates>"
                       : std::string("<Model (empty)>");
      });;
}

/// Trajectory and the .sto files.
void bindTrajectory(py::module_& m) {
  py::class_<Trajectory>(m, "Trajectory", "Values over time: a time column and named columns (a .sto table).")
      .def(py::init<std::vector<std::string>>(), py::arg("labels"))
      .def_readwrite("name", &Trajectory::name)
      .def_readwrite("metadata", &Trajectory::metadata)
      .def_property_readonly("labels", &Trajectory::labels)
      .def_property_readonly("num_rows", &Trajectory::numRows)
      .def_property_readonly("num_columns", &Trajectory::numColumns)
      .def_property_readonly(
          "times", [](const Trajectory& t) { return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(t.times().data(), t.numRows())); })
      .def_property_readonly("data", &dataOf, "rows x columns array (time not included)")
      .def("column", py::overload_cast<const std::string&>(&Trajectory::column, py::const_), py::arg("label"))
      .def("column", py::overload_cast<int>(&Trajectory::column, py::const_), py::arg("index"))
      .def("has_column", &Trajectory::hasColumn, py::arg("label"))
      .def("column_index", &Trajectory::columnIndex, py::arg("label"))
      .def("append_row", &Trajectory::appendRow, py::arg("time"), py::arg("values"))
      .def("interpolate", &Trajectory::interpolate, py::arg("column"), py::arg("time"))
      .def("columns",
           [](const Trajectory& t, const std::string& contains) {
             py::dict out;
             for (int j = 0; j < t.numColumns(); ++j)
               if (t.labels()[j].find(contains) != std::string::npos) out[py::str(t.labels()[j])] = t.column(j);
             return out;
           },
           py::arg("contains") = "", "{label: column} for the labels containing `contains`.")
      .def("__len__", &Trajectory::numRows)
      .def("__repr__", [](const Trajectory& t) {
        return "<Trajectory '" + t.name + "' " + std::to_string(t.numRows()) + " rows x " +
               std::to_string(t.numColumns()) + " columns>";
      });

  m.def("read_sto", [](const std::string& path) { return readSto(path); }, py::arg("path"),
        "Reads an OpenSim .sto/.mot file (rotational values as written; inDegrees=yes is kept as is).");
  m.def("write_sto", &writeSto, py::arg("trajectory"), py::arg("path"), "Writes a .sto file (atomically).");
  m.def(
      "marker_force_column",
      [](const std::string& label) -> py::object {
        MarkerForceColumn c;
        if (!parseMarkerForceColumn(label, c)) return py::none();
        return py::dict(py::arg("group") = c.group, py::arg("marker") = c.marker, py::arg("axis") = c.axis);
      },
      py::arg("label"),
      "A solution column taken apart when it is a marker force, `<group>/<marker>/force_<x|y|z>`: "
      "{'group', 'marker', 'axis' (0, 1, 2)}; None for any other column. Raises Error for a malformed one.");
}

}  // namespace

void bindModel(py::module_& m) {
  bindModelParts(m);
  py::class_<ModelHandle> model(m, "Model",
                                "A multibody model (.osim or .urdf). Vectors of generalized quantities are in "
                                "coordinate order (`coordinate_names`). A model passed to a Python objective or "
                                "constraint is valid only during that call.");
  model
      .def(py::init(&ModelHandle::load), py::arg("path"), "Loads a model file (.osim or .urdf).")
      .def_property_readonly("name", [](const ModelHandle& h) { return modelOf(h).name(); })
      .def_property_readonly("file", [](const ModelHandle& h) { return modelOf(h).file(); })
      .def_property_readonly("num_coordinates", [](const ModelHandle& h) { return modelOf(h).numCoordinates(); })
      .def_property_readonly("coordinates", [](const ModelHandle& h) { return modelOf(h).coordinates(); })
      .def_property_readonly("coordinate_names",
                             [](const ModelHandle& h) {
                               std::vector<std::string> names;
                               for (const auto& c : modelOf(h).coordinates()) names.push_back(c.name);
                               return names;
                             })
      .def_property_readonly("markers", [](const ModelHandle& h) { return modelOf(h).markers(); })
      .def_property_readonly("body_names", [](const ModelHandle& h) { return modelOf(h).bodyNames(); })
      .def_property_readonly("gravity", [](const ModelHandle& h) { return modelOf(h).gravity(); })
      .def_property_readonly("total_mass", [](const ModelHandle& h) { return modelOf(h).totalMass(); })
      .def("coordinate_index", [](const ModelHandle& h, const std::string& name) { return modelOf(h).coordinateIndex(name); },
           py::arg("name"), "Index of a coordinate by name or path.")
      .def("marker_index", [](const ModelHandle& h, const std::string& name) { return modelOf(h).markerIndex(name); },
           py::arg("name"));
  bindModelDynamics(model);
  bindTrajectory(m);
}

}  // namespace spacetime::python
