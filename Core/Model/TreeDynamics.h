#pragma once
/// @file A minimal rigid-body tree and the two textbook algorithms the optimizer calls most:
/// inverse dynamics (recursive Newton-Euler) and the joint-space mass matrix (composite rigid
/// body algorithm), after R. Featherstone, "Rigid Body Dynamics Algorithms", Springer 2008,
/// chapters 5 and 6. Pinocchio style: RigidBodyTree is immutable once built; everything an
/// algorithm writes lives in a RigidBodyTreeData (one per thread).
///
/// Why not Simbody (which Model still uses for everything else): Simbody's realize() machinery
/// (state digests, stage bookkeeping, dynamic_casts) costs more than the arithmetic of a small
/// model's inverse dynamics, and the optimizer calls inverse dynamics several times per point per
/// iteration. Pinocchio, which does exactly this fast, is not packaged in Debian, so the
/// algorithms are written here. They compute what Simbody computes for the same description
/// (tested against Simbody for every shipped model to 1e-10).
///
/// The tree. Every joint is split into nodes of one degree of freedom whose motion subspace is
/// a constant unit vector in the node's own frame (the axes ModelTopology.h's jointAxes lists):
/// - Pin: one node whose frame is the child joint frame M, rotating about its z axis;
/// - Slider: one node (frame M) translating along its x axis;
/// - Planar (rz, tx, ty; Simbody's X_FM = (Rz(rz), (tx, ty, 0) in F)): two massless nodes
///   translating along the parent joint frame's x and then y axis, then a node (frame M)
///   rotating about z;
/// - Ball (rx, ry, rz; body-fixed X-Y-Z Euler angles, Simbody's Gimbal): two massless nodes
///   rotating about the parent joint frame's x axis and then about the rotated y axis, then a
///   node (frame M) rotating about the twice-rotated z axis;
/// - Free (rx, ry, rz, tx, ty, tz; Simbody's Bushing: X_FM = ((tx, ty, tz) in F, Rx Ry Rz)):
///   three massless nodes translating along F's x, y and z axes, then the Ball's three nodes;
/// - Weld: no node; the child body is merged into the node its parent body moves with (bodies
///   welded to ground move with nothing and take no part).
/// A chain of one-dof nodes is exactly the multi-dof joint: its coordinates are the joint's and
/// their derivatives the speeds, since each node's q' is its own speed (Simbody's Bushing header
/// says the same of translation + three pins). Massless nodes cost a few flops and need no
/// special case in either algorithm.
/// Each body's mass properties are expressed in its node's frame and summed per node; markers
/// become stations in their node's frame. Nodes are in topological order (parents first), and
/// each knows its coordinate (OpenSim coordinate order: the file's joint order), so tau and M
/// come out in coordinate order directly.
///
/// Spatial vectors are 6-vectors [angular; linear] (Featherstone's and Simbody's order, not
/// Pinocchio's), expressed in a node's frame about its origin.
#include <vector>

#include <Eigen/Core>

#include "Core/Model/Model.h"

namespace spacetime {

struct ModelDescription;
struct ModelTopology;

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// A rigid transform: the placement of a frame C in a frame P. `R` holds C's axes in P, `p` is
/// C's origin in P.
struct TreePose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

/// A spatial inertia in some frame, about that frame's origin: mass `m`, first mass moment
/// `h` = m c (c the mass center), rotational inertia `I` about the origin. Zero mass is fine.
struct TreeInertia {
  double m = 0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
};

/// One degree of freedom of the tree.
struct TreeNode {
  int parent = -1;      ///< parent node, -1 for ground; always < this node's index
  int coordinate = 0;   ///< index of its coordinate in q, qd, qdd, tau (coordinate order)
  /// Its motion subspace: the unit spatial vector e_axis in its own frame: 0, 1, 2 = rotation
  /// about x, y, z; 3, 4, 5 = translation along x, y, z.
  int axis = 2;
  TreePose placement;   ///< the node's frame in its parent's at q = 0
  TreeInertia inertia;  ///< every body moving with the node, in the node's frame
};

/// A rigid-body tree built once from a model description (see the file comment).
struct RigidBodyTree {
  /// Builds the tree from a description and its checked structure: one node per axis of each
  /// joint (ModelTopology's jointAxes), the joints in the topology's order.
  /// @param description the model's bodies, frames and markers.
  /// @param topology modelTopology(description), which has done every structural check; the
  ///   build itself throws nothing.
  static RigidBodyTree build(const ModelDescription& description, const ModelTopology& topology);

  struct MarkerSite {
    int node = -1;  ///< -1: the marker is on ground (or a body welded to it)
    Eigen::Vector3d station = Eigen::Vector3d::Zero();  ///< in the node's frame
  };

