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

}  // namespace spacetime
