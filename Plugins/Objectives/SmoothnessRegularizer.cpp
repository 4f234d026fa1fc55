#include "Plugins/Objectives/SmoothnessRegularizer.h"

#include "Core/Common/Text.h"
#include "Core/Model/Model.h"
#include "Core/Problem/CoordinateNames.h"

namespace spacetime {

void SmoothnessRegularizer::initialize(const ProblemInfo& info) {
  if (quantity.get() != "force_rate" && quantity.get() != "jerk")
    throw quantity.error("expected force_rate or jerk, got '" + quantity.get() + "'" +
                         didYouMean(quantity.get(), {"force_rate", "jerk"}));
  if (forceRate()) {
    indices_ = resolveCoordinatesOrActuated(info.model, coordinates);
  } else if (coordinates.get().empty()) {
    indices_.clear();
    for (int i = 0; i < info.model.numCoordinates(); ++i) indices_.push_back(i);
  } else {
    indices_ = resolveCoordinates(info.model, coordinates);
  }
  if (indices_.empty()) throw coordinates.error("no coordinates to regularize");
}

double SmoothnessRegularizer::pairCost(const PointState& a, const PointState& b, double dt) const {
  double sum = 0;
  for (int i : indices_) {
    const double d = of(b)[i] - of(a)[i];
    sum += d * d;
  }
  return sum / dt;
}

void SmoothnessRegularizer::pairGradient(const PointState& a, const PointState& b, double dt, PointJacobian& ga,
                                         PointJacobian& gb, double& gdt) const {
  const int n = static_cast<int>(a.q.size());
  ga.resize(1, n);
  gb.resize(1, n);
  Eigen::MatrixXd& blockA = forceRate() ? ga.tau : ga.qdd;
  Eigen::MatrixXd& blockB = forceRate() ? gb.tau : gb.qdd;
  for (int i : indices_) {
    const double d = of(b)[i] - of(a)[i];
    blockA(0, i) = -2 * d / dt;
    blockB(0, i) = 2 * d / dt;
  }
  gdt = -pairCost(a, b, dt) / dt;
}

void SmoothnessRegularizer::pairHessian(const PointState& a, const PointState&, double dt,
                                        Eigen::MatrixXd& hessian) const {
  // Inputs are stacked (q, qd, qdd, tau) per point: the chosen block is 2 (qdd) or 3 (tau).
  const int n = static_cast<int>(a.q.size());
  const int block = forceRate() ? 3 : 2;
  hessian.setZero(8 * n, 8 * n);
  for (int i : indices_) {
    const int ia = block * n + i, ib = 4 * n + block * n + i;
    hessian(ia, ia) += 2 / dt;
    hessian(ib, ib) += 2 / dt;
    hessian(ia, ib) -= 2 / dt;
    hessian(ib, ia) -= 2 / dt;
  }
}

}  // namespace spacetime
