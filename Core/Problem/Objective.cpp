#include "Core/Problem/Objective.h"

#include "Core/Problem/PointDifferences.h"

namespace spacetime {

void Objective::integrandGradient(const PointState& point, PointJacobian& gradient) const {
  centralDifferences(
      point, 1, [this](const PointState& p, Eigen::Ref<Eigen::VectorXd> v) { v[0] = integrand(p); },
      nullptr, gradient);
}

void Objective::integrandHessian(const PointState& point, Eigen::MatrixXd& hessian) const {
  hessianByDifferences(
      point, [this](const PointState& p, PointJacobian& g) { integrandGradient(p, g); }, hessian);
}

}  // namespace spacetime
