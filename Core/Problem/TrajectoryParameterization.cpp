#include "Core/Problem/TrajectoryParameterization.h"

namespace spacetime {

void TrajectoryParameterization::linearConstraints(SparseRows& A, Eigen::VectorXd& lower,
                                                   Eigen::VectorXd& upper) const {
  A.resize(0, numVariables());
  lower.resize(0);
  upper.resize(0);
}

std::string TrajectoryParameterization::linearConstraintName(int row) const {
  return typeName() + " linear constraint " + std::to_string(row);
}

std::string TrajectoryParameterization::variableName(int i) const {
  return typeName() + " variable " + std::to_string(i);
}

std::vector<double> TrajectoryParameterization::meshKnots() const {
  const int N = meshSize();
  std::vector<double> knots(N + 1);
  for (int i = 0; i <= N; ++i) knots[i] = static_cast<double>(i) / N;
  return knots;
}

}  // namespace spacetime
