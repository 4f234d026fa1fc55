#include "Plugins/Contact/ContactPhase.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Core/Common/Text.h"
#include "Core/Model/Model.h"
#include "Plugins/Contact/ContactGuess.h"
#include "Plugins/Contact/GroundFrame.h"
#include "Plugins/Contact/MarkerNames.h"
#include "Plugins/Contact/PhaseTimes.h"

namespace spacetime {

void ContactPhase::validate() const {
  if (!(time_interval.get()[1] > time_interval.get()[0]))
    throw time_interval.error("the end of the contact must come after its start");
  if (!(friction_coefficient >= 0)) throw friction_coefficient.error("expected a non-negative number");
  if (num_force_intervals < 0) throw num_force_intervals.error("expected 0 (a node per evaluation point) or more");
  if (!(max_force_rate >= 0) || !std::isfinite(max_force_rate))
    throw max_force_rate.error("expected a rate in N/s, 0 (unbounded) or more, got " + formatDouble(max_force_rate));
  if (!ground_points.get().empty() && ground_points.get().size() != 2 * markers.get().size())
    throw ground_points.error("expected 2 numbers (along the ground's two tangents) per marker, " + std::to_string(2 * markers.get().size()) +
                              " in all, got " + std::to_string(ground_points.get().size()));
}

void ContactPhase::initialize(const ProblemInfo& info) {
  validate();
  markerIndices_ = resolveMarkers(info.model, markers);
  if (startTime() < info.initialTime - kPhaseTimeTolerance || endTime() > info.finalTime + kPhaseTimeTolerance)
    throw time_interval.error("the contact [" + formatDouble(startTime()) + ", " + formatDouble(endTime()) +
                              "] s lies outside the problem's time range [" + formatDouble(info.initialTime) + ", " +
                              formatDouble(info.finalTime) + "]");
  initialTime_ = info.initialTime;
  finalTime_ = info.finalTime;
  const bool opensAfterStart = zero_force_at_transitions && startTime() > info.initialTime + kPhaseTimeTolerance;
  const bool closesBeforeEnd = zero_force_at_transitions && endTime() < info.finalTime - kPhaseTimeTolerance;
  zeroAtStart_.clear();
  zeroAtEnd_.clear();
  downBefore_.clear();
  for (int marker : markerIndices_) {
    downBefore_.push_back(alreadyDown(info, marker));
    zeroAtStart_.push_back(opensAfterStart && !downBefore_.back());
    zeroAtEnd_.push_back(closesBeforeEnd && !staysDown(info, marker));
  }
  refuseAnotherPhaseOnTheSameBody(info);
  placeForceNodes(info);
  rows_.clear();
  frame_ = groundFrame(info.model.up());
  std::vector<std::string> bodies;
  for (size_t m = 0; m < markerIndices_.size(); ++m) {
    const int marker = markerIndices_[m];
    const std::string& body = info.model.markers()[marker].body;
    const bool first = std::find(bodies.begin(), bodies.end(), body) == bodies.end();
    bodies.push_back(body);
    std::vector<int> axes{1};
    if (first) axes.push_back(0);
    if (first && !planar) axes.push_back(2);
    for (int axis : axes) {
      ContactRow row{marker, markers.get()[m], axis, frame_.col(axis), 0.0, false};
      if (axis != 1) {
        row.free = freeGroundPoints();
        if (!row.free) row.target = ground_points.get()[2 * m + (axis == 2)];
      }
      rows_.push_back(row);
    }
  }
  // A marker already down, held there by the phase that ends as this one starts (a heel strike
  // before the flat foot), gets no touchdown rows: it is on the ground and at rest already, and
  // the rows again would repeat constraints (a rank-deficient Jacobian).
  std::vector<ContactRow> touchdownRows;
  for (const ContactRow& row : rows_)
    if (!alreadyDown(info, row.marker)) touchdownRows.push_back(row);
  touchdown_ = touchdownRows.empty() ? nullptr : std::make_unique<ContactTouchdown>(name(), startTime(), touchdownRows);
  hints_.clear();
  if (!freeGroundPoints()) placeOnGroundPoints(info.model);
  weightPerMarker_ = info.model.totalMass() * info.model.gravity().norm() / static_cast<double>(markerIndices_.size());
}

void ContactPhase::placeForceNodes(const ProblemInfo& info) {
  nodes_.clear();
  pointNodes_.clear();
  interpolation_ = nullptr;
  if (num_force_intervals > 0) {
    for (int j = 0; j <= num_force_intervals; ++j)
      nodes_.push_back(startTime() + (endTime() - startTime()) * j / num_force_intervals);
    return;
  }
  // Where another constraint's phase boundary splits the mesh inside this phase, the two points
  // at that time (the limits from before and after it) are two nodes: the force may jump there
  // as the accelerations do (the other foot lifts off, this one takes its load at once), unless
  // continuous_force makes them one. Points that merely share a time on the same side are one
  // node.
  Side lastSide = Side::Either;
  for (size_t k = 0; k < info.evaluationTimes.size(); ++k) {
    const double t = info.evaluationTimes[k];
    const Side side = k < info.evaluationSides.size() ? info.evaluationSides[k] : Side::Either;
    if (!appliesAt(t, side)) continue;
    const bool newTime = nodes_.empty() || t > nodes_.back() + kPhaseTimeTolerance;
    const bool afterABoundary = !newTime && side == Side::After && lastSide == Side::Before;
    if (newTime || (afterABoundary && !continuous_force)) {
      lastSide = side;
      nodes_.push_back(t);
    }
    pointNodes_.emplace_back(static_cast<int>(k), numNodes() - 1);
  }
  controlPoints_.clear();
  if (nodes_.size() < 2) {
    nodes_ = {startTime(), endTime()};
    pointNodes_.clear();
    return;
  }
  interpolation_ = info.pointInterpolation;
  // The interpolation's control points of more than one node inside the phase: the cone rows
  // there keep the force in its cone between the nodes too.
  for (const auto& combination : info.interpolationControlPoints) {
    std::vector<std::pair<int, double>> onNodes;
    for (const auto& [point, w] : combination) {
      const int node = nodeOfPoint(point);
      if (node < 0) break;
      onNodes.emplace_back(node, w);
    }
    if (onNodes.size() == combination.size() && onNodes.size() > 1) controlPoints_.push_back(std::move(onNodes));
  }
}

bool ContactPhase::appliesAt(double time, Side side) const {
  if (time < startTime() - kPhaseTimeTolerance || time > endTime() + kPhaseTimeTolerance) return false;
  // At a touchdown the limit from before is still flight, at a takeoff the limit from after.
  if (side == Side::Before && std::abs(time - startTime()) <= kPhaseTimeTolerance &&
      startTime() > initialTime_ + kPhaseTimeTolerance)
    return false;
  if (side == Side::After && std::abs(time - endTime()) <= kPhaseTimeTolerance && endTime() < finalTime_ - kPhaseTimeTolerance)
    return false;
  return true;
}

int ContactPhase::numRows() const { return static_cast<int>(rows_.size()); }

void ContactPhase::bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower = Eigen::VectorXd::Zero(numRows());
  upper = lower;
}

