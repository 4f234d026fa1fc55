#include "Core/Model/TreeDynamics.h"

#include <cmath>

#include <Eigen/Geometry>

#include "Core/Model/ModelDescription.h"
#include "Core/Model/ModelTopology.h"

namespace spacetime {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

/// a * b: the placement of frame C in A from B in A and C in B.
TreePose compose(const TreePose& a, const TreePose& b) {
  return {a.R * b.R, a.p + a.R * b.p};
}

TreePose inverse(const TreePose& x) {
  const Matrix3d Rt = x.R.transpose();
  return {Rt, -(Rt * x.p)};
}

TreePose poseOf(const BodyFrame& f) { return {f.rotation, f.translation}; }

/// A body's mass properties (inertia about the mass center, body frame) in frame N, given the
/// body's placement X_NB.
TreeInertia inertiaIn(const TreePose& X_NB, const BodyDescription& b) {
  const auto& J = b.inertia;  // Ixx Iyy Izz Ixy Ixz Iyz
  Matrix3d aboutCom;
  aboutCom << J[0], J[3], J[4], J[3], J[1], J[5], J[4], J[5], J[2];
  const Vector3d c = X_NB.R * b.massCenter + X_NB.p;
  TreeInertia out;
  out.m = b.mass;
  out.h = b.mass * c;
  // Parallel axis theorem: I_o = I_c + m (|c|^2 1 - c c^T).
  out.I = X_NB.R * aboutCom * X_NB.R.transpose() +
          b.mass * (c.squaredNorm() * Matrix3d::Identity() - c * c.transpose());
  return out;
}

/// Adds the inertia `Y` (in a child frame C) expressed in the parent frame P, given X_PC: the
/// spatial transform X* Y X^-1 written out with h = m c, so zero mass needs no division.
void addTransformedInertia(const TreePose& X, const TreeInertia& Y, TreeInertia& out) {
  const Vector3d Rh = X.R * Y.h;
  const Vector3d& p = X.p;
  out.m += Y.m;
  out.h += Rh + Y.m * p;
  out.I.noalias() += X.R * Y.I * X.R.transpose();
  out.I -= Rh * p.transpose() + p * Rh.transpose();
  out.I.diagonal().array() += 2 * Rh.dot(p) + Y.m * p.squaredNorm();
  out.I -= Y.m * (p * p.transpose());
}

void addInertia(const TreeInertia& Y, TreeInertia& out) {
  out.m += Y.m;
  out.h += Y.h;
  out.I += Y.I;
}

/// A motion vector given in the parent frame, expressed in the child frame (X = X_PC).
inline void motionToChild(const TreePose& X, const Vector6d& m, Vector6d& out) {
  const Vector3d w = m.head<3>();
  out.head<3>().noalias() = X.R.transpose() * w;
  out.tail<3>().noalias() = X.R.transpose() * (m.tail<3>() - X.p.cross(w));
}

/// Adds a force vector given in the child frame, expressed in the parent frame (X = X_PC).
inline void addForceToParent(const TreePose& X, const Vector6d& f, Vector6d& out) {
  const Vector3d lin = X.R * f.tail<3>();
  out.head<3>() += X.R * f.head<3>() + X.p.cross(lin);
  out.tail<3>() += lin;
}

/// Spatial inertia times a motion vector: the momentum [I w + h x v; m v - h x w].
inline void inertiaTimes(const TreeInertia& Y, const Vector6d& m, Vector6d& out) {
  const Vector3d w = m.head<3>(), v = m.tail<3>();
  out.head<3>().noalias() = Y.I * w;
  out.head<3>() += Y.h.cross(v);
  out.tail<3>() = Y.m * v - Y.h.cross(w);
}

/// The spatial unit vector e_axis (TreeNode::axis): a node's joint motion S.
inline Vector6d axisUnit(int axis) {
  Vector6d e = Vector6d::Zero();
  e[axis] = 1;
  return e;
}

/// m x n for motions: [w x nw; w x nv + v x nw].
inline Vector6d motionCross(const Vector6d& m, const Vector6d& n) {
  Vector6d out;
  out.head<3>() = m.head<3>().cross(n.head<3>());
  out.tail<3>() = m.head<3>().cross(n.tail<3>()) + m.tail<3>().cross(n.head<3>());
  return out;
}

/// m x* f for a motion m and a force f: [w x n + v x f; w x f].
inline Vector6d forceCross(const Vector6d& m, const Vector6d& f) {
  Vector6d out;
  out.head<3>() = m.head<3>().cross(f.head<3>()) + m.tail<3>().cross(f.tail<3>());
  out.tail<3>() = m.head<3>().cross(f.tail<3>());
  return out;
}

}  // namespace

