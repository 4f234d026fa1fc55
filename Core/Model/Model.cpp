#include "Core/Model/Model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>

#include <Eigen/Eigenvalues>
#include <Simbody.h>
#include <spdlog/spdlog.h>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"
#include "Core/Model/ModelDescription.h"
#include "Core/Model/OsimReader.h"
#include "Core/Model/TreeDynamics.h"
#include "Core/Model/TreeKinematics.h"
#include "Core/Model/UrdfReader.h"

namespace spacetime {

/// Everything a query writes: one Simbody state, Simbody-side scratch and the tree's scratch,
/// sized once.
struct ModelData::Workspace {
  RigidBodyTreeData tree;  ///< inverseDynamics and massMatrix
  TreeKinematicsData kinematics;  ///< marker queries
  SimTK::State state;
  SimTK::Vector zeroMobilityForces;  ///< nu zeros (inverse dynamics applies no mobility forces)
  SimTK::Vector mobilityForces;      ///< nu, forward dynamics' tau in Simbody order
  SimTK::Vector udot;                ///< nu
  SimTK::Vector residual;            ///< nu
  SimTK::Vector_<SimTK::SpatialVec> bodyForces;  ///< one per mobilized body (incl. ground)
  SimTK::Vector_<SimTK::SpatialVec> A_GB;        ///< body accelerations (forward dynamics)
  SimTK::Matrix M;                   ///< nu x nu
};

ModelData::ModelData(const Model* owner, std::unique_ptr<Workspace> workspace)
    : owner_(owner), ws_(std::move(workspace)) {}
ModelData::~ModelData() = default;

/// The Simbody system and the maps between coordinate order and Simbody order.
struct Model::Impl {
  std::string name, file;
  std::vector<CoordinateInfo> coordinates;
  std::vector<MarkerInfo> markers;
  std::vector<std::string> bodyNames;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::Force::Gravity gravityForce;

  std::vector<SimTK::MobilizedBodyIndex> bodyMobod;    ///< per body, file order
  std::vector<SimTK::MobilizedBodyIndex> markerMobod;  ///< per marker
  std::vector<SimTK::Vec3> markerStation;              ///< per marker, in its body frame
  std::vector<int> qIndex;  ///< coordinate k -> index into State::getQ() and State::getU()
  std::vector<int> uIndex;  ///< coordinate k -> index among the matter subsystem's mobilities
  SimTK::State defaultState;  ///< realized to Model, coordinates at their default values
  RigidBodyTree tree;  ///< the same model for inverseDynamics and massMatrix (TreeDynamics.h)
  std::vector<std::vector<int>> markerCoordinates;  ///< per marker: its ancestors' coordinates
  std::vector<bool> baseTranslation;                ///< per coordinate: see isBaseTranslation
  std::vector<std::vector<int>> markerTurningCoordinates;  ///< per marker: see there
};

namespace {

SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return SimTK::Vec3(v[0], v[1], v[2]); }

SimTK::Transform toSimTK(const BodyFrame& f) {
  SimTK::Mat33 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = f.rotation(i, j);
  return SimTK::Transform(SimTK::Rotation(m, true), toSimTK(f.translation));
}

/// Checks mass and inertia (about the mass center) the way physics requires: finite,
/// non-negative mass, a symmetric positive semi-definite inertia whose principal moments obey
/// the triangle inequality. Throws InputError at the body's line.
void checkMassProperties(const BodyDescription& b, const std::string& file) {
  auto fail = [&](const std::string& message) {
    throw InputError(file, b.where.line, b.where.elementPath, "body '" + b.name + "': " + message);
  };
  if (!std::isfinite(b.mass) || b.mass < 0) fail("mass must be finite and not negative");
  if (!b.massCenter.allFinite() || !b.inertia.allFinite()) fail("mass_center and inertia must be finite");
  if (b.mass == 0 && !b.inertia.isZero(0))
    fail("mass is zero but the inertia is not (a massless body has no rotational inertia)");
  const auto& I = b.inertia;
  Eigen::Matrix3d m;
  m << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
  const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).eigenvalues();
  const double tol = 1e-9 * std::max(1e-300, m.cwiseAbs().maxCoeff());
  if (p.minCoeff() < -tol) fail("inertia has a negative principal moment (not physical)");
  if (p[0] + p[1] < p[2] - tol)
    fail("inertia violates the triangle inequality (a principal moment exceeds the sum of the other two)");
}

}  // namespace

