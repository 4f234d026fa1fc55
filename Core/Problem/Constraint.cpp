#include "Core/Problem/Constraint.h"

#include "Core/Problem/PointDifferences.h"

namespace spacetime {

void Constraint::jacobian(const PointState& point, PointJacobian& jacobian) const {
  PointSparsity mask;
  sparsity(static_cast<int>(point.q.size()), mask);
  centralDifferences(
      point, numRows(), [this](const PointState& p, Eigen::Ref<Eigen::VectorXd> v) { evaluate(p, v); },
      &mask, jacobian);
}

void Constraint::hessian(const PointState& point, const Eigen::VectorXd& multipliers,
                         Eigen::MatrixXd& hessian) const {
  hessianByDifferences(
      point,
      [this, &multipliers](const PointState& p, PointJacobian& g) {
        PointJacobian J;
        jacobian(p, J);
        g.q = multipliers.transpose() * J.q;
        g.qd = multipliers.transpose() * J.qd;
        g.qdd = multipliers.transpose() * J.qdd;
        g.tau = multipliers.transpose() * J.tau;
      },
      hessian);
}

void Constraint::sparsity(int numCoordinates, PointSparsity& sparsity) const {
  sparsity.fill(numRows(), numCoordinates, true, true, true, true);
}

}  // namespace spacetime