// Every row is a marker's acceleration along its axis (zero: the marker stays where it touched
// down, see the class comment).
void ContactPhase::evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const {
  Eigen::Vector3d a;
  for (size_t r = 0; r < rows_.size(); ++r) {
    if (r == 0 || rows_[r].marker != rows_[r - 1].marker)  // once per marker (its rows are together)
      a = point.model.markerAcceleration(point.data, point.q, point.qd, point.qdd, rows_[r].marker);
    values[static_cast<int>(r)] = a.dot(rows_[r].direction);
  }
}

void ContactPhase::jacobian(const PointState& point, PointJacobian& J) const {
  // a = J(q) q'' + q'^T P(q) q' (P = d^2 p / dq^2, TreeKinematics' markerPositionHessian):
  // d a / d q'' = J and d a_k / d q' = 2 P_k q' exactly; d a / d q by central differences of a on
  // the tree over the coordinates the marker hangs from (every other column is zero), once per
  // marker for all of its rows.
  const int n = static_cast<int>(point.q.size());
  J.resize(numRows(), n);
  Eigen::MatrixXd markerJ, P;
  Eigen::VectorXd q = point.q;
  for (size_t first = 0; first < rows_.size();) {
    size_t last = first;  // rows [first, last) share a marker (initialize() keeps them together)
    while (last < rows_.size() && rows_[last].marker == rows_[first].marker) ++last;
    const int marker = rows_[first].marker;
    point.model.markerJacobian(point.data, point.q, marker, markerJ);
    for (size_t r = first; r < last; ++r) {
      const int row = static_cast<int>(r);
      J.qdd.row(row) = rows_[r].direction.transpose() * markerJ;
      point.model.markerPositionHessian(point.data, point.q, marker, rows_[r].direction, P);
      J.qd.row(row) = 2 * (P * point.qd).transpose();
    }
    for (int i : point.model.markerTurningCoordinates(marker)) {  // the acceleration's only q
      const double hq = 6e-6 * std::max(1.0, std::abs(q[i]));
      q[i] = point.q[i] + hq;
      const Eigen::Vector3d qPlus = point.model.markerAcceleration(point.data, q, point.qd, point.qdd, marker);
      q[i] = point.q[i] - hq;
      const Eigen::Vector3d qMinus = point.model.markerAcceleration(point.data, q, point.qd, point.qdd, marker);
      q[i] = point.q[i];
      for (size_t r = first; r < last; ++r)
        J.q(static_cast<int>(r), i) = (qPlus.dot(rows_[r].direction) - qMinus.dot(rows_[r].direction)) / (2 * hq);
    }
    first = last;
  }
}

