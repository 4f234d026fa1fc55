#include "Plugins/Constraints/GeneralizedForceBounds.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Core/Common/Text.h"
#include "Core/Model/Model.h"
#include "Core/Problem/CoordinateNames.h"

namespace spacetime {

void GeneralizedForceBounds::initialize(const ProblemInfo& info) {
  const std::vector<int> indices = resolveCoordinatesOrActuated(info.model, coordinates);
  if (indices.empty()) throw error("no coordinates: the model has no actuated coordinate and none are named");
  const size_t n = indices.size();
  for (const auto* p : {&lower, &upper}) {
    if (!p->get().empty() && p->get().size() != n)
      throw p->error("expected " + std::to_string(n) + " numbers (one per coordinate), got " +
                     std::to_string(p->get().size()));
    for (double v : p->get())
      if (std::isnan(v)) throw p->error("expected numbers, got nan");
  }
  const double inf = std::numeric_limits<double>::infinity();
  rows_.clear();
  for (size_t j = 0; j < n; ++j) {
    const CoordinateInfo& c = info.model.coordinates()[indices[j]];
    double lo = -inf, hi = inf;
    if (!c.actuated && lower.get().empty() && upper.get().empty())
      throw coordinates.error("coordinate '" + c.name +
                              "' has no actuator to take default force bounds from: give <lower> and/or <upper>");
    if (c.actuated && (lower.get().empty() || upper.get().empty())) {
      // tau = optimal_force * control; a product of a zero force and an infinite limit is no bound.
      auto product = [&](double control) {
        const double v = c.optimalForce * control;
        return std::isnan(v) ? 0.0 : v;
      };
      const double a = product(c.minControl), b = product(c.maxControl);
      lo = std::min(a, b);
      hi = std::max(a, b);
      if (!std::isfinite(lo)) lo = -inf;
      if (!std::isfinite(hi)) hi = inf;
    }
    if (!lower.get().empty()) lo = lower.get()[j];
    if (!upper.get().empty()) hi = upper.get()[j];
    if (lo > hi)
      throw (lower.get().empty() ? upper : lower)
          .error("coordinate '" + c.name + "': lower force bound " + formatDouble(lo) + " exceeds upper bound " +
                 formatDouble(hi));
    if (std::isfinite(lo) || std::isfinite(hi)) rows_.push_back({indices[j], lo, hi, c.name + " generalized force"});
  }
  if (rows_.empty())
    throw error("no finite bounds: the actuators have no finite min_control/max_control; give <lower> and <upper>");
}

void GeneralizedForceBounds::bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const {
  lo.resize(numRows());
  hi.resize(numRows());
  for (int r = 0; r < numRows(); ++r) {
    lo[r] = rows_[r].lower;
    hi[r] = rows_[r].upper;
  }
}

void GeneralizedForceBounds::evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const {
  for (int r = 0; r < numRows(); ++r) values[r] = point.tau[rows_[r].coordinate];
}

void GeneralizedForceBounds::jacobian(const PointState& point, PointJacobian& J) const {
  J.resize(numRows(), static_cast<int>(point.q.size()));
  for (int r = 0; r < numRows(); ++r) J.tau(r, rows_[r].coordinate) = 1;
}

void GeneralizedForceBounds::hessian(const PointState& point, const Eigen::VectorXd&, Eigen::MatrixXd& H) const {
  const int n = static_cast<int>(point.q.size());
  H.setZero(4 * n, 4 * n);
}

void GeneralizedForceBounds::sparsity(int n, PointSparsity& s) const {
  s.fill(numRows(), n, false, false, false, false);
  for (int r = 0; r < numRows(); ++r) s.tau(r, rows_[r].coordinate) = true;
}

std::string GeneralizedForceBounds::rowName(int row) const { return rows_.at(row).name; }

}  // namespace spacetime
