#include "Core/Constraints/UnactuatedDynamics.h"

#include "Core/Model/Model.h"

namespace spacetime {

void UnactuatedDynamics::initialize(const ProblemInfo& info) {
  indices_.clear();
  names_.clear();
  const auto& coordinates = info.model.coordinates();
  for (int i = 0; i < info.model.numCoordinates(); ++i)
    if (!coordinates[i].actuated) {
      indices_.push_back(i);
      names_.push_back(coordinates[i].name);
    }
}

void UnactuatedDynamics::bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower.setZero(numRows());
  upper.setZero(numRows());
}

void UnactuatedDynamics::evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const {
  for (int r = 0; r < numRows(); ++r) values[r] = point.tau[indices_[r]];
}

void UnactuatedDynamics::jacobian(const PointState& point, PointJacobian& J) const {
  J.resize(numRows(), static_cast<int>(point.q.size()));
  for (int r = 0; r < numRows(); ++r) J.tau(r, indices_[r]) = 1;
}

void UnactuatedDynamics::hessian(const PointState& point, const Eigen::VectorXd&, Eigen::MatrixXd& H) const {
  const int n = static_cast<int>(point.q.size());
  H.setZero(4 * n, 4 * n);
}

void UnactuatedDynamics::sparsity(int n, PointSparsity& s) const {
  s.fill(numRows(), n, false, false, false, false);
  for (int r = 0; r < numRows(); ++r) s.tau(r, indices_[r]) = true;
}

std::string UnactuatedDynamics::rowName(int row) const { return names_.at(row) + " generalized force"; }

}  // namespace spacetime
