#include "Plugins/Constraints/PoseAtTime.h"

#include "Core/Common/Text.h"
#include "Core/Problem/CoordinateNames.h"

namespace spacetime {

void PoseAtTime::validate() const {
  TimePoint t;
  if (!TimePoint::parse(time, t)) throw time.error("expected 'start', 'end' or a number of seconds, got '" + time.get() + "'");
  const size_t n = coordinates.get().size();
  if (n == 0) throw coordinates.error("expected at least one coordinate name");
  if (values.get().empty() && speeds.get().empty()) throw error("give <values>, <speeds> or both");
  if (!values.get().empty() && values.get().size() != n)
    throw values.error("expected " + std::to_string(n) + " values (one per coordinate), got " +
                       std::to_string(values.get().size()));
  if (!speeds.get().empty() && speeds.get().size() != n)
    throw speeds.error("expected " + std::to_string(n) + " speeds (one per coordinate), got " +
                       std::to_string(speeds.get().size()));
}

void PoseAtTime::initialize(const ProblemInfo& info) {
  validate();
  TimePoint::parse(time, time_);
  // Checked here too (SpacetimeProblem checks every constraint's times) to point at <time>.
  if (time_.kind == TimePoint::Kind::Seconds) {
    if (info.freeFinalTime && time_.seconds != info.initialTime)
      throw time.error("a time in seconds (" + formatDouble(time_.seconds) +
                       ") needs a fixed final time; with a free final time use 'start' or 'end'");
    const double slack = 1e-12 * (info.finalTime - info.initialTime);
    if (time_.seconds < info.initialTime - slack || time_.seconds > info.finalTime + slack)
      throw time.error("time " + formatDouble(time_.seconds) + " s is outside the problem's time range [" +
                       formatDouble(info.initialTime) + ", " + formatDouble(info.finalTime) + "]");
  }
  indices_ = resolveCoordinates(info.model, coordinates);
  checkWithinRanges(info.model, indices_, values, "value");
  names_ = coordinates.get();
}

void PoseAtTime::bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower.resize(numRows());
  int r = 0;
  for (double v : values.get()) lower[r++] = v;
  for (double v : speeds.get()) lower[r++] = v;
  upper = lower;
}

void PoseAtTime::evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> out) const {
  int r = 0;
  if (!values.get().empty())
    for (int i : indices_) out[r++] = point.q[i];
  if (!speeds.get().empty())
    for (int i : indices_) out[r++] = point.qd[i];
}

void PoseAtTime::jacobian(const PointState& point, PointJacobian& J) const {
  J.resize(numRows(), static_cast<int>(point.q.size()));
  int r = 0;
  if (!values.get().empty())
    for (int i : indices_) J.q(r++, i) = 1;
  if (!speeds.get().empty())
    for (int i : indices_) J.qd(r++, i) = 1;
}

void PoseAtTime::sparsity(int n, PointSparsity& s) const {
  s.fill(numRows(), n, false, false, false, false);
  int r = 0;
  if (!values.get().empty())
    for (int i : indices_) s.q(r++, i) = true;
  if (!speeds.get().empty())
    for (int i : indices_) s.qd(r++, i) = true;
}

std::string PoseAtTime::rowName(int row) const {
  const int n = static_cast<int>(names_.size());
  if (!values.get().empty()) {
    if (row < n) return names_[row] + " value";
    row -= n;
  }
  return names_.at(row) + " speed";
}

void PoseAtTime::guessHints(std::vector<GuessHint>& hints) const {
  for (size_t j = 0; j < values.get().size(); ++j) hints.push_back({indices_[j], time_, values.get()[j]});
}

}  // namespace spacetime