void ContactPhase::hessian(const PointState& point, const Eigen::VectorXd& multipliers, Eigen::MatrixXd& H) const {
  // L = sum_r multipliers_r a_r = sum over markers of w_m . a_m, and a marker's acceleration is
  // a = J(q) q'' + q'^T P(q) q' with P = d^2 p / dq^2 (TreeKinematics' markerPositionHessian), so
  // with Pw = sum_m w_m . P_m, in closed form: the q''-q'' and q'-q'' blocks are zero, the q-q''
  // block is Pw and the q'-q' block 2 Pw; the q-q' block, d(2 Pw q')/dq, takes central
  // differences of Pw, and the q-q block second central differences of L. Only the coordinates
  // the markers hang from enter (for a lamp's feet: the base's three of six); every other row and
  // column is exactly zero, and so are a floating base's translations' (Model::isBaseTranslation).
  const int n = static_cast<int>(point.q.size());
  H.setZero(4 * n, 4 * n);
  MarkerWeights weights;
  for (size_t r = 0; r < rows_.size(); ++r)
    addMarkerWeight(weights, rows_[r].marker, rows_[r].direction, multipliers[static_cast<int>(r)]);
  const std::vector<int> used = turningCoordinates(point, weights);
  Eigen::MatrixXd P;
  weightedPositionHessian(point, point.q, weights, P);
  H.block(2 * n, 0, n, n) = P;
  H.block(0, 2 * n, n, n) = P;
  H.block(n, n, n, n) = 2 * P;
  const Eigen::MatrixXd D = 2 * positionHessianSpeedDerivative(point, weights, used);  // d(2 P q')/dq
  H.block(n, 0, n, n) = D;
  H.block(0, n, n, n) = D.transpose();
  Eigen::VectorXd q = point.q;
  auto L = [&] {
    double sum = 0;
    for (const auto& [marker, w] : weights)
      sum += w.dot(point.model.markerAcceleration(point.data, q, point.qd, point.qdd, marker));
    return sum;
  };
  const int nu = static_cast<int>(used.size());
  std::vector<double> step(nu);
  for (int a = 0; a < nu; ++a) step[a] = 1e-4 * std::max(1.0, std::abs(point.q[used[a]]));
  const double L0 = L();
  for (int a = 0; a < nu; ++a) {
    const int i = used[a];
    q[i] = point.q[i] + step[a];
    const double plus = L();
    q[i] = point.q[i] - step[a];
    const double minus = L();
    q[i] = point.q[i];
    H(i, i) = (plus - 2 * L0 + minus) / (step[a] * step[a]);
    for (int b = 0; b < a; ++b) {
      const int j = used[b];
      double corners[4];
      int c = 0;
      for (double si : {1.0, -1.0})
        for (double sj : {1.0, -1.0}) {
          q[i] = point.q[i] + si * step[a];
          q[j] = point.q[j] + sj * step[b];
          corners[c++] = L();
        }
      q[i] = point.q[i];
      q[j] = point.q[j];
      H(i, j) = H(j, i) = (corners[0] - corners[1] - corners[2] + corners[3]) / (4 * step[a] * step[b]);
    }
  }
}

void ContactPhase::sparsity(int n, PointSparsity& s) const { s.fill(numRows(), n, true, true, true, false); }

std::string ContactPhase::rowName(int row) const {
  const ContactRow& r = rows_.at(row);
  return r.name + " acceleration along " + directionName(r.direction);
}

