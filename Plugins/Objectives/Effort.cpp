#include "Plugins/Objectives/Effort.h"

#include <cmath>

#include "Core/Model/Model.h"
#include "Core/Problem/CoordinateNames.h"

namespace spacetime {

void Effort::initialize(const ProblemInfo& info) {
  indices_ = resolveCoordinatesOrActuated(info.model, coordinates);
  if (indices_.empty()) throw error("no coordinates: the model has no actuated coordinate and none are named");
  weights_ = coordinate_weights.get();
  if (weights_.empty()) weights_.assign(indices_.size(), 1.0);
  if (weights_.size() != indices_.size())
    throw coordinate_weights.error("expected " + std::to_string(indices_.size()) + " weights (one per coordinate), got " +
                                   std::to_string(weights_.size()));
  if (!normalize_by_limits) return;
  for (size_t j = 0; j < indices_.size(); ++j) {
    const CoordinateInfo& c = info.model.coordinates()[indices_[j]];
    const double peak = c.optimalForce * std::max(std::abs(c.minControl), std::abs(c.maxControl));
    if (!std::isfinite(peak) || peak <= 0)
      throw normalize_by_limits.error("coordinate '" + c.name +
                                      "' has no finite actuator limit (min_control, max_control) to normalize by");
    weights_[j] /= peak * peak;
  }
}

double Effort::integrand(const PointState& point) const {
  double sum = 0;
  for (size_t j = 0; j < indices_.size(); ++j) sum += weights_[j] * point.tau[indices_[j]] * point.tau[indices_[j]];
  return sum;
}

void Effort::integrandGradient(const PointState& point, PointJacobian& gradient) const {
  gradient.resize(1, static_cast<int>(point.q.size()));
  for (size_t j = 0; j < indices_.size(); ++j) gradient.tau(0, indices_[j]) = 2 * weights_[j] * point.tau[indices_[j]];
}

void Effort::integrandHessian(const PointState& point, Eigen::MatrixXd& hessian) const {
  // Inputs stacked as (q, qd, qdd, tau): tau_i at 3n + i.
  const int n = static_cast<int>(point.q.size());
  hessian.setZero(4 * n, 4 * n);
  for (size_t j = 0; j < indices_.size(); ++j) hessian(3 * n + indices_[j], 3 * n + indices_[j]) += 2 * weights_[j];
}

}  // namespace spacetime