Model::Model(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Model::~Model() = default;

ModelDescription readModelDescription(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".osim") return readOsim(path);
  if (extension == ".urdf") return readUrdf(path);
  throw InputError(path, 0, "",
                   "unsupported model file kind '" + extension + "' (supported: .osim, .urdf)");
}

std::unique_ptr<Model> Model::load(const std::string& path) {
  const ModelDescription description = readModelDescription(path);
  auto model = build(description);
  if (!description.skipped.empty())
    spdlog::info("model '{}' ({}): skipped {}", description.name, path,
                 joinNames(description.skipped, ", "));
  return model;
}

std::unique_ptr<Model> Model::build(const ModelDescription& d) {
  auto impl = std::make_unique<Impl>();
  Impl& m = *impl;
  m.name = d.name;
  m.file = d.file;
  m.gravity = d.gravity;
  auto failAt = [&](const SourceLocation& where, const std::string& message) {
    throw InputError(d.file, where.line, where.elementPath, message);
  };

  // Bodies: names, mass properties.
  std::map<std::string, int> bodyIndex;
  for (size_t i = 0; i < d.bodies.size(); ++i) {
    const auto& b = d.bodies[i];
    if (b.name == kGroundName) failAt(b.where, "a body cannot be named 'ground'");
    if (!bodyIndex.emplace(b.name, static_cast<int>(i)).second)
      failAt(b.where, "duplicate body name '" + b.name + "'");
    checkMassProperties(b, d.file);
    m.bodyNames.push_back(b.name);
  }
  std::vector<std::string> frameOwners = m.bodyNames;
  frameOwners.push_back(kGroundName);
  auto knownBody = [&](const std::string& name) { return name == kGroundName || bodyIndex.count(name); };

  // Tree structure: each body is the child of exactly one joint, never ground.
  std::vector<int> jointOfBody(d.bodies.size(), -1);
  for (size_t j = 0; j < d.joints.size(); ++j) {
    const auto& joint = d.joints[j];
    for (const BodyFrame* f : {&joint.parent, &joint.child})
      if (!knownBody(f->body))
        failAt(joint.where, "joint '" + joint.name + "' refers to body '" + f->body +
                                "', which does not exist" + didYouMean(f->body, frameOwners));
    if (joint.child.body == kGroundName)
      failAt(joint.where, "joint '" + joint.name +
                              "' has ground as its child frame; ground must be the parent side");
    if (joint.child.body == joint.parent.body)
      failAt(joint.where, "joint '" + joint.name + "' connects body '" + joint.child.body + "' to itself");
    if (static_cast<int>(joint.coordinates.size()) != numCoordinatesOf(joint.type))
      failAt(joint.where, "joint '" + joint.name + "' has the wrong number of coordinates");
    int& owner = jointOfBody[bodyIndex.at(joint.child.body)];
    if (owner >= 0)
      failAt(joint.where, "body '" + joint.child.body + "' is the child of both joint '" +
                              d.joints[owner].name + "' and joint '" + joint.name +
                              "' (kinematic loops are not supported)");
    owner = static_cast<int>(j);
  }
  for (size_t i = 0; i < d.bodies.size(); ++i)
    if (jointOfBody[i] < 0)
      failAt(d.bodies[i].where, "body '" + d.bodies[i].name +
                                    "' is not the child of any joint (every body needs one joint)");

  // Mobilized bodies in topological order from ground; the file's joint order is kept for the
  // coordinates.
  try {
    m.gravityForce = SimTK::Force::Gravity(m.forces, m.matter, toSimTK(d.gravity));
    std::map<std::string, SimTK::MobilizedBody> mobodOf;
    mobodOf.emplace(kGroundName, m.matter.Ground());
    std::vector<SimTK::MobilizedBody> mobodOfJoint(d.joints.size());
    std::vector<bool> built(d.joints.size(), false);
    for (bool progress = true; progress;) {
      progress = false;
      for (size_t j = 0; j < d.joints.size(); ++j) {
        const auto& joint = d.joints[j];
        if (built[j] || !mobodOf.count(joint.parent.body)) continue;
        const BodyDescription& b = d.bodies[bodyIndex.at(joint.child.body)];
        const auto& I = b.inertia;
        const SimTK::Inertia aboutCom(I[0], I[1], I[2], I[3], I[4], I[5]);
        const SimTK::Body::Rigid body(SimTK::MassProperties(
            b.mass, toSimTK(b.massCenter), aboutCom.shiftFromMassCenter(toSimTK(b.massCenter), b.mass)));
        SimTK::MobilizedBody& parent = mobodOf.at(joint.parent.body);
        const SimTK::Transform X_PF = toSimTK(joint.parent);
        const SimTK::Transform X_BM = toSimTK(joint.child);
        const auto& c = joint.coordinates;
        SimTK::MobilizedBody mobod;
        switch (joint.type) {
          case JointType::Pin: {
            SimTK::MobilizedBody::Pin pin(parent, X_PF, body, X_BM);
            pin.setDefaultQ(c[0].defaultValue);
            mobod = pin;
            break;
          }
          case JointType::Slider: {
            SimTK::MobilizedBody::Slider slider(parent, X_PF, body, X_BM);
            slider.setDefaultQ(c[0].defaultValue);
            mobod = slider;
            break;
          }
          case JointType::Planar: {
            SimTK::MobilizedBody::Planar planar(parent, X_PF, body, X_BM);
            planar.setDefaultQ(SimTK::Vec3(c[0].defaultValue, c[1].defaultValue, c[2].defaultValue));
            mobod = planar;
            break;
          }
          case JointType::Ball: {
            // Gimbal, not Ball: its q are our body-fixed X-Y-Z angles and its u = q' (Ball's u
            // is the angular velocity; see ModelDescription.h).
            SimTK::MobilizedBody::Gimbal gimbal(parent, X_PF, body, X_BM);
            gimbal.setDefaultQ(SimTK::Vec3(c[0].defaultValue, c[1].defaultValue, c[2].defaultValue));
            mobod = gimbal;
            break;
          }
          case JointType::Free: {
            // Bushing, not Free: the Gimbal's angles plus translations in F, u = q' (Free's
            // rotational u is the angular velocity, and it uses quaternions by default).
            SimTK::MobilizedBody::Bushing bushing(parent, X_PF, body, X_BM);
            SimTK::Vec6 q0;
            for (int i = 0; i < 6; ++i) q0[i] = c[i].defaultValue;
            bushing.setDefaultQ(q0);
            mobod = bushing;
            break;
          }
          case JointType::Weld:
            mobod = SimTK::MobilizedBody::Weld(parent, X_PF, body, X_BM);
            break;
        }
        mobodOf.emplace(joint.child.body, mobod);
        mobodOfJoint[j] = mobod;
        built[j] = true;
        progress = true;
      }
    }
    for (size_t j = 0; j < d.joints.size(); ++j)
      if (!built[j])
        failAt(d.joints[j].where, "joint '" + d.joints[j].name + "': its parent body '" +
                                      d.joints[j].parent.body + "' is not connected to ground");

    m.defaultState = m.system.realizeTopology();
    m.system.realizeModel(m.defaultState);
    const SimTK::State& s = m.defaultState;
    const int qStart = s.getQStart(m.matter.getMySubsystemIndex());
    const int uStart = s.getUStart(m.matter.getMySubsystemIndex());
    for (size_t j = 0; j < d.joints.size(); ++j) {
      const SimTK::MobilizedBody& mobod = mobodOfJoint[j];
      const auto& joint = d.joints[j];
      if (mobod.getNumQ(s) != static_cast<int>(joint.coordinates.size()) ||
          mobod.getNumU(s) != mobod.getNumQ(s))
        failAt(joint.where, "internal error: unexpected Simbody mobilities for joint '" + joint.name + "'");
      for (int i = 0; i < mobod.getNumQ(s); ++i) {
        m.coordinates.push_back(joint.coordinates[i]);
        m.qIndex.push_back(qStart + mobod.getFirstQIndex(s) + i);
        m.uIndex.push_back(mobod.getFirstUIndex(s) + i);
        if (m.qIndex.back() != uStart + m.uIndex.back())
          failAt(joint.where, "internal error: Simbody q and u orders differ");
      }
    }
    for (const auto& b : d.bodies) m.bodyMobod.push_back(mobodOf.at(b.name).getMobilizedBodyIndex());
    for (const auto& marker : d.markers) {
      if (!knownBody(marker.info.body))
        failAt(marker.where, "marker '" + marker.info.name + "' is on body '" + marker.info.body +
                                 "', which does not exist" + didYouMean(marker.info.body, frameOwners));
      for (const auto& other : m.markers)
        if (other.name == marker.info.name) failAt(marker.where, "duplicate marker name '" + other.name + "'");
      m.markers.push_back(marker.info);
      m.markerMobod.push_back(mobodOf.at(marker.info.body).getMobilizedBodyIndex());
      m.markerStation.push_back(toSimTK(marker.info.location));
    }
  } catch (const SimTK::Exception::Base& e) {
    throw InputError(d.file, 0, "", std::string("Simbody rejected the model: ") + e.getMessage());
  }
  for (size_t i = 0; i < m.coordinates.size(); ++i)
    for (size_t k = 0; k < i; ++k)
      if (m.coordinates[k].name == m.coordinates[i].name)
        throw InputError(d.file, 0, "", "duplicate coordinate name '" + m.coordinates[i].name + "'");
  // Built from the description Simbody just accepted, so it has the same structure.
  m.tree = RigidBodyTree::build(d);
  for (const RigidBodyTree::MarkerSite& site : m.tree.markers) {
    std::vector<int> coordinates;
    for (int node = site.node; node >= 0; node = m.tree.nodes[node].parent)
      coordinates.push_back(m.tree.nodes[node].coordinate);
    std::sort(coordinates.begin(), coordinates.end());
    m.markerCoordinates.push_back(std::move(coordinates));
  }
  // A translation whose parent node is ground or itself such a translation (parents come first).
  m.baseTranslation.assign(m.coordinates.size(), false);
  for (const TreeNode& node : m.tree.nodes)
    m.baseTranslation[node.coordinate] =
        node.axis >= 3 && (node.parent < 0 || m.baseTranslation[m.tree.nodes[node.parent].coordinate]);
  for (const std::vector<int>& coordinates : m.markerCoordinates) {
    std::vector<int> turning;
    for (int i : coordinates)
      if (!m.baseTranslation[i]) turning.push_back(i);
    m.markerTurningCoordinates.push_back(std::move(turning));
  }
  return std::unique_ptr<Model>(new Model(std::move(impl)));
}

