#include "Plugins/Constraints/MarkerAtTime.h"

#include <cmath>

#include "Core/Common/Text.h"
#include "Core/Model/Model.h"

namespace spacetime {

void MarkerAtTime::validate() const {
  TimePoint t;
  if (!TimePoint::parse(time, t)) throw time.error("expected 'start', 'end' or a number of seconds, got '" + time.get() + "'");
  if (axes.get().empty()) throw axes.error("expected at least one of x y z");
  std::vector<int> seen;
  for (const std::string& a : axes.get()) {
    if (a != "x" && a != "y" && a != "z")
      throw axes.error("unknown axis '" + a + "': expected x, y or z" + didYouMean(a, {"x", "y", "z"}));
    const int k = a[0] - 'x';
    for (int s : seen)
      if (s == k) throw axes.error("axis '" + a + "' named twice");
    seen.push_back(k);
  }
  // An empty position is left to initialize(), so that the print-xml template reads back.
  if (!position.get().empty() && position.get().size() != axes.get().size())
    throw position.error("expected " + std::to_string(axes.get().size()) + " numbers (one per axis), got " +
                         std::to_string(position.get().size()));
  for (double v : position.get())
    if (!std::isfinite(v)) throw position.error("expected finite numbers");
}

void MarkerAtTime::initialize(const ProblemInfo& info) {
  validate();
  if (position.get().size() != axes.get().size())
    throw position.error("expected " + std::to_string(axes.get().size()) + " numbers (one per axis), got " +
                         std::to_string(position.get().size()));
  TimePoint::parse(time, time_);
  if (time_.kind == TimePoint::Kind::Seconds) {
    if (info.freeFinalTime && time_.seconds != info.initialTime)
      throw time.error("a time in seconds (" + formatDouble(time_.seconds) +
                       ") needs a fixed final time; with a free final time use 'start' or 'end'");
    const double slack = 1e-12 * (info.finalTime - info.initialTime);
    if (time_.seconds < info.initialTime - slack || time_.seconds > info.finalTime + slack)
      throw time.error("time " + formatDouble(time_.seconds) + " s is outside the problem's time range [" +
                       formatDouble(info.initialTime) + ", " + formatDouble(info.finalTime) + "]");
  }
  try {
    marker_ = info.model.markerIndex(marker);
  } catch (const Error& e) {
    throw marker.error(e.what());
  }
  axisIndex_.clear();
  for (const std::string& a : axes.get()) axisIndex_.push_back(a[0] - 'x');
}

void MarkerAtTime::bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower = Eigen::Map<const Eigen::VectorXd>(position.get().data(), numRows());
  upper = lower;
}

void MarkerAtTime::evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const {
  const Eigen::Vector3d p = point.model.markerPosition(point.data, point.q, marker_);
  for (int r = 0; r < numRows(); ++r) values[r] = p[axisIndex_[r]];
}

void MarkerAtTime::jacobian(const PointState& point, PointJacobian& J) const {
  const int n = static_cast<int>(point.q.size());
  J.resize(numRows(), n);
  Eigen::MatrixXd M;
  point.model.markerJacobian(point.data, point.q, marker_, M);
  for (int r = 0; r < numRows(); ++r) J.q.row(r) = M.row(axisIndex_[r]);
}

void MarkerAtTime::sparsity(int n, PointSparsity& s) const { s.fill(numRows(), n, true, false, false, false); }

std::string MarkerAtTime::rowName(int row) const { return marker.get() + " " + axes.get().at(row) + " position"; }

}  // namespace spacetime
