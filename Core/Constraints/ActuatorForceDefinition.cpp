#include "Core/Constraints/ActuatorForceDefinition.h"

#include "Core/Common/Error.h"
#include "Core/Model/Model.h"

namespace spacetime {

ActuatorForceDefinition::ActuatorForceDefinition(std::vector<int> coordinates) : coordinates_(std::move(coordinates)) {
  setName("actuator_force_definition");
}

void ActuatorForceDefinition::initialize(const ProblemInfo& info) {
  names_.clear();
  for (int i : coordinates_) names_.push_back(info.model.coordinates().at(i).name);
}

void ActuatorForceDefinition::bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower.setZero(numRows());
  upper.setZero(numRows());
}

void ActuatorForceDefinition::evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const {
  if (!point.inverseDynamics) throw Error("ActuatorForceDefinition evaluated at a point without force variables");
  for (int r = 0; r < numRows(); ++r) {
    const int i = coordinates_[r];
    values[r] = point.tau[i] - (*point.inverseDynamics)[i];
  }
}

void ActuatorForceDefinition::jacobian(const PointState& point, PointJacobian& J) const {
  const int n = static_cast<int>(point.q.size());
  J.resize(numRows(), n);
  J.inverseDynamics.setZero(numRows(), n);
  for (int r = 0; r < numRows(); ++r) {
    J.tau(r, coordinates_[r]) = 1;
    J.inverseDynamics(r, coordinates_[r]) = -1;
  }
}

void ActuatorForceDefinition::hessian(const PointState& point, const Eigen::VectorXd&, Eigen::MatrixXd& H) const {
  const int n = static_cast<int>(point.q.size());
  H.setZero(4 * n, 4 * n);
}

void ActuatorForceDefinition::sparsity(int n, PointSparsity& s) const {
  s.fill(numRows(), n, false, false, false, false);
  s.inverseDynamics = PointSparsity::Mask::Constant(numRows(), n, false);
  for (int r = 0; r < numRows(); ++r) {
    s.tau(r, coordinates_[r]) = true;
    s.inverseDynamics(r, coordinates_[r]) = true;
  }
}

std::string ActuatorForceDefinition::rowName(int row) const {
  return names_.at(row) + " generalized force variable minus inverse dynamics";
}

}  // namespace spacetime
