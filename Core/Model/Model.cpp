#include "Core/Model/Model.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"
#include "Core/Model/ModelDescription.h"
#include "Core/Model/ModelInternals.h"
#include "Core/Model/ModelTopology.h"
#include "Core/Model/OsimReader.h"
#include "Core/Model/UrdfReader.h"

namespace spacetime {

ModelData::ModelData(const Model* owner, std::unique_ptr<Workspace> workspace)
    : owner_(owner), ws_(std::move(workspace)) {}
ModelData::~ModelData() = default;

namespace {

/// Which coordinates each marker depends on, read off the tree: every node between it and
/// ground, and those of them that are base translations (isBaseTranslation).
void coordinateDependencies(const RigidBodyTree& tree, int numCoordinates,
                            std::vector<std::vector<int>>& markerCoordinates, std::vector<bool>& baseTranslation,
                            std::vector<std::vector<int>>& markerTurningCoordinates) {
  for (const RigidBodyTree::MarkerSite& site : tree.markers) {
    std::vector<int> coordinates;
    for (int node = site.node; node >= 0; node = tree.nodes[node].parent)
      coordinates.push_back(tree.nodes[node].coordinate);
    std::sort(coordinates.begin(), coordinates.end());
    markerCoordinates.push_back(std::move(coordinates));
  }
  // A translation whose parent node is ground or itself such a translation (parents come first).
  baseTranslation.assign(numCoordinates, false);
  for (const TreeNode& node : tree.nodes)
    baseTranslation[node.coordinate] =
        node.axis >= 3 && (node.parent < 0 || baseTranslation[tree.nodes[node.parent].coordinate]);
  for (const std::vector<int>& coordinates : markerCoordinates) {
    std::vector<int> turning;
    for (int i : coordinates)
      if (!baseTranslation[i]) turning.push_back(i);
    markerTurningCoordinates.push_back(std::move(turning));
  }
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
  const ModelTopology topology = modelTopology(d);
  auto impl = std::make_unique<Impl>();
  Impl& m = *impl;
  m.name = d.name;
  m.file = d.file;
  m.gravity = d.gravity;
  m.coordinates = topology.coordinates;
  for (const BodyDescription& b : d.bodies) m.bodyNames.push_back(b.name);
  for (const MarkerDescription& marker : d.markers) m.markers.push_back(marker.info);
  buildSimbodySystem(d, topology, m.simbody);
  m.tree = RigidBodyTree::build(d, topology);
  coordinateDependencies(m.tree, topology.numCoordinates(), m.markerCoordinates, m.baseTranslation,
                         m.markerTurningCoordinates);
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
double Model::totalMass() const { return impl_->simbody.matter.calcSystemMass(impl_->simbody.defaultState); }
std::vector<std::string> Model::bodyNames() const { return impl_->bodyNames; }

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
  ws->state = impl_->simbody.defaultState;
  const int nu = impl_->simbody.matter.getNumMobilities();
  const int nb = impl_->simbody.matter.getNumBodies();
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

void checkSize(const Eigen::VectorXd& v, int n, const char* what, const char* query) {
  if (v.size() != n)
    throw Error(std::string("Model::") + query + ": " + what + " has " + std::to_string(v.size()) +
                " entries, the model has " + std::to_string(n) + " coordinates");
}

ModelData::Workspace& Model::workspace(ModelData& data, const char* query) const {
  if (data.owner_ != this)
    throw Error(std::string("Model::") + query + ": the ModelData was created by another Model");
  return *data.ws_;
}

void checkMarkerForces(const std::vector<MarkerForce>& forces, size_t numMarkers, const char* query) {
  for (const auto& f : forces)
    if (f.marker < 0 || f.marker >= static_cast<int>(numMarkers))
      throw Error(std::string("Model::") + query + ": marker force on marker " + std::to_string(f.marker) +
                  ", which does not exist");
}

void checkInverseDynamicsArguments(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& qdd, const std::vector<MarkerForce>& forces,
                                   int n, size_t numMarkers) {
  checkSize(q, n, "q", "inverseDynamics");
  checkSize(qd, n, "qd", "inverseDynamics");
  checkSize(qdd, n, "qdd", "inverseDynamics");
  checkMarkerForces(forces, numMarkers, "inverseDynamics");
}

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
  const SimbodySystem& m = impl_->simbody;
  ModelData::Workspace& ws = workspace(data, "forwardDynamics");
  const int n = numCoordinates();
  checkSize(q, n, "q", "forwardDynamics");
  checkSize(qd, n, "qd", "forwardDynamics");
  checkSize(tau, n, "tau", "forwardDynamics");
  checkMarkerForces(forces, impl_->markers.size(), "forwardDynamics");
  try {
    setQ(ws.state, m.qIndex, q);
    setU(ws.state, m.qIndex, qd);
    // Simbody's forward dynamics operator needs the Dynamics stage (articulated inertias).
    m.system.realize(ws.state, SimTK::Stage::Dynamics);
    appliedBodyForces(m, ws.state, forces, ws.bodyForces);
    for (int k = 0; k < n; ++k) ws.mobilityForces[m.uIndex[k]] = tau[k];
    m.matter.calcAccelerationIgnoringConstraints(ws.state, ws.mobilityForces, ws.bodyForces,
                                                 ws.udot, ws.A_GB);
  } catch (const SimTK::Exception::Base& e) {
    throw Error("Model::forwardDynamics: Simbody failed for model '" + impl_->name + "': " + e.getMessage());
  }
  qdd.resize(n);
  for (int k = 0; k < n; ++k) qdd[k] = ws.udot[m.uIndex[k]];
  if (!qdd.allFinite())
    throw Error("Model::forwardDynamics: the accelerations of model '" + impl_->name +
                "' are not finite (is a massless body at the end of a chain?)");
}

void Model::bodyPose(ModelData& data, const Eigen::VectorXd& q, int body, Eigen::Vector3d& p,
                     Eigen::Matrix3d& R) const {
  const SimbodySystem& m = impl_->simbody;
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