  int numCoordinates = 0;
  std::vector<TreeNode> nodes;  ///< topological order
  std::vector<MarkerSite> markers;  ///< per marker, in the description's order
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< in ground
};

/// Per-thread workspace of a RigidBodyTree, one entry per node, sized once by its constructor.
struct RigidBodyTreeData {
  RigidBodyTreeData() = default;
  explicit RigidBodyTreeData(const RigidBodyTree& tree);
  std::vector<TreePose> placement;   ///< node in parent at the current q
  std::vector<Eigen::Matrix3d> R0;   ///< node axes in ground (only with marker forces)
  std::vector<Vector6d> v, a, f;     ///< velocity, acceleration (- gravity), force
  std::vector<TreeInertia> composite;  ///< composite inertias (mass matrix)
  /// inverseDynamicsGradient only: the parent's velocity and acceleration in the node's frame,
  /// the virtual velocity omega, and the adjoints of v and a.
  std::vector<Vector6d> parentV, parentA, omega, vBar, aBar;
  /// inverseDynamicsGradient's tau, inverseDynamicsJacobian's unit weight and gradients.
  Eigen::VectorXd tauScratch, unitScratch, gq, gqd, gqdd;
  std::vector<Eigen::Vector3d> gF;
};

/// The node's placement in its parent at coordinate value `q`: placement * X_J(q), X_J the
/// rotation about or translation along the node's axis by q. Allocates nothing.
void nodePlacement(const TreeNode& node, double q, TreePose& X);

/// Recursive Newton-Euler (Featherstone 2008, table 5.1, in node coordinates), gravity entering
/// as a base acceleration of -g: tau = M(q) qdd + C(q, qd) - G(q) - sum_i J_i^T F_i, where F_i is
/// a ground-frame force at marker `forces[i].marker`. `tau` is resized to numCoordinates. No
/// argument checks (Model does them); q, qd, qdd have numCoordinates entries and marker indices
/// are valid. Allocates nothing once `tau` has the right size.
void inverseDynamics(const RigidBodyTree& tree, RigidBodyTreeData& data, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                     const std::vector<MarkerForce>& forces, Eigen::VectorXd& tau);

/// The gradient of phi = mu^T tau(q, qd, qdd, F) (tau as inverseDynamics computes it) with
/// respect to every input: gq, gqd, gqdd (each numCoordinates) and gF (per entry of `forces`,
/// d phi / d F in ground), by reverse-mode differentiation of recursive Newton-Euler written out
/// by hand, in O(nodes) like inverseDynamics itself (about three times its cost).
///
/// Why by hand: no automatic differentiation library in Debian reaches native speed on code
/// this small (CppAD and ADOL-C interpret a tape), and this gradient is what the exact Hessian
/// of the Lagrangian differences: n + 1 gradients per point instead of ~(2n)^2 inverse dynamics,
/// which makes the Hessian O(n^2) per point instead of O(n^3).
///
/// The derivation: with omega_i = X_i omega_parent + S_i mu_i (the velocity the tree would
/// have at speeds mu), phi = sum_i omega_i^T f_i, f_i a node's own net force (the adjoint of
/// the backward pass is the forward recursion for omega). Each joint transform depends on its
/// own coordinate only, d(X_i m)/dq_i = -S_i x (X_i m) (Featherstone 2008, eq. 3.33 and
/// section 3.9 for motion transforms), so the adjoint sweep is one more backward pass over
/// the tree. A ground-frame force F at station s of node j adds -F . (R0_j (w x s + v)) for
/// omega_j = [w; v], and its direction in the node's frame turns with every rotating ancestor.
/// Tested against central differences of inverseDynamics for every shipped model.
void inverseDynamicsGradient(const RigidBodyTree& tree, RigidBodyTreeData& data, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                             const std::vector<MarkerForce>& forces, const Eigen::VectorXd& mu,
                             Eigen::VectorXd& gq, Eigen::VectorXd& gqd, Eigen::VectorXd& gqdd,
                             std::vector<Eigen::Vector3d>& gF);

/// The q'-q' block of the Hessian of phi = mu^T tau: d^2 phi / dq'^2 = 2 K(q), where phi =
/// q'^T K(q) q' + (terms without q'), since recursive Newton-Euler's velocity products are
/// homogeneous quadratic in q'. Column i of `K2` (n x n, resized) is d phi / dq' at q' = e_i:
/// the velocity part of inverseDynamicsGradient's sweeps alone (v, the virtual velocity omega
/// and the adjoints of v and a), with the placements computed once for all columns. The same
/// arithmetic as inverseDynamicsGradient's gqd at those speeds, at about half of its work per
/// column: q'' and the marker forces do not enter d phi / dq'. Allocates nothing once `K2` and the
/// workspace have their sizes.
void inverseDynamicsVelocityCurvature(const RigidBodyTree& tree, RigidBodyTreeData& data, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& mu, Eigen::MatrixXd& K2);

/// tau = inverseDynamics(q, qd, qdd, F) and its Jacobian: dq = d tau / dq, dqd = d tau / dqd,
/// M = d tau / dqdd (the mass matrix) and dF[f] = d tau / dF_f (n x 3, F_f in ground). Row i is
/// the gradient of tau_i: one inverse dynamics, then the reverse sweeps of
/// inverseDynamicsGradient once per coordinate with mu = e_i (about twice an inverse dynamics
/// each). Outputs are resized; no allocation once they have their sizes.
void inverseDynamicsJacobian(const RigidBodyTree& tree, RigidBodyTreeData& data, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                             const std::vector<MarkerForce>& forces, Eigen::VectorXd& tau,
                             Eigen::MatrixXd& dq, Eigen::MatrixXd& dqd, Eigen::MatrixXd& M,
                             std::vector<Eigen::Matrix<double, Eigen::Dynamic, 3>>& dF);

/// Joint-space mass matrix by the composite rigid body algorithm (Featherstone 2008, table
/// 6.2). `M` is resized to n x n and allocates nothing once it has that size.
void massMatrix(const RigidBodyTree& tree, RigidBodyTreeData& data, const Eigen::VectorXd& q,
                Eigen::MatrixXd& M);

}  // namespace spacetime
