#include "Core/Constraints/CoordinateBounds.h"

#include <cmath>
#include <limits>

#include "Core/Common/Text.h"
#include "Core/Model/Model.h"
#include "Core/Problem/CoordinateNames.h"

namespace spacetime {

namespace {

void checkCount(const Property<std::vector<double>>& p, size_t n) {
  if (!p.get().empty() && p.get().size() != n)
    throw p.error("expected " + std::to_string(n) + " numbers (one per coordinate), got " +
                  std::to_string(p.get().size()));
  for (double v : p.get())
    if (std::isnan(v)) throw p.error("expected numbers, got nan");
}

}  // namespace

void CoordinateBounds::initialize(const ProblemInfo& info) {
  std::vector<int> indices;
  if (coordinates.get().empty()) {
    for (int i = 0; i < info.model.numCoordinates(); ++i) indices.push_back(i);
  } else {
    indices = resolveCoordinates(info.model, coordinates);
  }
  const size_t n = indices.size();
  for (const auto* p : {&lower, &upper, &speed_lower, &speed_upper}) checkCount(*p, n);
  checkWithinRanges(info.model, indices, lower, "lower bound");
  checkWithinRanges(info.model, indices, upper, "upper bound");
  const double inf = std::numeric_limits<double>::infinity();
  const auto& info_ = info.model.coordinates();
  rows_.clear();
  for (size_t j = 0; j < n; ++j) {
    const CoordinateInfo& c = info_[indices[j]];
    const double lo = lower.get().empty() ? c.rangeMin : lower.get()[j];
    const double hi = upper.get().empty() ? c.rangeMax : upper.get()[j];
    if (lo > hi)
      throw (lower.get().empty() ? upper : lower)
          .error("coordinate '" + c.name + "': lower value bound " + formatDouble(lo) + " exceeds upper bound " +
                 formatDouble(hi));
    if (std::isfinite(lo) || std::isfinite(hi)) rows_.push_back({indices[j], false, lo, hi, c.name + " value"});
  }
  for (size_t j = 0; j < n; ++j) {
    const CoordinateInfo& c = info_[indices[j]];
    const double lo = speed_lower.get().empty() ? -inf : speed_lower.get()[j];
    const double hi = speed_upper.get().empty() ? inf : speed_upper.get()[j];
    if (lo > hi)
      throw (speed_lower.get().empty() ? speed_upper : speed_lower)
          .error("coordinate '" + c.name + "': lower speed bound " + formatDouble(lo) + " exceeds upper bound " +
                 formatDouble(hi));
    if (std::isfinite(lo) || std::isfinite(hi)) rows_.push_back({indices[j], true, lo, hi, c.name + " speed"});
  }
}

void CoordinateBounds::bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const {
  lo.resize(numRows());
  hi.resize(numRows());
  for (int r = 0; r < numRows(); ++r) {
    lo[r] = rows_[r].lower;
    hi[r] = rows_[r].upper;
  }
}

void CoordinateBounds::evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const {
  for (int r = 0; r < numRows(); ++r)
    values[r] = rows_[r].speed ? point.qd[rows_[r].coordinate] : point.q[rows_[r].coordinate];
}

void CoordinateBounds::jacobian(const PointState& point, PointJacobian& J) const {
  J.resize(numRows(), static_cast<int>(point.q.size()));
  for (int r = 0; r < numRows(); ++r) (rows_[r].speed ? J.qd : J.q)(r, rows_[r].coordinate) = 1;
}

void CoordinateBounds::hessian(const PointState& point, const Eigen::VectorXd&, Eigen::MatrixXd& H) const {
  const int n = static_cast<int>(point.q.size());
  H.setZero(4 * n, 4 * n);
}

void CoordinateBounds::sparsity(int n, PointSparsity& s) const {
  s.fill(numRows(), n, false, false, false, false);
  for (int r = 0; r < numRows(); ++r) (rows_[r].speed ? s.qd : s.q)(r, rows_[r].coordinate) = true;
}

std::string CoordinateBounds::rowName(int row) const { return rows_.at(row).name; }

}  // namespace spacetime