void nodePlacement(const TreeNode& node, double q, TreePose& X) {
  const Matrix3d& R0 = node.placement.R;
  const Vector3d& p0 = node.placement.p;
  if (node.axis < 3) {
    // R0 Rot_i(q): column i is kept, columns j and k (the next two, cyclically) turn in their
    // plane: Rot_i(q) e_j = c e_j + s e_k, Rot_i(q) e_k = c e_k - s e_j.
    const int i = node.axis, j = (i + 1) % 3, k = (i + 2) % 3;
    const double c = std::cos(q), s = std::sin(q);
    X.R.col(i) = R0.col(i);
    X.R.col(j) = c * R0.col(j) + s * R0.col(k);
    X.R.col(k) = c * R0.col(k) - s * R0.col(j);
    X.p = p0;
  } else {
    X.R = R0;
    X.p = p0 + q * R0.col(node.axis - 3);
  }
}

namespace {

/// Where each body sits while the tree is built: the node it moves with (-1 = ground) and its
/// placement in that node's frame.
struct BodyPlacement {
  int node = -1;
  TreePose inNode;
};

/// The placement of a frame owner (a body index, -1 for ground).
BodyPlacement placementOf(const std::vector<BodyPlacement>& bodies, int body) {
  return body < 0 ? BodyPlacement{} : bodies[body];
}

/// Adds a joint's chain of one-dof nodes (its axes, the first placed at the parent joint frame F,
/// the rest at the previous node's origin) and places its child body; a weld adds none and
/// merges the child into the node its parent moves with.
void addJoint(const JointDescription& joint, const OrderedJoint& o, std::vector<BodyPlacement>& bodies,
              RigidBodyTree& tree) {
  const BodyPlacement parent = placementOf(bodies, o.parentBody);
  const TreePose X_nodeF = compose(parent.inNode, poseOf(joint.parent));
  const TreePose X_MB = inverse(poseOf(joint.child));
  BodyPlacement& child = bodies[o.childBody];
  if (o.axes.empty()) {
    child.node = parent.node;
    child.inNode = compose(X_nodeF, X_MB);
    return;
  }
  int node = parent.node;
  for (size_t i = 0; i < o.axes.size(); ++i) {
    TreeNode n;
    n.parent = node;
    n.coordinate = o.axes[i].coordinate;
    n.axis = o.axes[i].axis;
    n.placement = i == 0 ? X_nodeF : TreePose{};
    tree.nodes.push_back(n);
    node = static_cast<int>(tree.nodes.size()) - 1;
  }
  child.node = node;
  child.inNode = X_MB;
}

}  // namespace

RigidBodyTree RigidBodyTree::build(const ModelDescription& d, const ModelTopology& topology) {
  RigidBodyTree tree;
  tree.gravity = d.gravity;
  tree.numCoordinates = topology.numCoordinates();
  std::vector<BodyPlacement> bodies(d.bodies.size());
  for (const OrderedJoint& o : topology.joints) addJoint(d.joints[o.joint], o, bodies, tree);
  for (size_t b = 0; b < d.bodies.size(); ++b)
    if (bodies[b].node >= 0) addInertia(inertiaIn(bodies[b].inNode, d.bodies[b]), tree.nodes[bodies[b].node].inertia);
  for (size_t k = 0; k < d.markers.size(); ++k) {
    const BodyPlacement owner = placementOf(bodies, topology.markerBody[k]);
    MarkerSite site;
    site.node = owner.node;
    site.station = owner.inNode.R * d.markers[k].info.location + owner.inNode.p;
    tree.markers.push_back(site);
  }
  return tree;
}

RigidBodyTreeData::RigidBodyTreeData(const RigidBodyTree& tree) {
  const size_t n = tree.nodes.size();
  placement.resize(n);
  R0.resize(n);
  v.resize(n);
  a.resize(n);
  f.resize(n);
  composite.resize(n);
  parentV.resize(n);
  parentA.resize(n);
  omega.resize(n);
  vBar.resize(n);
  aBar.resize(n);
}

