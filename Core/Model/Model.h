#pragma once
/// @file The multibody model: a Simbody system built from a model file, with the kinematics and
/// dynamics queries the spacetime method needs, in OpenSim's coordinate order.
///
/// Pinocchio style: a Model is immutable once loaded; everything a query writes lives in a
/// ModelData (one SimTK::State, the RigidBodyTree's scratch and scratch vectors). One Model can
/// serve many threads at once, each with its own ModelData.
///
/// Inverse dynamics, the mass matrix and the marker queries run on a RigidBodyTree (TreeDynamics.h),
/// the rest on Simbody; both are built from one checked structure and joint order (ModelTopology.h).
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace spacetime {

struct ModelDescription;

/// One generalized coordinate, as the model file defines it.
struct CoordinateInfo {
  std::string name;   ///< e.g. "q1"
  std::string joint;  ///< the joint that owns it, e.g. "shoulder"
  std::string path;   ///< "/jointset/<joint>/<coordinate>" (OpenSim's column stem)
  double defaultValue = 0;
  double rangeMin = -std::numeric_limits<double>::infinity();
  double rangeMax = std::numeric_limits<double>::infinity();
  /// The range is a limit of the motion (an .osim Coordinate's `clamped`; never for a URDF joint
  /// yet): the tool bounds the coordinate by it (SpacetimeTool's coordinate_ranges).
  bool clamped = false;
  bool rotational = true;  ///< false for translations (m instead of rad)
  bool actuated = false;   ///< true when a CoordinateActuator drives it
  std::string actuator;    ///< that actuator's name ("" when not actuated)
  double optimalForce = 1;  ///< the actuator's optimal_force (tau = optimalForce * control)
  double minControl = -std::numeric_limits<double>::infinity();
  double maxControl = std::numeric_limits<double>::infinity();
};

/// A point fixed on a body. `body` is a body name or "ground"; `location` is in the body frame.
struct MarkerInfo {
  std::string name;
  std::string body;
  Eigen::Vector3d location = Eigen::Vector3d::Zero();
};

/// A force in ground frame applied at a marker's point (used for contact forces later).
struct MarkerForce {
  int marker = 0;  ///< index into Model::markers()
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
};

class Model;
class ModelData;
struct ModelTesting;

/// Per-thread workspace of a Model: a SimTK::State and scratch vectors, so that queries allocate
/// nothing. Create it with Model::createData(); use it only with the Model that created it, and
/// from one thread at a time.
class ModelData {
 public:
  ~ModelData();
  ModelData(const ModelData&) = delete;
  ModelData& operator=(const ModelData&) = delete;

 private:
  friend class Model;
  struct Workspace;
  ModelData(const Model* owner, std::unique_ptr<Workspace> workspace);
  const Model* owner_;
  std::unique_ptr<Workspace> ws_;
};

/// A multibody model read from a model file. Coordinates are in OpenSim's order: joints in the
/// file's JointSet order, each joint's coordinates in the joint's order. Bodies are numbered in
/// the file's BodySet order (ground excluded). All vectors of generalized quantities (q, q', q'',
/// tau) have numCoordinates() entries in that order; q' = u for every supported joint.
///
/// Every query taking q, qd, qdd or tau throws Error if a vector has the wrong size, if a marker
/// or body index is out of range, or if `data` was created by another Model.
class Model {
 public:
  /// Loads a model file, chosen by extension: ".osim" (OpenSim 4, OsimReader.h) or ".urdf"
  /// (UrdfReader.h). Other kinds throw InputError "unsupported model file kind". Throws Error if the file does not exist, and
  /// InputError (file, line, element) for anything in it spacetime cannot read or build.
  /// Logs one spdlog info line listing the visual-only elements it skipped.
  static std::unique_ptr<Model> load(const std::string& path);
  /// Builds a model from a description (what load() does after reading the file). Throws
  /// InputError at the description's file and lines for structural errors (modelTopology's: a
  /// joint whose child is ground, a loop, a body not connected to ground, bad inertia, ...).
  static std::unique_ptr<Model> build(const ModelDescription& description);
  ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  /// The model's name (the Model element's name attribute).
  const std::string& name() const;
  /// The path the model was loaded from.
  const std::string& file() const;
  /// Number of generalized coordinates (= number of mobilities).
  int numCoordinates() const;
  /// The coordinates, in coordinate order.
  const std::vector<CoordinateInfo>& coordinates() const;
  /// Index of a coordinate by name ("q1") or path ("/jointset/shoulder/q1"). Throws Error
  /// (with a "did you mean") if there is none.
  int coordinateIndex(const std::string& name) const;
  /// The markers, in the file's MarkerSet order.
  const std::vector<MarkerInfo>& markers() const;
  /// Index of a marker by name. Throws Error (with a "did you mean") if there is none.
  int markerIndex(const std::string& name) const;
  /// Gravity in ground (m/s^2).
  Eigen::Vector3d gravity() const;
  /// The ground's up direction, a unit vector: minus gravity's direction, or +y (OpenSim's
  /// convention) in a model without gravity. Every contact, height and soundness computation
  /// measures heights along it, so a URDF model with gravity along -z stands on the x-y plane.
  Eigen::Vector3d up() const;
  /// The sum of every body's mass (kg).
  double totalMass() const;
  /// Body names in the file's BodySet order (ground excluded); the index is bodyPose()'s `body`.
  std::vector<std::string> bodyNames() const;
  /// A fresh workspace for this model, its state at the coordinates' default values.
  std::unique_ptr<ModelData> createData() const;

  /// Inverse dynamics: tau = M(q) qdd + C(q, qd) - G(q) - sum_i J_i(q)^T F_i, the generalized
  /// forces (coordinate order) that produce accelerations qdd under gravity and the given
  /// marker forces. `tau` is resized to numCoordinates(). Computed by recursive Newton-Euler on
  /// the model's RigidBodyTree (TreeDynamics.h), not through Simbody; allocates nothing once
  /// `tau` has the right size.
  void inverseDynamics(ModelData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                       const Eigen::VectorXd& qdd, const std::vector<MarkerForce>& forces,
                       Eigen::VectorXd& tau) const;
  /// The gradient of mu^T tau(q, qd, qdd, F) with respect to q, qd, qdd and every force in
  /// `forces` (ground frame, one 3-vector each), tau as inverseDynamics computes it, by reverse
  /// mode on the tree (inverseDynamicsGradient in TreeDynamics.h: about three inverse dynamics'
  /// cost). The outputs are resized; `mu` has numCoordinates() entries.
  void inverseDynamicsGradient(ModelData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               const Eigen::VectorXd& qdd, const std::vector<MarkerForce>& forces,
                               const Eigen::VectorXd& mu, Eigen::VectorXd& gq, Eigen::VectorXd& gqd,
                               Eigen::VectorXd& gqdd, std::vector<Eigen::Vector3d>& gF) const;
  /// d^2(mu^T tau) / dq'^2 (n x n, resized): tau's velocity products are homogeneous quadratic in
  /// q', so this depends on q and mu only; column i is the q' part of inverseDynamicsGradient at
  /// q' = e_i (inverseDynamicsVelocityCurvature in TreeDynamics.h, about half its work).
  void inverseDynamicsVelocityCurvature(ModelData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& mu,
                                        Eigen::MatrixXd& K2) const;
  /// tau as inverseDynamics computes it, with its exact Jacobian: dTauDq, dTauDqd (n x n), the
  /// mass matrix M = d tau / dqdd, and per entry of `forces` d tau / dF (n x 3, F in ground).
  /// One inverse dynamics and n reverse sweeps (inverseDynamicsJacobian in TreeDynamics.h).
  /// The outputs are resized.
  void inverseDynamicsJacobian(ModelData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               const Eigen::VectorXd& qdd, const std::vector<MarkerForce>& forces,
                               Eigen::VectorXd& tau, Eigen::MatrixXd& dTauDq, Eigen::MatrixXd& dTauDqd,
                               Eigen::MatrixXd& M, std::vector<Eigen::Matrix<double, Eigen::Dynamic, 3>>& dTauDF) const;
  /// The joint-space mass matrix M(q) (n x n, coordinate order); `M` is resized. Computed by
  /// the composite rigid body algorithm on the model's RigidBodyTree (TreeDynamics.h).
  void massMatrix(ModelData& data, const Eigen::VectorXd& q, Eigen::MatrixXd& M) const;
  /// Position of a marker in ground. The marker queries run on the rigid-body tree
  /// (TreeKinematics.h) and allocate nothing.
  Eigen::Vector3d markerPosition(ModelData& data, const Eigen::VectorXd& q, int marker) const;
  /// Velocity of a marker in ground.
  Eigen::Vector3d markerVelocity(ModelData& data, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& qd, int marker) const;
  /// Acceleration of a marker in ground: J(q) qdd + J'(q, qd) qd.
  Eigen::Vector3d markerAcceleration(ModelData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::VectorXd& qdd, int marker) const;
  /// The coordinates a marker's motion depends on (those of the joints between it and ground),
  /// ascending. Every derivative of its position, velocity or acceleration with respect to any
  /// other coordinate (or its speed or acceleration) is exactly zero.
  const std::vector<int>& markerCoordinates(int marker) const;
  /// Whether a coordinate is a translation with only translations between it and ground (a
  /// floating base's x and y): its value moves everything after it rigidly, turning nothing, in a
  /// uniform gravity field, so inverse dynamics, marker velocities, accelerations and Jacobians
  /// do not depend on it (marker positions do, linearly). Throws Error for a bad index.
  bool isBaseTranslation(int coordinate) const;
  /// markerCoordinates without the base translations (isBaseTranslation), ascending: the
  /// coordinates the marker's velocity, acceleration and Jacobian depend on. Throws Error for a
  /// bad index.
  const std::vector<int>& markerTurningCoordinates(int marker) const;
  /// d(markerPosition)/dq, 3 x n (coordinate order); `J` is resized.
  void markerJacobian(ModelData& data, const Eigen::VectorXd& q, int marker,
                      Eigen::MatrixXd& J) const;
  /// d^2(w . markerPosition)/dq^2 for a ground-frame weight w, n x n (coordinate order), in closed
  /// form (TreeKinematics' markerPositionHessian); `H` is resized. Also the q-q'' block of the
  /// second derivatives of w . markerAcceleration, and half their q'-q' block.
  void markerPositionHessian(ModelData& data, const Eigen::VectorXd& q, int marker, const Eigen::Vector3d& w,
                             Eigen::MatrixXd& H) const;
  /// Forward dynamics: the accelerations qdd solving M(q) qdd = tau - C(q, qd) + G(q) +
  /// sum_i J_i^T F_i (the inverse of inverseDynamics). `qdd` is resized. Throws Error if
  /// Simbody cannot solve (e.g. a massless body that ends a chain).
  void forwardDynamics(ModelData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                       const Eigen::VectorXd& tau, const std::vector<MarkerForce>& forces,
                       Eigen::VectorXd& qdd) const;
  /// Body frame origin position `p` and rotation `R` (body axes in ground) in ground, for
  /// drawing. `body` indexes bodyNames().
  void bodyPose(ModelData& data, const Eigen::VectorXd& q, int body, Eigen::Vector3d& p,
                Eigen::Matrix3d& R) const;

 private:
  friend struct ModelTesting;  // the tests' cross-check against Simbody (ModelTesting.h)
  struct Impl;
  explicit Model(std::unique_ptr<Impl> impl);
  /// The workspace of `data`; throws Error if `data` was created by another Model.
  ModelData::Workspace& workspace(ModelData& data, const char* query) const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace spacetime