const std::string& Model::name() const { return impl_->name; }
const std::string& Model::file() const { return impl_->file; }
int Model::numCoordinates() const { return static_cast<int>(impl_->coordinates.size()); }
const std::vector<CoordinateInfo>& Model::coordinates() const { return impl_->coordinates; }
const std::vector<MarkerInfo>& Model::markers() const { return impl_->markers; }
Eigen::Vector3d Model::gravity() const { return impl_->gravity; }

Eigen::Vector3d Model::up() const {
  const double g = impl_->gravity.norm();
  return g > 0 ? Eigen::Vector3d(-impl_->gravity / g) : Eigen::Vector3d::UnitY();
}
double Model::totalMass() const { return impl_->matter.calcSystemMass(impl_->defaultState); }
std::vector<std::string> Model::bodyNames() const { return impl_->bodyNames; }
const SimTK::MultibodySystem& Model::system() const { return impl_->system; }

int Model::simbodyQIndex(int k) const {
  if (k < 0 || k >= numCoordinates())
    throw Error("Model::simbodyQIndex: coordinate index " + std::to_string(k) + " out of range");
  return impl_->qIndex[k];
}

int Model::coordinateIndex(const std::string& name) const {
  std::vector<std::string> names;
  for (size_t k = 0; k < impl_->coordinates.size(); ++k) {
    const auto& c = impl_->coordinates[k];
    if (c.name == name || c.path == name) return static_cast<int>(k);
    names.push_back(c.name);
  }
  throw Error("model '" + impl_->name + "' has no coordinate '" + name + "'" + didYouMean(name, names) +
              "; its coordinates are: " + joinNames(names));
}