void inverseDynamics(const RigidBodyTree& tree, RigidBodyTreeData& data, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                     const std::vector<MarkerForce>& forces, Eigen::VectorXd& tau) {
  const int nn = static_cast<int>(tree.nodes.size());
  const bool withForces = !forces.empty();
  // Gravity as a base acceleration of -g (the standard trick, Featherstone 2008, ch. 5): every
  // body then carries m g at its mass center without a separate gravity force.
  Vector6d a0;
  a0 << 0, 0, 0, -tree.gravity;
  const Vector6d v0 = Vector6d::Zero();
  Vector6d Iv;

  // Forward pass: velocities, accelerations and the forces that produce them.
  for (int i = 0; i < nn; ++i) {
    const TreeNode& node = tree.nodes[i];
    const int k = node.coordinate;
    TreePose& X = data.placement[i];
    nodePlacement(node, q[k], X);
    const bool root = node.parent < 0;
    Vector6d& v = data.v[i];
    Vector6d& a = data.a[i];
    motionToChild(X, root ? v0 : data.v[node.parent], v);
    motionToChild(X, root ? a0 : data.a[node.parent], a);
    v[node.axis] += qd[k];
    a[node.axis] += qdd[k];
    // + v x (S qd), S the constant unit vector e_axis (so there is no S-dot term).
    a += motionCross(v, qd[k] * axisUnit(node.axis));
    // f = I a + v x* (I v).
    Vector6d& f = data.f[i];
    inertiaTimes(node.inertia, a, f);
    inertiaTimes(node.inertia, v, Iv);
    f += forceCross(v, Iv);
    if (withForces) data.R0[i].noalias() = root ? X.R : Matrix3d(data.R0[node.parent] * X.R);
  }
  // External forces: a ground-frame force F at a station s of a node acts as [s x F_i; F_i]
  // (F_i = F in the node's frame) and is subtracted (tau = ... - J^T F).
  for (const MarkerForce& force : forces) {
    const RigidBodyTree::MarkerSite& site = tree.markers[force.marker];
    if (site.node < 0) continue;  // on ground: moves nothing
    const Vector3d F = data.R0[site.node].transpose() * force.force;
    data.f[site.node].head<3>() -= site.station.cross(F);
    data.f[site.node].tail<3>() -= F;
  }
  // Backward pass: each joint takes its share, the rest goes to the parent.
  tau.resize(tree.numCoordinates);
  for (int i = nn - 1; i >= 0; --i) {
    const TreeNode& node = tree.nodes[i];
    tau[node.coordinate] = data.f[i][node.axis];
    if (node.parent >= 0) addForceToParent(data.placement[i], data.f[i], data.f[node.parent]);
  }
}

