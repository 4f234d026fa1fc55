#include "Core/Problem/PointDifferences.h"

#include <cmath>

namespace spacetime {

void centralDifferences(const PointState& point, int rows,
                        const std::function<void(const PointState&, Eigen::Ref<Eigen::VectorXd>)>& f,
                        const PointSparsity* mask, PointJacobian& J) {
  const int n = static_cast<int>(point.q.size());
  J.resize(rows, n);
  Eigen::VectorXd q = point.q, qd = point.qd, qdd = point.qdd, tau = point.tau;
  Eigen::VectorXd plus(rows), minus(rows);
  const PointState perturbed{point.time, q, qd, qdd, tau, point.model, point.data};
  auto differentiate = [&](Eigen::VectorXd& input, Eigen::MatrixXd& block,
                           const PointSparsity::Mask* blockMask) {
    for (int i = 0; i < n; ++i) {
      if (blockMask && blockMask->size() && !blockMask->col(i).any()) continue;
      const double original = input[i];
      // Step ~ cube root of machine epsilon, the optimum for central differences.
      const double h = 6e-6 * std::max(1.0, std::abs(original));
      input[i] = original + h;
      f(perturbed, plus);
      input[i] = original - h;
      f(perturbed, minus);
      input[i] = original;
      block.col(i) = (plus - minus) / (2 * h);
    }
  };
  differentiate(q, J.q, mask ? &mask->q : nullptr);
  differentiate(qd, J.qd, mask ? &mask->qd : nullptr);
  differentiate(qdd, J.qdd, mask ? &mask->qdd : nullptr);
  if (tau.size() == n) differentiate(tau, J.tau, mask ? &mask->tau : nullptr);
}

void hessianByDifferences(const PointState& point,
                          const std::function<void(const PointState&, PointJacobian&)>& gradient,
                          Eigen::MatrixXd& H, const PointSparsity* mask) {
  const int n = static_cast<int>(point.q.size());
  H.setZero(4 * n, 4 * n);
  Eigen::VectorXd in[4] = {point.q, point.qd, point.qdd, point.tau};
  if (in[3].size() != n) in[3].setZero(n);
  const PointState perturbed{point.time, in[0], in[1], in[2], in[3], point.model, point.data};
  PointJacobian plus, minus;
  auto stacked = [n](const PointJacobian& g) {
    Eigen::VectorXd v(4 * n);
    v << g.q.row(0).transpose(), g.qd.row(0).transpose(), g.qdd.row(0).transpose(), g.tau.row(0).transpose();
    return v;
  };
  const PointSparsity::Mask* masks[4] = {mask ? &mask->q : nullptr, mask ? &mask->qd : nullptr,
                                          mask ? &mask->qdd : nullptr, mask ? &mask->tau : nullptr};
  for (int b = 0; b < 4; ++b) {
    for (int i = 0; i < n; ++i) {
      if (masks[b] && masks[b]->size() && !masks[b]->col(i).any()) continue;
      const double original = in[b][i];
      const double h = 6e-6 * std::max(1.0, std::abs(original));
      in[b][i] = original + h;
      gradient(perturbed, plus);
      in[b][i] = original - h;
      gradient(perturbed, minus);
      in[b][i] = original;
      H.col(b * n + i) = (stacked(plus) - stacked(minus)) / (2 * h);
    }
  }
  H = 0.5 * (H + H.transpose()).eval();
}

}  // namespace spacetime
