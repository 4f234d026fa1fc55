#include "Plugins/Contact/ContactTouchdown.h"

#include "Core/Common/Text.h"
#include "Core/Model/Model.h"

namespace spacetime {

ContactTouchdown::ContactTouchdown(const std::string& phase, double time, std::vector<ContactRow> rows)
    : time_(time), rows_(std::move(rows)) {
  setName(phase + " touchdown");
  for (size_t r = 0; r < rows_.size(); ++r)
    if (!rows_[r].free) positionRows_.push_back(static_cast<int>(r));
}

std::vector<TimePoint> ContactTouchdown::times() const {
  TimePoint t;
  t.kind = TimePoint::Kind::Seconds;
  t.seconds = time_;
  return {t};
}

// Rows: the position rows (positionRows_ order), then one velocity row per contact row.
void ContactTouchdown::bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower = Eigen::VectorXd::Zero(numRows());
  for (size_t r = 0; r < positionRows_.size(); ++r) lower[static_cast<int>(r)] = rows_[positionRows_[r]].target;
  upper = lower;
}

void ContactTouchdown::evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const {
  const int np = static_cast<int>(positionRows_.size());
  for (int r = 0; r < np; ++r) {
    const ContactRow& row = rows_[positionRows_[r]];
    values[r] = point.model.markerPosition(point.data, point.q, row.marker)[row.axis];
  }
  for (size_t r = 0; r < rows_.size(); ++r)
    values[np + static_cast<int>(r)] =
        point.model.markerVelocity(point.data, point.q, point.qd, rows_[r].marker)[rows_[r].axis];
}

void ContactTouchdown::jacobian(const PointState& point, PointJacobian& J) const {
  const int n = static_cast<int>(point.q.size());
  const int np = static_cast<int>(positionRows_.size());
  J.resize(numRows(), n);
  Eigen::MatrixXd markerJ;
  for (int r = 0; r < np; ++r) {
    const ContactRow& row = rows_[positionRows_[r]];
    point.model.markerJacobian(point.data, point.q, row.marker, markerJ);
    J.q.row(r) = markerJ.row(row.axis);
  }
  // Velocity v = J(q) q': d v / d q' = J; d v / d q by central differences of v (cheap on the tree).
  Eigen::VectorXd q = point.q;
  for (size_t r = 0; r < rows_.size(); ++r) {
    const ContactRow& row = rows_[r];
    const int out = np + static_cast<int>(r);
    point.model.markerJacobian(point.data, point.q, row.marker, markerJ);
    J.qd.row(out) = markerJ.row(row.axis);
    for (int i = 0; i < n; ++i) {
      const double h = 6e-6 * std::max(1.0, std::abs(q[i]));
      q[i] = point.q[i] + h;
      const double plus = point.model.markerVelocity(point.data, q, point.qd, row.marker)[row.axis];
      q[i] = point.q[i] - h;
      const double minus = point.model.markerVelocity(point.data, q, point.qd, row.marker)[row.axis];
      q[i] = point.q[i];
      J.q(out, i) = (plus - minus) / (2 * h);
    }
  }
}

void ContactTouchdown::sparsity(int n, PointSparsity& s) const {
  s.fill(numRows(), n, true, false, false, false);
  s.qd.bottomRows(static_cast<int>(rows_.size())).setConstant(true);
}

std::string ContactTouchdown::rowName(int row) const {
  static const char* axes = "xyz";
  const int np = static_cast<int>(positionRows_.size());
  if (row < np) {
    const ContactRow& r = rows_.at(positionRows_[row]);
    return r.name + (r.axis == 1 ? " height" : std::string(" position along ") + axes[r.axis]) + " at touchdown (" +
           formatDouble(time_) + " s)";
  }
  const ContactRow& r = rows_.at(row - np);
  return r.name + " speed along " + axes[r.axis] + " at touchdown (" + formatDouble(time_) + " s)";
}

}  // namespace spacetime