std::vector<Constraint*> ContactPhase::companions() const {
  if (!touchdown_) return {};
  return {touchdown_.get()};
}

std::vector<GroundContact> ContactPhase::groundContacts() const {
  std::vector<GroundContact> out;
  for (int m : markerIndices_) out.push_back({m, startTime(), endTime()});
  return out;
}

void ContactPhase::refuseAnotherPhaseOnTheSameBody(const ProblemInfo& info) const {
  // Each phase holds the first of its markers on a body along the ground too; a second phase
  // holding another marker of that body at the same time would hold the body twice (four rows on
  // a planar body's three degrees of freedom), a rank-deficient Jacobian that Ipopt meets with
  // poor steps rather than an error.
  const auto& modelMarkers = info.model.markers();
  for (const GroundContact& g : info.groundContacts) {
    const bool mine = std::find(markerIndices_.begin(), markerIndices_.end(), g.marker) != markerIndices_.end() &&
                      std::abs(g.start - startTime()) <= kPhaseTimeTolerance &&
                      std::abs(g.end - endTime()) <= kPhaseTimeTolerance;
    const double from = std::max(g.start, startTime()), to = std::min(g.end, endTime());
    if (mine || to - from <= kPhaseTimeTolerance) continue;
    for (int marker : markerIndices_) {
      if (modelMarkers[marker].body != modelMarkers[g.marker].body) continue;
      throw markers.error("'" + modelMarkers[marker].name + "' and '" + modelMarkers[g.marker].name +
                          "' (held by another contact phase on [" + formatDouble(g.start) + ", " + formatDouble(g.end) +
                          "] s) are on the same body, '" + modelMarkers[marker].body + "', and both down during [" +
                          formatDouble(from) + ", " + formatDouble(to) +
                          "] s: the two phases would hold that body twice (repeated constraints). Name both markers "
                          "in one phase for that interval (a rolling foot: heel, then heel and toe, then toe).");
    }
  }
}

bool ContactPhase::alreadyDown(const ProblemInfo& info, int marker) const {
  return heldAcross(info, marker, startTime(), true);
}

bool ContactPhase::staysDown(const ProblemInfo& info, int marker) const {
  return heldAcross(info, marker, endTime(), false);
}

bool ContactPhase::heldAcross(const ProblemInfo& info, int marker, double boundary, bool fromBefore) {
  for (const GroundContact& g : info.groundContacts) {
    const double meets = fromBefore ? g.end : g.start, beyond = fromBefore ? boundary - g.start : g.end - boundary;
    if (g.marker == marker && beyond > kPhaseTimeTolerance && std::abs(meets - boundary) <= kPhaseTimeTolerance)
      return true;
  }
  return false;
}

void ContactPhase::placeOnGroundPoints(const Model& model) {
  // Gauss-Newton on the unactuated coordinates (a floating base), the others at their default
  // values, so that the rows' markers sit at their ground points: the pose the generated guess
  // passes through during the phase. A guess only: it stops after a fixed number of steps.
  const int n = model.numCoordinates();
  std::vector<int> free;
  for (int i = 0; i < n; ++i)
    if (!model.coordinates()[i].actuated) free.push_back(i);
  if (free.empty()) return;
  auto data = model.createData();
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = model.coordinates()[i].defaultValue;
  const int m = numRows();
  Eigen::VectorXd r(m);
  Eigen::MatrixXd Jr(m, static_cast<int>(free.size())), markerJ;
  for (int step = 0; step < 30; ++step) {
    for (int k = 0; k < m; ++k) {
      const ContactRow& row = rows_[k];
      r[k] = model.markerPosition(*data, q, row.marker).dot(row.direction) - row.target;
      model.markerJacobian(*data, q, row.marker, markerJ);
      const Eigen::RowVectorXd along = row.direction.transpose() * markerJ;
      for (size_t j = 0; j < free.size(); ++j) Jr(k, static_cast<int>(j)) = along[free[j]];
    }
    if (r.norm() < 1e-12) break;
    const Eigen::VectorXd dq = Jr.completeOrthogonalDecomposition().solve(-r);
    for (size_t j = 0; j < free.size(); ++j) q[free[j]] += dq[static_cast<int>(j)];
  }
  for (double t : {startTime(), endTime()})
    for (int i : free) {
      TimePoint when;
      when.seconds = t;
      hints_.push_back({i, when, q[i]});
    }
}