namespace {

/// The reverse sweeps of inverseDynamicsGradient, for `data` holding inverseDynamics at the
/// same (q, qd, qdd, forces): they read its placements, v, a, f and R0 and change none of them,
/// so several weights mu can follow one inverse dynamics (inverseDynamicsJacobian).
void inverseDynamicsAdjoint(const RigidBodyTree& tree, RigidBodyTreeData& data, const Eigen::VectorXd& qd,
                            const std::vector<MarkerForce>& forces, const Eigen::VectorXd& mu,
                            Eigen::VectorXd& gq, Eigen::VectorXd& gqd, Eigen::VectorXd& gqdd,
                            std::vector<Eigen::Vector3d>& gF) {
  const int nn = static_cast<int>(tree.nodes.size());
  const int n = tree.numCoordinates;
  gq.setZero(n);
  gqd.setZero(n);
  gqdd.setZero(n);
  Vector6d a0;
  a0 << 0, 0, 0, -tree.gravity;
  Vector6d Iv, Iw;
  // Forward: omega (the adjoint of the backward pass), the backward pass's share of d phi/dq
  // (d(X_i^T f)/dq_i paired with omega_parent: -(e_axis x omega_i) . f_i), and the local
  // adjoints of f_i = I a_i + v_i x* (I v_i): aBar = I omega, vBar = I (omega x v) - omega x* (I v).
  for (int i = 0; i < nn; ++i) {
    const TreeNode& node = tree.nodes[i];
    const int k = node.coordinate;
    const TreePose& X = data.placement[i];
    const bool root = node.parent < 0;
    Vector6d& w = data.omega[i];
    if (root) {
      w.setZero();
      data.parentV[i].setZero();
      motionToChild(X, a0, data.parentA[i]);
    } else {
      motionToChild(X, data.omega[node.parent], w);
      motionToChild(X, data.v[node.parent], data.parentV[i]);
      motionToChild(X, data.a[node.parent], data.parentA[i]);
    }
    w[node.axis] += mu[k];
    gq[k] -= motionCross(axisUnit(node.axis), w).dot(data.f[i]);
    inertiaTimes(node.inertia, w, data.aBar[i]);
    inertiaTimes(node.inertia, data.v[i], Iv);
    inertiaTimes(node.inertia, motionCross(w, data.v[i]), Iw);
    data.vBar[i] = Iw - forceCross(w, Iv);
  }
  // Backward: the adjoints of a_i = X_i a_p + S qdd + v_i x (S qd) and v_i = X_i v_p + S qd,
  // each node's complete before it passes them to its parent (children have larger indices).
  for (int i = nn - 1; i >= 0; --i) {
    const TreeNode& node = tree.nodes[i];
    const int k = node.coordinate;
    const TreePose& X = data.placement[i];
    const Vector6d& aBar = data.aBar[i];
    Vector6d& vBar = data.vBar[i];
    const Vector6d S = axisUnit(node.axis);
    gqdd[k] += aBar[node.axis];
    gqd[k] += motionCross(data.v[i], S).dot(aBar);
    vBar += forceCross(qd[k] * S, aBar);
    gq[k] -= aBar.dot(motionCross(S, data.parentA[i]));
    gqd[k] += vBar[node.axis];
    gq[k] -= vBar.dot(motionCross(S, data.parentV[i]));
    if (node.parent >= 0) {
      addForceToParent(X, aBar, data.aBar[node.parent]);
      addForceToParent(X, vBar, data.vBar[node.parent]);
    }
  }
  // Marker forces: phi has -F . u, u = R0_j (w x s + v) the station's virtual velocity in
  // ground (omega_j = [w; v]), so gF = -u; F's direction in node j's frame turns with every
  // rotating ancestor i of j, which adds -(R0_i e_axis) . (F x gF) to d phi / dq_i.
  gF.resize(forces.size());
  for (size_t m = 0; m < forces.size(); ++m) {
    const RigidBodyTree::MarkerSite& site = tree.markers[forces[m].marker];
    gF[m].setZero();
    if (site.node < 0) continue;
    const Vector6d& w = data.omega[site.node];
    gF[m] = -(data.R0[site.node] * (w.head<3>().cross(site.station) + w.tail<3>()));
    const Vector3d Fxg = forces[m].force.cross(gF[m]);
    for (int i = site.node; i >= 0; i = tree.nodes[i].parent) {
      const TreeNode& node = tree.nodes[i];
      if (node.axis < 3) gq[node.coordinate] -= data.R0[i].col(node.axis).dot(Fxg);
    }
  }
}

}  // namespace

void inverseDynamicsGradient(const RigidBodyTree& tree, RigidBodyTreeData& data, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                             const std::vector<MarkerForce>& forces, const Eigen::VectorXd& mu,
                             Eigen::VectorXd& gq, Eigen::VectorXd& gqd, Eigen::VectorXd& gqdd,
                             std::vector<Eigen::Vector3d>& gF) {
  // Recursive Newton-Euler first: placements, v, a, R0 and, after its backward pass, data.f[i]
  // is the total force node i transmits (its own plus its subtree's).
  inverseDynamics(tree, data, q, qd, qdd, forces, data.tauScratch);
  inverseDynamicsAdjoint(tree, data, qd, forces, mu, gq, gqd, gqdd, gF);
}

