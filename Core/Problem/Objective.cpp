#include "Core/Problem/Objective.h"

#include "Core/Problem/PointDifferences.h"

namespace spacetime {

void Objective::integrandGradient(const PointState& point, PointJacobian& gradient) const {
  centralDifferences(
      point, 1, [this](const PointState& p, Eigen::Ref<Eigen::VectorXd> v) { v[0] = integrand(p); },
      nullptr, gradient);
}

void Objective::integrandHessian(const PointState& point, Eigen::MatrixXd& hessian) const {
  hessianByDifferences(
      point, [this](const PointState& p, PointJacobian& g) { integrandGradient(p, g); }, hessian);
}

void Objective::pairGradient(const PointState& a, const PointState& b, double dt, PointJacobian& gradientA,
                             PointJacobian& gradientB, double& gradientDt) const {
  centralDifferences(
      a, 1, [&](const PointState& p, Eigen::Ref<Eigen::VectorXd> v) { v[0] = pairCost(p, b, dt); }, nullptr,
      gradientA);
  centralDifferences(
      b, 1, [&](const PointState& p, Eigen::Ref<Eigen::VectorXd> v) { v[0] = pairCost(a, p, dt); }, nullptr,
      gradientB);
  const double h = 6e-6 * std::max(1e-3, dt);
  gradientDt = (pairCost(a, b, dt + h) - pairCost(a, b, dt - h)) / (2 * h);
}

void Objective::pairHessian(const PointState& a, const PointState& b, double dt, Eigen::MatrixXd& hessian) const {
  const int n = static_cast<int>(a.q.size());
  hessian.setZero(8 * n, 8 * n);
  // Rows and columns of each point's block: differences of the gradient w.r.t. that point.
  auto stacked = [n](const PointJacobian& g) {
    Eigen::VectorXd v(4 * n);
    v << g.q.row(0).transpose(), g.qd.row(0).transpose(), g.qdd.row(0).transpose(), g.tau.row(0).transpose();
    return v;
  };
  for (int side = 0; side < 2; ++side) {
    Eigen::MatrixXd columns;
    hessianByDifferences(
        side == 0 ? a : b,
        [&](const PointState& p, PointJacobian& g) {
          PointJacobian ga, gb;
          double gdt;
          pairGradient(side == 0 ? p : a, side == 0 ? b : p, dt, ga, gb, gdt);
          g = side == 0 ? ga : gb;
        },
        columns);
    hessian.block(4 * n * side, 4 * n * side, 4 * n, 4 * n) = columns;
  }
  // The cross block: differences of a's gradient w.r.t. b's inputs.
  Eigen::VectorXd in[4] = {b.q, b.qd, b.qdd, b.tau};
  if (in[3].size() != n) in[3].setZero(n);
  const PointState varied{b.time, in[0], in[1], in[2], in[3], b.model, b.data};
  PointJacobian plusA, minusA, gb;
  double gdt;
  for (int blk = 0; blk < 4; ++blk)
    for (int i = 0; i < n; ++i) {
      const double original = in[blk][i];
      const double h = 6e-6 * std::max(1.0, std::abs(original));
      in[blk][i] = original + h;
      pairGradient(a, varied, dt, plusA, gb, gdt);
      in[blk][i] = original - h;
      pairGradient(a, varied, dt, minusA, gb, gdt);
      in[blk][i] = original;
      const Eigen::VectorXd column = (stacked(plusA) - stacked(minusA)) / (2 * h);
      hessian.block(0, 4 * n + blk * n + i, 4 * n, 1) = column;
      hessian.block(4 * n + blk * n + i, 0, 1, 4 * n) = column.transpose();
    }
}

}  // namespace spacetime