int Model::markerIndex(const std::string& name) const {
  std::vector<std::string> names;
  for (size_t k = 0; k < impl_->markers.size(); ++k) {
    if (impl_->markers[k].name == name) return static_cast<int>(k);
    names.push_back(impl_->markers[k].name);
  }
  throw Error("model '" + impl_->name + "' has no marker '" + name + "'" + didYouMean(name, names) +
              (names.empty() ? std::string("; it has no markers") : "; its markers are: " + joinNames(names)));
}

std::unique_ptr<ModelData> Model::createData() const {
  auto ws = std::make_unique<ModelData::Workspace>();
  ws->tree = RigidBodyTreeData(impl_->tree);
  ws->kinematics = TreeKinematicsData(impl_->tree);
  ws->state = impl_->defaultState;
  const int nu = impl_->matter.getNumMobilities();
  const int nb = impl_->matter.getNumBodies();
  ws->zeroMobilityForces.resize(nu);
  ws->zeroMobilityForces = 0;
  ws->mobilityForces.resize(nu);
  ws->mobilityForces = 0;
  ws->udot.resize(nu);
  ws->udot = 0;
  ws->residual.resize(nu);
  ws->bodyForces.resize(nb);
  ws->A_GB.resize(nb);
  ws->M.resize(nu, nu);
  return std::unique_ptr<ModelData>(new ModelData(this, std::move(ws)));
}

