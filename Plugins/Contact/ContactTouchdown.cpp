#include "Plugins/Contact/ContactTouchdown.h"

#include "Core/Common/Text.h"
#include "Core/Model/Model.h"
#include "Plugins/Contact/GroundFrame.h"
#include "Plugins/Contact/MarkerNames.h"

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
    values[r] = point.model.markerPosition(point.data, point.q, row.marker).dot(row.direction);
  }
  for (size_t r = 0; r < rows_.size(); ++r)
    values[np + static_cast<int>(r)] =
        point.model.markerVelocity(point.data, point.q, point.qd, rows_[r].marker).dot(rows_[r].direction);
}

void ContactTouchdown::jacobian(const PointState& point, PointJacobian& J) const {
  const int n = static_cast<int>(point.q.size());
  const int np = static_cast<int>(positionRows_.size());
  J.resize(numRows(), n);
  Eigen::MatrixXd markerJ;
  for (int r = 0; r < np; ++r) {
    const ContactRow& row = rows_[positionRows_[r]];
    point.model.markerJacobian(point.data, point.q, row.marker, markerJ);
    J.q.row(r) = row.direction.transpose() * markerJ;
  }
  // Velocity v = J(q) q': d v / d q' = J and d v_k / d q = (P_k q')^T exactly (P_k = d^2 p_k / dq^2,
  // Model::markerPositionHessian).
  Eigen::MatrixXd P;
  for (size_t r = 0; r < rows_.size(); ++r) {
    const ContactRow& row = rows_[r];
    const int out = np + static_cast<int>(r);
    point.model.markerJacobian(point.data, point.q, row.marker, markerJ);
    J.qd.row(out) = row.direction.transpose() * markerJ;
    point.model.markerPositionHessian(point.data, point.q, row.marker, row.direction, P);
    J.q.row(out) = (P * point.qd).transpose();
  }
}

void ContactTouchdown::hessian(const PointState& point, const Eigen::VectorXd& multipliers, Eigen::MatrixXd& H) const {
  // L = sum over markers of wp . p(q) + wv . J(q) q': with Pw = sum_m w_m . d^2 p_m / dq^2, the
  // q-q block is Pwp + d(Pwv q')/dq (central differences of Pwv, in the coordinates that turn the
  // markers), the q-q' block Pwv, the q'-q' block zero.
  const int n = static_cast<int>(point.q.size());
  const int np = static_cast<int>(positionRows_.size());
  MarkerWeights wp, wv;
  for (int r = 0; r < np; ++r)
    addMarkerWeight(wp, rows_[positionRows_[r]].marker, rows_[positionRows_[r]].direction, multipliers[r]);
  for (size_t r = 0; r < rows_.size(); ++r)
    addMarkerWeight(wv, rows_[r].marker, rows_[r].direction, multipliers[np + static_cast<int>(r)]);
  Eigen::MatrixXd Pp, Pv;
  weightedPositionHessian(point, point.q, wp, Pp);
  weightedPositionHessian(point, point.q, wv, Pv);
  const Eigen::MatrixXd D = positionHessianSpeedDerivative(point, wv, turningCoordinates(point, wv));
  H.setZero(4 * n, 4 * n);
  H.topLeftCorner(n, n) = Pp + (D + D.transpose()) / 2;
  H.block(0, n, n, n) = Pv;
  H.block(n, 0, n, n) = Pv.transpose();
}

void ContactTouchdown::sparsity(int n, PointSparsity& s) const {
  s.fill(numRows(), n, true, false, false, false);
  s.qd.bottomRows(static_cast<int>(rows_.size())).setConstant(true);
}

std::string ContactTouchdown::rowName(int row) const {
  const int np = static_cast<int>(positionRows_.size());
  if (row < np) {
    const ContactRow& r = rows_.at(positionRows_[row]);
    return r.name + (r.axis == 1 ? " height" : " position along " + directionName(r.direction)) + " at touchdown (" +
           formatDouble(time_) + " s)";
  }
  const ContactRow& r = rows_.at(row - np);
  return r.name + " speed along " + directionName(r.direction) + " at touchdown (" + formatDouble(time_) + " s)";
}

}  // namespace spacetime