void inverseDynamicsVelocityCurvature(const RigidBodyTree& tree, RigidBodyTreeData& data, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& mu, Eigen::MatrixXd& K2) {
  const int nn = static_cast<int>(tree.nodes.size());
  const int n = tree.numCoordinates;
  K2.resize(n, n);
  for (int i = 0; i < nn; ++i) nodePlacement(tree.nodes[i], q[tree.nodes[i].coordinate], data.placement[i]);
  const Vector6d v0 = Vector6d::Zero();
  Vector6d Iv, Iw;
  Eigen::VectorXd& unit = data.unitScratch;
  Eigen::VectorXd& gqd = data.gqd;
  unit.setZero(n);
  for (int c = 0; c < n; ++c) {
    unit[c] = 1;
    gqd.setZero(n);
    // Forward, as in inverseDynamics (v) and in inverseDynamicsAdjoint (omega, aBar, vBar).
    for (int i = 0; i < nn; ++i) {
      const TreeNode& node = tree.nodes[i];
      const int k = node.coordinate;
      const TreePose& X = data.placement[i];
      const bool root = node.parent < 0;
      Vector6d& v = data.v[i];
      motionToChild(X, root ? v0 : data.v[node.parent], v);
      v[node.axis] += unit[k];
      Vector6d& w = data.omega[i];
      if (root)
        w.setZero();
      else
        motionToChild(X, data.omega[node.parent], w);
      w[node.axis] += mu[k];
      inertiaTimes(node.inertia, w, data.aBar[i]);
      inertiaTimes(node.inertia, v, Iv);
      inertiaTimes(node.inertia, motionCross(w, v), Iw);
      data.vBar[i] = Iw - forceCross(w, Iv);
    }
    // Backward: inverseDynamicsAdjoint's gqd terms and the adjoints passed to the parents.
    for (int i = nn - 1; i >= 0; --i) {
      const TreeNode& node = tree.nodes[i];
      const int k = node.coordinate;
      const Vector6d& aBar = data.aBar[i];
      Vector6d& vBar = data.vBar[i];
      const Vector6d S = axisUnit(node.axis);
      gqd[k] += motionCross(data.v[i], S).dot(aBar);
      vBar += forceCross(unit[k] * S, aBar);
      gqd[k] += vBar[node.axis];
      if (node.parent >= 0) {
        addForceToParent(data.placement[i], aBar, data.aBar[node.parent]);
        addForceToParent(data.placement[i], vBar, data.vBar[node.parent]);
      }
    }
    unit[c] = 0;
    K2.col(c) = gqd;
  }
}

void inverseDynamicsJacobian(const RigidBodyTree& tree, RigidBodyTreeData& data, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                             const std::vector<MarkerForce>& forces, Eigen::VectorXd& tau,
                             Eigen::MatrixXd& dq, Eigen::MatrixXd& dqd, Eigen::MatrixXd& M,
                             std::vector<Eigen::Matrix<double, Eigen::Dynamic, 3>>& dF) {
  inverseDynamics(tree, data, q, qd, qdd, forces, tau);
  const int n = tree.numCoordinates;
  dq.resize(n, n);
  dqd.resize(n, n);
  M.resize(n, n);
  dF.resize(forces.size());
  for (auto& d : dF) d.resize(n, 3);
  Eigen::VectorXd& unit = data.unitScratch;
  unit.setZero(n);
  for (int i = 0; i < n; ++i) {
    unit[i] = 1;
    inverseDynamicsAdjoint(tree, data, qd, forces, unit, data.gq, data.gqd, data.gqdd, data.gF);
    unit[i] = 0;
    dq.row(i) = data.gq.transpose();
    dqd.row(i) = data.gqd.transpose();
    M.row(i) = data.gqdd.transpose();
    for (size_t f = 0; f < forces.size(); ++f) dF[f].row(i) = data.gF[f].transpose();
  }
}

void massMatrix(const RigidBodyTree& tree, RigidBodyTreeData& data, const Eigen::VectorXd& q,
                Eigen::MatrixXd& M) {
  const int nn = static_cast<int>(tree.nodes.size());
  M.resize(tree.numCoordinates, tree.numCoordinates);
  M.setZero();
  for (int i = 0; i < nn; ++i) {
    nodePlacement(tree.nodes[i], q[tree.nodes[i].coordinate], data.placement[i]);
    data.composite[i] = tree.nodes[i].inertia;
  }
  for (int i = nn - 1; i >= 0; --i) {
    const TreeNode& node = tree.nodes[i];
    const TreeInertia& Yc = data.composite[i];  // complete: every descendant has a larger index
    if (node.parent >= 0) addTransformedInertia(data.placement[i], Yc, data.composite[node.parent]);
    // F = Ic S, S = e_axis: the momentum of the composite body moving with unit speed.
    Vector6d F, S;
    S.setZero();
    S[node.axis] = 1;
    inertiaTimes(Yc, S, F);
    const int ki = node.coordinate;
    M(ki, ki) = F[node.axis];
    // Carry F up to each ancestor j: M(i, j) = S_j^T F.
    for (int j = i; tree.nodes[j].parent >= 0;) {
      Vector6d up = Vector6d::Zero();
      addForceToParent(data.placement[j], F, up);
      F = up;
      j = tree.nodes[j].parent;
      const int kj = tree.nodes[j].coordinate;
      M(ki, kj) = M(kj, ki) = F[tree.nodes[j].axis];
    }
  }
}

}  // namespace spacetime