// ---------- queries ----------

namespace {

void checkSize(const Eigen::VectorXd& v, int n, const char* what, const char* query) {
  if (v.size() != n)
    throw Error(std::string("Model::") + query + ": " + what + " has " + std::to_string(v.size()) +
                " entries, the model has " + std::to_string(n) + " coordinates");
}

}  // namespace

ModelData::Workspace& Model::workspace(ModelData& data, const char* query) const {
  if (data.owner_ != this)
    throw Error(std::string("Model::") + query + ": the ModelData was created by another Model");
  return *data.ws_;
}

namespace {

/// Writes q (coordinate order) into the state (Simbody order).
void setQ(SimTK::State& s, const std::vector<int>& qIndex, const Eigen::VectorXd& q) {
  SimTK::Vector& Q = s.updQ();
  for (size_t k = 0; k < qIndex.size(); ++k) Q[qIndex[k]] = q[k];
}
/// Writes qd = u (coordinate order) into the state.
void setU(SimTK::State& s, const std::vector<int>& qIndex, const Eigen::VectorXd& qd) {
  SimTK::Vector& U = s.updU();
  for (size_t k = 0; k < qIndex.size(); ++k) U[qIndex[k]] = qd[k];
}

}  // namespace

namespace {

void checkInverseDynamicsArguments(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& qdd, const std::vector<MarkerForce>& forces,
                                   int n, size_t numMarkers) {
  checkSize(q, n, "q", "inverseDynamics");
  checkSize(qd, n, "qd", "inverseDynamics");
  checkSize(qdd, n, "qdd", "inverseDynamics");
  for (const auto& f : forces)
    if (f.marker < 0 || f.marker >= static_cast<int>(numMarkers))
      throw Error("Model::inverseDynamics: marker force on marker " + std::to_string(f.marker) +
                  ", which does not exist");
}

}  // namespace

