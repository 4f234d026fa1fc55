#include "Core/Model/TreeKinematics.h"

#include <algorithm>

#include <Eigen/Geometry>

namespace spacetime {

using Eigen::Matrix3d;
using Eigen::Vector3d;

TreeKinematicsData::TreeKinematicsData(const RigidBodyTree& tree) {
  const size_t n = tree.nodes.size();
  chain.reserve(n);
  R.resize(n);
  p.resize(n);
  axis.resize(n);
  w.resize(n);
  v.resize(n);
  alpha.resize(n);
  a.resize(n);
  column.resize(n);
}

namespace {

/// Fills data.chain with the ancestors of `node` (itself included), root first.
void collectChain(const RigidBodyTree& tree, TreeKinematicsData& data, int node) {
  data.chain.clear();
  for (int i = node; i >= 0; i = tree.nodes[i].parent) data.chain.push_back(i);
  std::reverse(data.chain.begin(), data.chain.end());
}

/// Ground pose and motion axis of every node on the chain at q.
void placeChain(const RigidBodyTree& tree, TreeKinematicsData& data, const Eigen::VectorXd& q) {
  for (int i : data.chain) {
    const TreeNode& node = tree.nodes[i];
    const bool root = node.parent < 0;
    const Matrix3d Rp = root ? Matrix3d::Identity() : data.R[node.parent];
    const Vector3d pp = root ? Vector3d::Zero() : data.p[node.parent];
    const double qi = q[node.coordinate];
    const Matrix3d& R0 = node.placement.R;
    if (node.axis < 3) {  // rotation about the node's own axis through its origin
      data.R[i].noalias() = Rp * R0 * Eigen::AngleAxisd(qi, Vector3d::Unit(node.axis)).toRotationMatrix();
      data.p[i] = pp + Rp * node.placement.p;
      data.axis[i] = data.R[i].col(node.axis);
    } else {  // translation along the node's axis (fixed in its parent)
      data.R[i].noalias() = Rp * R0;
      data.axis[i] = data.R[i].col(node.axis - 3);
      data.p[i] = pp + Rp * (node.placement.p + qi * R0.col(node.axis - 3));
    }
  }
}

}  // namespace

Vector3d markerPosition(const RigidBodyTree& tree, TreeKinematicsData& data, const Eigen::VectorXd& q,
                        int marker) {
  const RigidBodyTree::MarkerSite& site = tree.markers[marker];
  if (site.node < 0) return site.station;
  collectChain(tree, data, site.node);
  placeChain(tree, data, q);
  return data.p[site.node] + data.R[site.node] * site.station;
}

void markerKinematics(const RigidBodyTree& tree, TreeKinematicsData& data, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, int marker, MarkerKinematics& out) {
  const RigidBodyTree::MarkerSite& site = tree.markers[marker];
  if (site.node < 0) {
    out.position = site.station;
    out.velocity.setZero();
    out.acceleration.setZero();
    return;
  }
  collectChain(tree, data, site.node);
  placeChain(tree, data, q);
  for (int i : data.chain) {
    const TreeNode& node = tree.nodes[i];
    const bool root = node.parent < 0;
    const Vector3d zero = Vector3d::Zero();
    const Vector3d& wp = root ? zero : data.w[node.parent];
    const Vector3d& vp = root ? zero : data.v[node.parent];
    const Vector3d& alphap = root ? zero : data.alpha[node.parent];
    const Vector3d& ap = root ? zero : data.a[node.parent];
    const Vector3d r = data.p[i] - (root ? zero : data.p[node.parent]);
    const Vector3d& e = data.axis[i];  // fixed in the parent: de/dt = wp x e
    const double u = qd[node.coordinate], udot = qdd[node.coordinate];
    data.v[i] = vp + wp.cross(r);
    data.a[i] = ap + alphap.cross(r) + wp.cross(wp.cross(r));
    if (node.axis < 3) {
      data.w[i] = wp + u * e;
      data.alpha[i] = alphap + udot * e + u * wp.cross(e);
    } else {
      data.w[i] = wp;
      data.alpha[i] = alphap;
      data.v[i] += u * e;
      data.a[i] += udot * e + 2 * u * wp.cross(e);  // Coriolis: e turns with the parent
    }
  }
  const int k = site.node;
  const Vector3d rm = data.R[k] * site.station;
  out.position = data.p[k] + rm;
  out.velocity = data.v[k] + data.w[k].cross(rm);
  out.acceleration = data.a[k] + data.alpha[k].cross(rm) + data.w[k].cross(data.w[k].cross(rm));
}

namespace {

/// Places the marker's chain at q and fills data.column[i], node i's Jacobian column (e x (p - o)
/// for a rotation, e for a translation). False for a marker on ground (no chain).
bool chainColumns(const RigidBodyTree& tree, TreeKinematicsData& data, const Eigen::VectorXd& q, int marker) {
  const RigidBodyTree::MarkerSite& site = tree.markers[marker];
  if (site.node < 0) return false;
  collectChain(tree, data, site.node);
  placeChain(tree, data, q);
  const Vector3d pm = data.p[site.node] + data.R[site.node] * site.station;
  for (int i : data.chain)
    data.column[i] = tree.nodes[i].axis < 3 ? Vector3d(data.axis[i].cross(pm - data.p[i])) : data.axis[i];
  return true;
}

}  // namespace

void markerJacobian(const RigidBodyTree& tree, TreeKinematicsData& data, const Eigen::VectorXd& q, int marker,
                    Eigen::MatrixXd& J) {
  J.setZero(3, tree.numCoordinates);
  if (!chainColumns(tree, data, q, marker)) return;
  for (int i : data.chain) J.col(tree.nodes[i].coordinate) += data.column[i];
}

void markerPositionHessian(const RigidBodyTree& tree, TreeKinematicsData& data, const Eigen::VectorXd& q,
                           int marker, const Vector3d& w, Eigen::MatrixXd& H) {
  H.setZero(tree.numCoordinates, tree.numCoordinates);
  if (!chainColumns(tree, data, q, marker)) return;
  const int len = static_cast<int>(data.chain.size());
  for (int ia = 0; ia < len; ++ia) {
    const int a = data.chain[ia];
    if (tree.nodes[a].axis >= 3) continue;  // a translation turns no column
    const Vector3d& ea = data.axis[a];
    const int ca = tree.nodes[a].coordinate;
    for (int ib = ia; ib < len; ++ib) {
      const int b = data.chain[ib];
      const int cb = tree.nodes[b].coordinate;
      const double h = w.dot(ea.cross(data.column[b]));
      H(ca, cb) += h;
      if (ib != ia) H(cb, ca) += h;
    }
  }
}

}  // namespace spacetime