void ContactPhase::guessHints(std::vector<GuessHint>& hints) const { hints.insert(hints.end(), hints_.begin(), hints_.end()); }

int ContactPhase::numOwnVariables() const { return static_cast<int>(markers.get().size()) * numNodes() * 3; }

void ContactPhase::ownVariableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  const double inf = std::numeric_limits<double>::infinity();
  lower = Eigen::VectorXd::Constant(numOwnVariables(), -inf);
  upper = Eigen::VectorXd::Constant(numOwnVariables(), inf);
  for (size_t m = 0; m < markers.get().size(); ++m)
    for (int j = 0; j < numNodes(); ++j) {
      lower[forceIndex(static_cast<int>(m), j, 1)] = 0;  // unilateral: the ground only pushes
      if (planar) lower[forceIndex(static_cast<int>(m), j, 2)] = upper[forceIndex(static_cast<int>(m), j, 2)] = 0;
    }
  // With zero_force_at_transitions, where a marker touches down or lifts off inside the problem
  // the force is zero: a force that jumped there would be felt by the replay as an impact.
  for (size_t m = 0; m < markers.get().size(); ++m)
    for (int j : {0, numNodes() - 1}) {
      if (!(j == 0 ? zeroAtStart_[m] : zeroAtEnd_[m])) continue;
      for (int axis = 0; axis < 3; ++axis)
        lower[forceIndex(static_cast<int>(m), j, axis)] = upper[forceIndex(static_cast<int>(m), j, axis)] = 0;
    }
}

Eigen::VectorXd ContactPhase::ownInitialGuess() const {
  // The model's weight shared by the markers: standing still on the ground.
  Eigen::VectorXd y = Eigen::VectorXd::Zero(numOwnVariables());
  // Zero at a touchdown or takeoff; with max_force_rate, ramped from and to there within it.
  for (size_t m = 0; m < markers.get().size(); ++m)
    for (int j = 0; j < numNodes(); ++j) {
      double f = weightPerMarker_;
      if (max_force_rate > 0 && zeroAtStart_[m]) f = std::min(f, max_force_rate * (nodes_[j] - startTime()));
      if (max_force_rate > 0 && zeroAtEnd_[m]) f = std::min(f, max_force_rate * (endTime() - nodes_[j]));
      if ((j == 0 && zeroAtStart_[m]) || (j == numNodes() - 1 && zeroAtEnd_[m])) f = 0;
      y[forceIndex(static_cast<int>(m), j, 1)] = f;
    }
  return y;
}

std::string ContactPhase::ownVariableName(int i) const {
  const int axis = i % 3, node = (i / 3) % numNodes(), m = i / 3 / numNodes();
  return markers.get().at(m) + " force_" + directionName(frame_.col(axis)) + " at t = " +
         formatDouble(nodes_.at(node)) + " s";
}

void ContactPhase::ownLinearConstraints(SparseRows& A, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  // |F_t| <= mu F_n per tangent as two rows F_t - mu F_n <= 0, -F_t - mu F_n <= 0 (F_n along up,
  // the force's components in the ground frame); in 3D the pyramid |F_t1|, |F_t2| <= mu F_n /
  // sqrt(2) lies inside the cone.
  // The same rows, and -F_n <= 0, on each control point of the interpolation between the nodes
  // (a combination of nodes).
  const double mu = planar ? friction_coefficient.get() : friction_coefficient.get() / std::sqrt(2.0);
  std::vector<Eigen::Triplet<double>> t;
  int row = 0;
  for (size_t m = 0; m < markers.get().size(); ++m)
    for (int j = 0; j < numNodes(); ++j)
      for (int axis : planar ? std::vector<int>{0} : std::vector<int>{0, 2})
        for (double sign : {1.0, -1.0}) {
          t.emplace_back(row, forceIndex(static_cast<int>(m), j, axis), sign);
          t.emplace_back(row, forceIndex(static_cast<int>(m), j, 1), -mu);
          ++row;
        }
  for (size_t m = 0; m < markers.get().size(); ++m)
    for (const auto& combination : controlPoints_) {
      for (const auto& [node, w] : combination) t.emplace_back(row, forceIndex(static_cast<int>(m), node, 1), -w);
      ++row;
      for (int axis : planar ? std::vector<int>{0} : std::vector<int>{0, 2})
        for (double sign : {1.0, -1.0}) {
          for (const auto& [node, w] : combination) {
            t.emplace_back(row, forceIndex(static_cast<int>(m), node, axis), sign * w);
            t.emplace_back(row, forceIndex(static_cast<int>(m), node, 1), -mu * w);
          }
          ++row;
        }
    }
  std::vector<double> rateBounds;
  if (max_force_rate > 0)
    for (size_t m = 0; m < markers.get().size(); ++m)
      for (int j = 0; j + 1 < numNodes(); ++j) {
        if (!(nodes_[j + 1] > nodes_[j] + kPhaseTimeTolerance)) continue;  // a boundary's two nodes: continuous_force's
        for (double sign : {1.0, -1.0}) {
          t.emplace_back(row, forceIndex(static_cast<int>(m), j + 1, 1), sign);
          t.emplace_back(row, forceIndex(static_cast<int>(m), j, 1), -sign);
          rateBounds.push_back(max_force_rate * (nodes_[j + 1] - nodes_[j]));
          ++row;
        }
      }
  A.resize(row, numOwnVariables());
  A.setFromTriplets(t.begin(), t.end());
  lower = Eigen::VectorXd::Constant(row, -std::numeric_limits<double>::infinity());
  upper = Eigen::VectorXd::Zero(row);
  // The rate rows are the last ones.
  upper.tail(static_cast<Eigen::Index>(rateBounds.size())) =
      Eigen::Map<const Eigen::VectorXd>(rateBounds.data(), static_cast<Eigen::Index>(rateBounds.size()));
}

