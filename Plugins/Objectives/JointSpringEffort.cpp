#include "Plugins/Objectives/JointSpringEffort.h"

#include <cmath>

#include "Core/Problem/CoordinateNames.h"

namespace spacetime {

void JointSpringEffort::validate() const {
  // An empty list is left to initialize(), so that the print-xml template reads back.
  const size_t n = coordinates.get().size();
  if (stiffness.get().size() != n)
    throw stiffness.error("expected " + std::to_string(n) + " stiffnesses (one per coordinate), got " +
                          std::to_string(stiffness.get().size()));
  if (rest_values.get().size() != n)
    throw rest_values.error("expected " + std::to_string(n) + " rest values (one per coordinate), got " +
                            std::to_string(rest_values.get().size()));
  for (double k : stiffness.get())
    if (!(std::isfinite(k) && k >= 0)) throw stiffness.error("expected finite stiffnesses >= 0");
  for (double r : rest_values.get())
    if (!std::isfinite(r)) throw rest_values.error("expected finite rest values");
}

void JointSpringEffort::initialize(const ProblemInfo& info) {
  validate();
  if (coordinates.get().empty()) throw coordinates.error("expected at least one coordinate name");
  indices_ = resolveCoordinates(info.model, coordinates);
}

double JointSpringEffort::integrand(const PointState& point) const {
  double sum = 0;
  for (size_t j = 0; j < indices_.size(); ++j) {
    const int i = indices_[j];
    const double e = point.tau[i] + stiffness.get()[j] * (point.q[i] - rest_values.get()[j]);
    sum += e * e;
  }
  return sum;
}

void JointSpringEffort::integrandGradient(const PointState& point, PointJacobian& gradient) const {
  gradient.resize(1, static_cast<int>(point.q.size()));
  for (size_t j = 0; j < indices_.size(); ++j) {
    const int i = indices_[j];
    const double k = stiffness.get()[j];
    const double e = point.tau[i] + k * (point.q[i] - rest_values.get()[j]);
    gradient.tau(0, i) = 2 * e;
    gradient.q(0, i) = 2 * k * e;
  }
}

void JointSpringEffort::integrandHessian(const PointState& point, Eigen::MatrixXd& hessian) const {
  // Inputs stacked as (q, qd, qdd, tau): q_i at i, tau_i at 3n + i.
  const int n = static_cast<int>(point.q.size());
  hessian.setZero(4 * n, 4 * n);
  for (size_t j = 0; j < indices_.size(); ++j) {
    const int i = indices_[j];
    const double k = stiffness.get()[j];
    hessian(i, i) = 2 * k * k;
    hessian(i, 3 * n + i) = hessian(3 * n + i, i) = 2 * k;
    hessian(3 * n + i, 3 * n + i) = 2;
  }
}

}  // namespace spacetime
