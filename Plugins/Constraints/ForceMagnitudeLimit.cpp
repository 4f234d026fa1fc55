#include "Plugins/Constraints/ForceMagnitudeLimit.h"

#include <limits>

#include "Core/Problem/CoordinateNames.h"

namespace spacetime {

void ForceMagnitudeLimit::validate() const {
  if (!(max_magnitude > 0)) throw max_magnitude.error("expected a positive number");
}

void ForceMagnitudeLimit::initialize(const ProblemInfo& info) {
  indices_ = resolveCoordinatesOrActuated(info.model, coordinates);
  if (indices_.empty()) throw error("no coordinates: the model has no actuated coordinate and none are named");
}

void ForceMagnitudeLimit::bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower = Eigen::VectorXd::Constant(1, -std::numeric_limits<double>::infinity());
  upper = Eigen::VectorXd::Constant(1, max_magnitude * max_magnitude);
}

void ForceMagnitudeLimit::evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const {
  double sum = 0;
  for (int i : indices_) sum += point.tau[i] * point.tau[i];
  values[0] = sum;
}

void ForceMagnitudeLimit::jacobian(const PointState& point, PointJacobian& J) const {
  J.resize(1, static_cast<int>(point.q.size()));
  for (int i : indices_) J.tau(0, i) = 2 * point.tau[i];
}

void ForceMagnitudeLimit::sparsity(int n, PointSparsity& s) const {
  s.fill(1, n, false, false, false, false);
  for (int i : indices_) s.tau(0, i) = true;
}

}  // namespace spacetime