std::vector<ForceContinuity> ContactPhase::forceContinuities() const {
  std::vector<ForceContinuity> out;
  if (!continuous_force) return out;
  std::vector<Eigen::Vector3d> directions{frame_.col(0), frame_.col(1)};
  if (!planar) directions.push_back(frame_.col(2));
  for (size_t m = 0; m < markerIndices_.size(); ++m)
    if (downBefore_[m]) out.push_back({markerIndices_[m], startTime(), startTime(), directions});
  return out;
}

int ContactPhase::nodeOfPoint(int point) const {
  const auto at = std::lower_bound(pointNodes_.begin(), pointNodes_.end(), std::make_pair(point, -1));
  return at != pointNodes_.end() && at->first == point ? at->second : -1;
}

std::vector<std::pair<int, double>> ContactPhase::nodeWeights(double time, Side side) const {
  std::vector<std::pair<int, double>> weights;
  if (interpolation_) {
    // As the motion's accelerations vary between the evaluation points; a point outside the
    // phase (where the force is zero) contributes nothing.
    for (const auto& [point, w] : interpolation_(time, side)) {
      const int node = nodeOfPoint(point);
      if (node >= 0) weights.emplace_back(node, w);
    }
    return weights;
  }
  // Piecewise linear in time between the force nodes.
  const auto upper = std::upper_bound(nodes_.begin(), nodes_.end(), time);
  const int j = std::clamp(static_cast<int>(upper - nodes_.begin()) - 1, 0, numNodes() - 2);
  const double w = std::clamp((time - nodes_[j]) / (nodes_[j + 1] - nodes_[j]), 0.0, 1.0);
  return {{j, 1 - w}, {j + 1, w}};
}

void ContactPhase::markerForces(double time, Side side, std::vector<MarkerForceMap>& forces) const {
  if (!appliesAt(time, side)) return;
  const std::vector<std::pair<int, double>> weights = nodeWeights(time, side);
  for (size_t m = 0; m < markerIndices_.size(); ++m) {
    MarkerForceMap f{markerIndices_[m], Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, numOwnVariables())};
    for (const auto& [node, w] : weights)
      for (int axis = 0; axis < 3; ++axis)  // the variables are components in the ground frame
        f.map.col(forceIndex(static_cast<int>(m), node, axis)) += w * frame_.col(axis);
    forces.push_back(std::move(f));
  }
}

void ContactPhase::shapeGuess(const GuessContext& context, GuessMotion& motion) const {
  const auto first = std::find_if(context.constraints.begin(), context.constraints.end(),
                                  [](const Constraint* c) { return dynamic_cast<const ContactPhase*>(c) != nullptr; });
  if (first != context.constraints.end() && *first == this) shapeGuessForFlight(context, motion);
}

void ContactPhase::fitOwnVariables(const GuessContext& context, const Trajectory& trajectory,
                                   Eigen::VectorXd& ownVariables) const {
  fitMarkerForcesToTrajectory(*this, context, trajectory, ownVariables);
}

}  // namespace spacetime
