#pragma once
/// @file Marker kinematics on a RigidBodyTree: position, velocity and acceleration of a marker in
/// ground, and its Jacobian, by one outward pass over the marker's ancestor nodes in ground-frame
/// vectors (the classical velocity and acceleration recursions of Featherstone 2008, sec. 2.9 and
/// 5.3, written with ground-frame angular and linear vectors instead of spatial ones, since only
/// points are needed here).
///
/// Why not Simbody (which the tree is tested against): a Simbody station query realizes the whole
/// state (~5 us), and a contact constraint needs a marker's motion and its differences dozens of
/// times per point; here one marker costs a few dozen flops per ancestor node. Pinocchio-style:
/// the tree is read-only, everything written lives in a TreeKinematicsData.
#include <vector>

#include <Eigen/Core>

#include "Core/Model/TreeDynamics.h"

namespace spacetime {

/// Scratch of markerKinematics / markerJacobian, per thread, sized once by the constructor.
struct TreeKinematicsData {
  TreeKinematicsData() = default;
  explicit TreeKinematicsData(const RigidBodyTree& tree);
  std::vector<int> chain;                 ///< the marker's ancestor nodes, root first
  std::vector<Eigen::Matrix3d> R;         ///< node axes in ground
  std::vector<Eigen::Vector3d> p, axis;   ///< node origin and its motion axis, in ground
  std::vector<Eigen::Vector3d> w, v;      ///< angular velocity, origin velocity
  std::vector<Eigen::Vector3d> alpha, a;  ///< angular acceleration, origin acceleration
  std::vector<Eigen::Vector3d> column;    ///< the marker's Jacobian column per node
};

/// A marker's motion in ground.
struct MarkerKinematics {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

/// Position, velocity (J q') and acceleration (J q'' + J' q') of marker `marker` at (q, qd, qdd).
/// A node's motion axis is e_axis in its own frame (0-2: rotation about x, y, z; 3-5: translation
/// along x, y, z). No argument checks (Model does them). Allocates nothing.
void markerKinematics(const RigidBodyTree& tree, TreeKinematicsData& data, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, int marker, MarkerKinematics& out);

/// Position of marker `marker` at q (no velocities computed).
Eigen::Vector3d markerPosition(const RigidBodyTree& tree, TreeKinematicsData& data, const Eigen::VectorXd& q,
                               int marker);

/// d(position)/dq of marker `marker`, 3 x numCoordinates (coordinate order); `J` is resized and
/// allocates nothing once it has that size.
void markerJacobian(const RigidBodyTree& tree, TreeKinematicsData& data, const Eigen::VectorXd& q, int marker,
                    Eigen::MatrixXd& J);

/// The second derivative of w . position of marker `marker` with respect to q, n x n (coordinate
/// order), for a fixed ground-frame weight w: H = sum_k w_k d^2 p_k / dq dq. `H` is resized.
/// Closed form on the chain (each node a 1-dof rotation or translation): the Jacobian column of
/// node b, c_b (e_b x (p - o_b) for a rotation, e_b for a translation), is a vector carried rigidly
/// by every proximal rotation a and changed by no translation, so for a proximal to b (or a = b)
/// d c_b / dq_a = d c_a / dq_b = e_a x c_b when a rotates, 0 when it translates. The acceleration
/// of the marker is J q'' + q'^T (d^2 p / dq dq) q', which makes this also the Hessian of
/// w . acceleration in q' (times 2) and its q-q'' block.
void markerPositionHessian(const RigidBodyTree& tree, TreeKinematicsData& data, const Eigen::VectorXd& q,
                           int marker, const Eigen::Vector3d& w, Eigen::MatrixXd& H);
}  // namespace spacetime