void Model::inverseDynamics(ModelData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            const Eigen::VectorXd& qdd, const std::vector<MarkerForce>& forces,
                            Eigen::VectorXd& tau) const {
  ModelData::Workspace& ws = workspace(data, "inverseDynamics");
  checkInverseDynamicsArguments(q, qd, qdd, forces, numCoordinates(), impl_->markers.size());
  spacetime::inverseDynamics(impl_->tree, ws.tree, q, qd, qdd, forces, tau);
}

void Model::inverseDynamicsGradient(ModelData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                    const Eigen::VectorXd& qdd, const std::vector<MarkerForce>& forces,
                                    const Eigen::VectorXd& mu, Eigen::VectorXd& gq, Eigen::VectorXd& gqd,
                                    Eigen::VectorXd& gqdd, std::vector<Eigen::Vector3d>& gF) const {
  ModelData::Workspace& ws = workspace(data, "inverseDynamicsGradient");
  checkInverseDynamicsArguments(q, qd, qdd, forces, numCoordinates(), impl_->markers.size());
  checkSize(mu, numCoordinates(), "mu", "inverseDynamicsGradient");
  spacetime::inverseDynamicsGradient(impl_->tree, ws.tree, q, qd, qdd, forces, mu, gq, gqd, gqdd, gF);
}

void Model::inverseDynamicsVelocityCurvature(ModelData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& mu,
                                             Eigen::MatrixXd& K2) const {
  ModelData::Workspace& ws = workspace(data, "inverseDynamicsVelocityCurvature");
  checkSize(q, numCoordinates(), "q", "inverseDynamicsVelocityCurvature");
  checkSize(mu, numCoordinates(), "mu", "inverseDynamicsVelocityCurvature");
  spacetime::inverseDynamicsVelocityCurvature(impl_->tree, ws.tree, q, mu, K2);
}

void Model::inverseDynamicsJacobian(ModelData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                    const Eigen::VectorXd& qdd, const std::vector<MarkerForce>& forces,
                                    Eigen::VectorXd& tau, Eigen::MatrixXd& dTauDq, Eigen::MatrixXd& dTauDqd,
                                    Eigen::MatrixXd& M,
                                    std::vector<Eigen::Matrix<double, Eigen::Dynamic, 3>>& dTauDF) const {
  ModelData::Workspace& ws = workspace(data, "inverseDynamicsJacobian");
  checkInverseDynamicsArguments(q, qd, qdd, forces, numCoordinates(), impl_->markers.size());
  spacetime::inverseDynamicsJacobian(impl_->tree, ws.tree, q, qd, qdd, forces, tau, dTauDq, dTauDqd, M, dTauDF);
}

const std::vector<int>& Model::markerCoordinates(int marker) const {
  if (marker < 0 || marker >= static_cast<int>(impl_->markerCoordinates.size()))
    throw Error("Model::markerCoordinates: marker " + std::to_string(marker) + " does not exist");
  return impl_->markerCoordinates[marker];
}

const std::vector<int>& Model::markerTurningCoordinates(int marker) const {
  if (marker < 0 || marker >= static_cast<int>(impl_->markerTurningCoordinates.size()))
    throw Error("Model::markerTurningCoordinates: marker " + std::to_string(marker) + " does not exist");
  return impl_->markerTurningCoordinates[marker];
}

bool Model::isBaseTranslation(int coordinate) const {
  if (coordinate < 0 || coordinate >= static_cast<int>(impl_->baseTranslation.size()))
    throw Error("Model::isBaseTranslation: coordinate " + std::to_string(coordinate) + " does not exist");
  return impl_->baseTranslation[coordinate];
}

void Model::massMatrix(ModelData& data, const Eigen::VectorXd& q, Eigen::MatrixXd& M) const {
  ModelData::Workspace& ws = workspace(data, "massMatrix");
  checkSize(q, numCoordinates(), "q", "massMatrix");
  spacetime::massMatrix(impl_->tree, ws.tree, q, M);
}

