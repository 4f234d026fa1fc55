#include "Plugins/Contact/NonPenetration.h"

#include <limits>

#include "Core/Common/Text.h"
#include "Core/Model/Model.h"
#include "Plugins/Contact/MarkerNames.h"
#include "Plugins/Contact/PhaseTimes.h"

namespace spacetime {

void NonPenetration::validate() const {
  if (!(clearance >= 0)) throw clearance.error("expected a height of at least 0 m, got " + formatDouble(clearance));
}

void NonPenetration::initialize(const ProblemInfo& info) {
  markerIndices_ = resolveMarkers(info.model, markers);
  if (except_intervals.get().size() % 2 != 0)
    throw except_intervals.error("expected pairs of numbers (start end), got " +
                                 std::to_string(except_intervals.get().size()) + " numbers");
}

bool NonPenetration::appliesAt(double time, Side) const {
  const auto& e = except_intervals.get();
  for (size_t k = 0; k + 1 < e.size(); k += 2)
    if (time >= e[k] - kPhaseTimeTolerance && time <= e[k + 1] + kPhaseTimeTolerance) return false;
  return true;
}

void NonPenetration::bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower = Eigen::VectorXd::Constant(numRows(), clearance);
  upper = Eigen::VectorXd::Constant(numRows(), std::numeric_limits<double>::infinity());
}

void NonPenetration::evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const {
  markerHeights(point, markerIndices_, values);
}

void NonPenetration::jacobian(const PointState& point, PointJacobian& J) const {
  markerHeightJacobian(point, markerIndices_, J);
}

void NonPenetration::hessian(const PointState& point, const Eigen::VectorXd& multipliers, Eigen::MatrixXd& H) const {
  markerHeightHessian(point, markerIndices_, multipliers, H);
}

void NonPenetration::sparsity(int n, PointSparsity& s) const { s.fill(numRows(), n, true, false, false, false); }

}  // namespace spacetime
