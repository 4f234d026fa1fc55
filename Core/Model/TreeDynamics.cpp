#include "Core/Model/TreeDynamics.h"

#include <cmath>
#include <map>
#include <string>

#include <Eigen/Geometry>

#include "Core/Common/Error.h"
#include "Core/Model/ModelDescription.h"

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

RigidBodyTree RigidBodyTree::build(const ModelDescription& d) {
  RigidBodyTree tree;
  tree.gravity = d.gravity;
  std::map<std::string, int> bodyIndex;
  for (size_t i = 0; i < d.bodies.size(); ++i) bodyIndex.emplace(d.bodies[i].name, static_cast<int>(i));
  auto indexOf = [&](const std::string& body) {
    if (body == kGroundName) return -1;
    const auto it = bodyIndex.find(body);
    if (it == bodyIndex.end()) throw Error("RigidBodyTree: unknown body '" + body + "'");
    return it->second;
  };

  // First coordinate of each joint: the file's joint order is the coordinate order.
  std::vector<int> firstCoordinate(d.joints.size());
  for (size_t j = 0; j < d.joints.size(); ++j) {
    firstCoordinate[j] = tree.numCoordinates;
    if (static_cast<int>(d.joints[j].coordinates.size()) != numCoordinatesOf(d.joints[j].type))
      throw Error("RigidBodyTree: joint '" + d.joints[j].name + "' has the wrong number of coordinates");
    tree.numCoordinates += numCoordinatesOf(d.joints[j].type);
  }

  // Per body: the node it moves with (-1 = ground) and its placement in that node's frame.
  std::vector<int> nodeOf(d.bodies.size(), -1);
  std::vector<TreePose> inNode(d.bodies.size());
  std::vector<bool> placed(d.bodies.size(), false);
  auto placeOfFrameOwner = [&](int body, int& node, TreePose& X) {
    if (body < 0) {
      node = -1;
      X = TreePose{};
    } else {
      node = nodeOf[body];
      X = inNode[body];
    }
  };
  auto addNode = [&](int parent, int coordinate, int axis, const TreePose& placement) {
    TreeNode n;
    n.parent = parent;
    n.coordinate = coordinate;
    n.axis = axis;
    n.placement = placement;
    tree.nodes.push_back(n);
    return static_cast<int>(tree.nodes.size()) - 1;
  };

  // Joints in topological order from ground (any file order), as Model::build does.
  std::vector<bool> built(d.joints.size(), false);
  size_t numBuilt = 0;
  for (bool progress = true; progress;) {
    progress = false;
    for (size_t j = 0; j < d.joints.size(); ++j) {
      const JointDescription& joint = d.joints[j];
      if (built[j]) continue;
      const int parentBody = indexOf(joint.parent.body);
      if (parentBody >= 0 && !placed[parentBody]) continue;
      const int child = indexOf(joint.child.body);
      if (child < 0) throw Error("RigidBodyTree: joint '" + joint.name + "' has ground as its child");
      if (placed[child])
        throw Error("RigidBodyTree: body '" + joint.child.body + "' is the child of two joints");
      int parentNode;
      TreePose X_nodeP;
      placeOfFrameOwner(parentBody, parentNode, X_nodeP);
      const TreePose X_nodeF = compose(X_nodeP, poseOf(joint.parent));  // parent joint frame F
      const TreePose X_MB = inverse(poseOf(joint.child));
      const int k = firstCoordinate[j];
      switch (joint.type) {
        case JointType::Pin:
          nodeOf[child] = addNode(parentNode, k, 2, X_nodeF);
          inNode[child] = X_MB;
          break;
        case JointType::Slider:
          nodeOf[child] = addNode(parentNode, k, 3, X_nodeF);
          inNode[child] = X_MB;
          break;
        case JointType::Planar: {
          // Simbody's X_FM = (Rz(rz), (tx, ty, 0) in F) = translate along F's x, then F's y,
          // then rotate about z.
          const int tx = addNode(parentNode, k + 1, 3, X_nodeF);
          const int ty = addNode(tx, k + 2, 4, TreePose{});
          nodeOf[child] = addNode(ty, k, 2, TreePose{});
          inNode[child] = X_MB;
          break;
        }
        case JointType::Ball: {
          // Simbody's Gimbal: R_FM = Rx(rx) Ry(ry) Rz(rz), each angle about the axis the
          // previous rotations left.
          const int rx = addNode(parentNode, k, 0, X_nodeF);
          const int ry = addNode(rx, k + 1, 1, TreePose{});
          nodeOf[child] = addNode(ry, k + 2, 2, TreePose{});
          inNode[child] = X_MB;
          break;
        }
        case JointType::Free: {
          // Simbody's Bushing: translate M's origin along F's axes (the coordinates 3 to 5),
          // then turn it as the Ball does (0 to 2).
          const int tx = addNode(parentNode, k + 3, 3, X_nodeF);
          const int ty = addNode(tx, k + 4, 4, TreePose{});
          const int tz = addNode(ty, k + 5, 5, TreePose{});
          const int rx = addNode(tz, k, 0, TreePose{});
          const int ry = addNode(rx, k + 1, 1, TreePose{});
          nodeOf[child] = addNode(ry, k + 2, 2, TreePose{});
          inNode[child] = X_MB;
          break;
        }
        case JointType::Weld:
          nodeOf[child] = parentNode;
          inNode[child] = compose(X_nodeF, X_MB);
          break;
      }
      placed[child] = true;
      built[j] = true;
      ++numBuilt;
      progress = true;
    }
  }
  if (numBuilt != d.joints.size())
    throw Error("RigidBodyTree: model '" + d.name + "' has joints not connected to ground");
  for (size_t b = 0; b < d.bodies.size(); ++b) {
    if (!placed[b]) throw Error("RigidBodyTree: body '" + d.bodies[b].name + "' is not the child of any joint");
    if (nodeOf[b] >= 0) addInertia(inertiaIn(inNode[b], d.bodies[b]), tree.nodes[nodeOf[b]].inertia);
  }
  for (const auto& marker : d.markers) {
    MarkerSite site;
    const int body = indexOf(marker.info.body);
    TreePose X;
    placeOfFrameOwner(body, site.node, X);
    site.station = X.R * marker.info.location + X.p;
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