void detail::simbodyInverseDynamics(const Model& model, ModelData& data, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                    const std::vector<MarkerForce>& forces, Eigen::VectorXd& tau) {
  const Model::Impl& m = *model.impl_;
  ModelData::Workspace& ws = model.workspace(data, "inverseDynamics");
  const int n = model.numCoordinates();
  checkInverseDynamicsArguments(q, qd, qdd, forces, n, m.markers.size());
  setQ(ws.state, m.qIndex, q);
  setU(ws.state, m.qIndex, qd);
  m.system.realize(ws.state, SimTK::Stage::Velocity);
  // Gravity is not part of Simbody's residual: it enters as applied body forces.
  ws.bodyForces = m.gravityForce.getBodyForces(ws.state);
  for (const auto& f : forces)
    m.matter.addInStationForce(ws.state, m.markerMobod[f.marker], m.markerStation[f.marker],
                               toSimTK(f.force), ws.bodyForces);
  for (int k = 0; k < n; ++k) ws.udot[m.uIndex[k]] = qdd[k];
  m.matter.calcResidualForceIgnoringConstraints(ws.state, ws.zeroMobilityForces, ws.bodyForces,
                                                ws.udot, ws.residual);
  tau.resize(n);
  for (int k = 0; k < n; ++k) tau[k] = ws.residual[m.uIndex[k]];
}

