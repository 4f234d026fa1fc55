#include "Plugins/Constraints/MarkerHeightBound.h"

#include <limits>

#include "Core/Common/Text.h"
#include "Core/Model/Model.h"
#include "Plugins/Contact/MarkerNames.h"

namespace spacetime {

void MarkerHeightBound::initialize(const ProblemInfo& info) {
  markerIndices_ = resolveMarkers(info.model, markers);
  if (!(time_interval.get()[1] >= time_interval.get()[0]))
    throw time_interval.error("the end must not come before the start");
  if (time_interval.get()[0] < info.initialTime - 1e-9 || time_interval.get()[1] > info.finalTime + 1e-9)
    throw time_interval.error("[" + formatDouble(time_interval.get()[0]) + ", " + formatDouble(time_interval.get()[1]) +
                              "] s lies outside the problem's time range");
}

bool MarkerHeightBound::appliesAt(double time, Side) const {
  return time >= time_interval.get()[0] - 1e-9 && time <= time_interval.get()[1] + 1e-9;
}

void MarkerHeightBound::bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower = Eigen::VectorXd::Constant(numRows(), min_height);
  upper = Eigen::VectorXd::Constant(numRows(), std::numeric_limits<double>::infinity());
}

void MarkerHeightBound::evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const {
  markerHeights(point, markerIndices_, values);
}

void MarkerHeightBound::jacobian(const PointState& point, PointJacobian& J) const {
  markerHeightJacobian(point, markerIndices_, J);
}

void MarkerHeightBound::hessian(const PointState& point, const Eigen::VectorXd& multipliers, Eigen::MatrixXd& H) const {
  markerHeightHessian(point, markerIndices_, multipliers, H);
}

void MarkerHeightBound::sparsity(int n, PointSparsity& s) const { s.fill(numRows(), n, true, false, false, false); }

}  // namespace spacetime
