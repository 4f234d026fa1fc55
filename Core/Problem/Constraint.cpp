#include "Core/Problem/Constraint.h"

#include "Core/Problem/PointDifferences.h"

#include <limits>

namespace spacetime {

void MultiPointConstraint::jacobian(const std::vector<PointState>& points,
                                    std::vector<PointJacobian>& jacobians) const {
  PointSparsity mask;
  sparsity(static_cast<int>(points.at(0).q.size()), mask);
  jacobians.resize(points.size());
  for (size_t k = 0; k < points.size(); ++k) {
    // Differences at point k with the others held: evaluate() over a copy whose k-th entry varies.
    centralDifferences(
        points[k], numRows(),
        [&](const PointState& varied, Eigen::Ref<Eigen::VectorXd> v) {
          std::vector<PointState> all;
          for (size_t j = 0; j < points.size(); ++j) all.push_back(j == k ? varied : points[j]);
          evaluate(all, v);
        },
        &mask, jacobians[k]);
  }
}

void SinglePointConstraint::jacobian(const PointState& point, PointJacobian& jacobian) const {
  PointSparsity mask;
  sparsity(static_cast<int>(point.q.size()), mask);
  centralDifferences(
      point, numRows(), [this](const PointState& p, Eigen::Ref<Eigen::VectorXd> v) { evaluate(p, v); },
      &mask, jacobian);
}

void SinglePointConstraint::hessian(const PointState& point, const Eigen::VectorXd& multipliers,
                         Eigen::MatrixXd& hessian) const {
  PointSparsity mask;
  sparsity(static_cast<int>(point.q.size()), mask);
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
      hessian, &mask);
}

void ForceVariables::ownVariableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower = Eigen::VectorXd::Constant(numOwnVariables(), -std::numeric_limits<double>::infinity());
  upper = Eigen::VectorXd::Constant(numOwnVariables(), std::numeric_limits<double>::infinity());
}

void ForceVariables::ownLinearConstraints(SparseRows& A, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  A.resize(0, numOwnVariables());
  lower.resize(0);
  upper.resize(0);
}

void Constraint::sparsity(int numCoordinates, PointSparsity& sparsity) const {
  sparsity.fill(numRows(), numCoordinates, true, true, true, true);
}

}  // namespace spacetime