void detail::simbodyMassMatrix(const Model& model, ModelData& data, const Eigen::VectorXd& q,
                               Eigen::MatrixXd& M) {
  const Model::Impl& m = *model.impl_;
  ModelData::Workspace& ws = model.workspace(data, "massMatrix");
  const int n = model.numCoordinates();
  checkSize(q, n, "q", "massMatrix");
  setQ(ws.state, m.qIndex, q);
  m.system.realize(ws.state, SimTK::Stage::Position);
  m.matter.calcM(ws.state, ws.M);
  M.resize(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = ws.M(m.uIndex[i], m.uIndex[j]);
}

namespace {
void checkMarker(int marker, size_t count, const char* query) {
  if (marker < 0 || marker >= static_cast<int>(count))
    throw Error(std::string("Model::") + query + ": marker index " + std::to_string(marker) +
                " out of range (the model has " + std::to_string(count) + " markers)");
}
}  // namespace

// Marker queries run on the tree (TreeKinematics.h): contact constraints call them many times
// per point, and a Simbody station query realizes the whole state each time.
Eigen::Vector3d Model::markerPosition(ModelData& data, const Eigen::VectorXd& q, int marker) const {
  ModelData::Workspace& ws = workspace(data, "markerPosition");
  checkSize(q, numCoordinates(), "q", "markerPosition");
  checkMarker(marker, impl_->markers.size(), "markerPosition");
  return spacetime::markerPosition(impl_->tree, ws.kinematics, q, marker);
}

Eigen::Vector3d Model::markerVelocity(ModelData& data, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& qd, int marker) const {
  ModelData::Workspace& ws = workspace(data, "markerVelocity");
  checkSize(q, numCoordinates(), "q", "markerVelocity");
  checkSize(qd, numCoordinates(), "qd", "markerVelocity");
  checkMarker(marker, impl_->markers.size(), "markerVelocity");
  MarkerKinematics k;
  spacetime::markerKinematics(impl_->tree, ws.kinematics, q, qd, qd, marker, k);
  return k.velocity;
}

Eigen::Vector3d Model::markerAcceleration(ModelData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                          const Eigen::VectorXd& qdd, int marker) const {
  ModelData::Workspace& ws = workspace(data, "markerAcceleration");
  checkSize(q, numCoordinates(), "q", "markerAcceleration");
  checkSize(qd, numCoordinates(), "qd", "markerAcceleration");
  checkSize(qdd, numCoordinates(), "qdd", "markerAcceleration");
  checkMarker(marker, impl_->markers.size(), "markerAcceleration");
  MarkerKinematics k;
  spacetime::markerKinematics(impl_->tree, ws.kinematics, q, qd, qdd, marker, k);
  return k.acceleration;
}

void Model::markerJacobian(ModelData& data, const Eigen::VectorXd& q, int marker,
                           Eigen::MatrixXd& J) const {
  ModelData::Workspace& ws = workspace(data, "markerJacobian");
  checkSize(q, numCoordinates(), "q", "markerJacobian");
  checkMarker(marker, impl_->markers.size(), "markerJacobian");
  spacetime::markerJacobian(impl_->tree, ws.kinematics, q, marker, J);
}

void Model::markerPositionHessian(ModelData& data, const Eigen::VectorXd& q, int marker, const Eigen::Vector3d& w,
                                  Eigen::MatrixXd& H) const {
  ModelData::Workspace& ws = workspace(data, "markerPositionHessian");
  checkSize(q, numCoordinates(), "q", "markerPositionHessian");
  checkMarker(marker, impl_->markers.size(), "markerPositionHessian");
  spacetime::markerPositionHessian(impl_->tree, ws.kinematics, q, marker, w, H);
}

void Model::forwardDynamics(ModelData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            const Eigen::VectorXd& tau, const std::vector<MarkerForce>& forces,
                            Eigen::VectorXd& qdd) const {
  const Impl& m = *impl_;
  ModelData::Workspace& ws = workspace(data, "forwardDynamics");
  const int n = numCoordinates();
  checkSize(q, n, "q", "forwardDynamics");
  checkSize(qd, n, "qd", "forwardDynamics");
  checkSize(tau, n, "tau", "forwardDynamics");
  for (const auto& f : forces)
    if (f.marker < 0 || f.marker >= static_cast<int>(m.markers.size()))
      throw Error("Model::forwardDynamics: marker force on marker " + std::to_string(f.marker) +
                  ", which does not exist");
  try {
    setQ(ws.state, m.qIndex, q);
    setU(ws.state, m.qIndex, qd);
    // Simbody's forward dynamics operator needs the Dynamics stage (articulated inertias).
    m.system.realize(ws.state, SimTK::Stage::Dynamics);
    ws.bodyForces = m.gravityForce.getBodyForces(ws.state);
    for (const auto& f : forces)
      m.matter.addInStationForce(ws.state, m.markerMobod[f.marker], m.markerStation[f.marker],
                                 toSimTK(f.force), ws.bodyForces);
    for (int k = 0; k < n; ++k) ws.mobilityForces[m.uIndex[k]] = tau[k];
    m.matter.calcAccelerationIgnoringConstraints(ws.state, ws.mobilityForces, ws.bodyForces,
                                                 ws.udot, ws.A_GB);
  } catch (const SimTK::Exception::Base& e) {
    throw Error("Model::forwardDynamics: Simbody failed for model '" + m.name + "': " + e.getMessage());
  }
  qdd.resize(n);
  for (int k = 0; k < n; ++k) qdd[k] = ws.udot[m.uIndex[k]];
  if (!qdd.allFinite())
    throw Error("Model::forwardDynamics: the accelerations of model '" + m.name +
                "' are not finite (is a massless body at the end of a chain?)");
}

void Model::bodyPose(ModelData& data, const Eigen::VectorXd& q, int body, Eigen::Vector3d& p,
                     Eigen::Matrix3d& R) const {
  const Impl& m = *impl_;
  ModelData::Workspace& ws = workspace(data, "bodyPose");
  checkSize(q, numCoordinates(), "q", "bodyPose");
  if (body < 0 || body >= static_cast<int>(m.bodyMobod.size()))
    throw Error("Model::bodyPose: body index " + std::to_string(body) + " out of range (the model has " +
                std::to_string(m.bodyMobod.size()) + " bodies)");
  setQ(ws.state, m.qIndex, q);
  m.system.realize(ws.state, SimTK::Stage::Position);
  const SimTK::Transform& X_GB = m.matter.getMobilizedBody(m.bodyMobod[body]).getBodyTransform(ws.state);
  for (int i = 0; i < 3; ++i) {
    p[i] = X_GB.p()[i];
    for (int j = 0; j < 3; ++j) R(i, j) = X_GB.R().asMat33()(i, j);
  }
}

}  // namespace spacetime
