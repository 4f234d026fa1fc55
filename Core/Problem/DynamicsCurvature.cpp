#include "Core/Problem/DynamicsCurvature.h"

#include <algorithm>
#include <cmath>

namespace spacetime {

void dynamicsCurvature(const Model& model, const EvaluationPoint& p, const PointValues& v, PointHessian& w,
                       ModelData& data) {
  // phi(z) = mu^T tau(q, q', q'', F). Its gradient is analytic (reverse mode on the tree). One
  // forward difference of that gradient per entry of q gives the q rows: the q-q, q-q', q-q''
  // blocks and the q-F cross terms (none for a floating base's translations, on which tau does
  // not depend: Model::isBaseTranslation). Why forward, with a step of sqrt(eps) relative: it
  // costs one gradient per entry instead of central differences' two, and its error is far below
  // what Newton's steps notice (Tests/Benchmarks/RESULTS.md). The rest follows from the
  // structure of tau = M(q) q'' + c(q, q') + g(q) - J(q)^T F, with c homogeneous quadratic in q'
  // (the velocity products of recursive Newton-Euler): phi = q'^T K(q) q' + (terms without q'),
  // so d phi / d q' = 2 K q' at any q'', F, and the q'-q' block, 2 K, has the gradient's q' part
  // at q' = e_i as its column i, exactly (Model::inverseDynamicsVelocityCurvature: the velocity
  // part of n gradients, where differences would take 2n whole ones). phi is linear in q'' and
  // in F: the (q'', q'') and (q'', q') blocks are zero, and q' does not meet F.
  const int n = model.numCoordinates();
  const int nc = static_cast<int>(p.cols.size());
  const Eigen::VectorXd& mu = w.mu;
  Eigen::MatrixXd& H = w.curvature;
  Eigen::MatrixXd& C = w.cross;
  H.setZero(3 * n, 3 * n);
  C.setZero(p.forces.empty() ? 0 : n, p.forces.empty() ? 0 : nc);
  Eigen::VectorXd& wq = w.wq;
  wq = v.q;
  Eigen::VectorXd* gq = w.gq;
  Eigen::VectorXd* gqd = w.gqd;
  Eigen::VectorXd* gqdd = w.gqdd;
  std::vector<Eigen::Vector3d>* gF = w.gF;
  // The gradient at the point itself, then one forward difference per entry of q (divided by
  // the step as represented in floating point).
  model.inverseDynamicsGradient(data, wq, v.qd, v.qdd, v.forces, mu, gq[1], gqd[1], gqdd[1], gF[1]);
  for (int i = 0; i < n; ++i) {
    if (model.isBaseTranslation(i)) continue;  // tau does not depend on it: its rows are zero
    const double z = wq[i];
    const double h = 1.5e-8 * std::max(1.0, std::abs(z));
    wq[i] = z + h;
    const double step = wq[i] - z;  // the step as represented
    model.inverseDynamicsGradient(data, wq, v.qd, v.qdd, v.forces, mu, gq[0], gqd[0], gqdd[0], gF[0]);
    wq[i] = z;
    H.block(i, 0, 1, n) = ((gq[0] - gq[1]) / step).transpose();
    H.block(i, n, 1, n) = ((gqd[0] - gqd[1]) / step).transpose();
    H.block(i, 2 * n, 1, n) = ((gqdd[0] - gqdd[1]) / step).transpose();  // d(mu^T M)/dq_i
    for (size_t f = 0; f < p.forces.size(); ++f) C.row(i) += ((gF[0][f] - gF[1][f]) / step).transpose() * p.forces[f].map;
  }
  // The differenced q-q block is symmetric up to the differences' error, the q'-q' block up to
  // rounding: average them. The q'-q and q''-q blocks are the transposes of the q rows.
  model.inverseDynamicsVelocityCurvature(data, v.q, mu, w.velocityCurvature);
  const Eigen::MatrixXd& Kvv = w.velocityCurvature;
  H.block(n, n, n, n) = (Kvv + Kvv.transpose()) / 2;
  Eigen::MatrixXd& Hqq = w.Hqq;
  Hqq = H.topLeftCorner(n, n);
  H.topLeftCorner(n, n) = (Hqq + Hqq.transpose()) / 2;
  H.block(n, 0, n, n) = H.block(0, n, n, n).transpose();
  H.block(2 * n, 0, n, n) = H.block(0, 2 * n, n, n).transpose();
}

}  // namespace spacetime
