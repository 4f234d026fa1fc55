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

}  // namespace spacetime
