#include "Plugins/Contact/ContactPhase.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Core/Common/Text.h"
#include "Core/Model/Model.h"
#include "Plugins/Contact/MarkerNames.h"

namespace spacetime {

namespace {
constexpr double kTimeTolerance = 1e-9;  // points on an interval's ends belong to it

}  // namespace

void ContactPhase::validate() const {
  if (!(time_interval.get()[1] > time_interval.get()[0]))
    throw time_interval.error("the end of the contact must come after its start");
  if (!(friction_coefficient >= 0)) throw friction_coefficient.error("expected a non-negative number");
  if (num_force_intervals < 0) throw num_force_intervals.error("expected 0 (a node per evaluation point) or more");
  if (!ground_points.get().empty() && ground_points.get().size() != 2 * markers.get().size())
    throw ground_points.error("expected 2 numbers (x z) per marker, " + std::to_string(2 * markers.get().size()) +
                              " in all, got " + std::to_string(ground_points.get().size()));
}

void ContactPhase::initialize(const ProblemInfo& info) {
  validate();
  markerIndices_ = resolveMarkers(info.model, markers);
  if (startTime() < info.initialTime - kTimeTolerance || endTime() > info.finalTime + kTimeTolerance)
    throw time_interval.error("the contact [" + formatDouble(startTime()) + ", " + formatDouble(endTime()) +
                              "] s lies outside the problem's time range [" + formatDouble(info.initialTime) + ", " +
                              formatDouble(info.finalTime) + "]");
  nodes_.clear();
  if (num_force_intervals > 0) {
    for (int j = 0; j <= num_force_intervals; ++j)
      nodes_.push_back(startTime() + (endTime() - startTime()) * j / num_force_intervals);
  } else {
    for (double t : info.evaluationTimes)
      if (appliesAt(t) && (nodes_.empty() || t > nodes_.back() + kTimeTolerance)) nodes_.push_back(t);
    if (nodes_.size() < 2) nodes_ = {startTime(), endTime()};
  }
  rows_.clear();
  std::vector<std::string> bodies;
  for (size_t m = 0; m < markerIndices_.size(); ++m) {
    const std::string& body = info.model.markers()[markerIndices_[m]].body;
    const bool first = std::find(bodies.begin(), bodies.end(), body) == bodies.end();
    bodies.push_back(body);
    rows_.push_back({static_cast<int>(m), 1});
    if (!first) continue;
    rows_.push_back({static_cast<int>(m), 0});
    if (!planar) rows_.push_back({static_cast<int>(m), 2});
  }
  weightPerMarker_ = info.model.totalMass() * info.model.gravity().norm() / static_cast<double>(markerIndices_.size());
}

bool ContactPhase::appliesAt(double time) const {
  return time >= startTime() - kTimeTolerance && time <= endTime() + kTimeTolerance;
}

int ContactPhase::numRows() const { return static_cast<int>(rows_.size()); }

void ContactPhase::bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower = Eigen::VectorXd::Zero(numRows());
  if (!freeGroundPoints())
    for (size_t r = 0; r < rows_.size(); ++r)
      if (rows_[r].axis != 1) lower[static_cast<int>(r)] = ground_points.get()[2 * rows_[r].marker + (rows_[r].axis == 2)];
  upper = lower;
}

// A height row is the marker's y; a tangential row its x (or z): its position at the ground
// point, or, for a free ground point, its speed (no slip).
void ContactPhase::evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const {
  for (size_t r = 0; r < rows_.size(); ++r) {
    const int marker = markerIndices_[rows_[r].marker];
    const int axis = rows_[r].axis;
    const bool speed = axis != 1 && freeGroundPoints();
    values[static_cast<int>(r)] = speed ? point.model.markerVelocity(point.data, point.q, point.qd, marker)[axis]
                                        : point.model.markerPosition(point.data, point.q, marker)[axis];
  }
}

void ContactPhase::jacobian(const PointState& point, PointJacobian& J) const {
  const int n = static_cast<int>(point.q.size());
  J.resize(numRows(), n);
  Eigen::MatrixXd markerJ;
  for (size_t r = 0; r < rows_.size(); ++r) {
    const int row = static_cast<int>(r);
    const int marker = markerIndices_[rows_[r].marker];
    const int axis = rows_[r].axis;
    point.model.markerJacobian(point.data, point.q, marker, markerJ);
    if (axis == 1 || !freeGroundPoints()) {
      J.q.row(row) = markerJ.row(axis);
      continue;
    }
    // Marker speed v = J(q) q': d v / d q' = J; d v / d q by central differences of v.
    J.qd.row(row) = markerJ.row(axis);
    Eigen::VectorXd q = point.q;
    for (int i = 0; i < n; ++i) {
      const double h = 6e-6 * std::max(1.0, std::abs(q[i]));
      q[i] = point.q[i] + h;
      const double plus = point.model.markerVelocity(point.data, q, point.qd, marker)[axis];
      q[i] = point.q[i] - h;
      const double minus = point.model.markerVelocity(point.data, q, point.qd, marker)[axis];
      q[i] = point.q[i];
      J.q(row, i) = (plus - minus) / (2 * h);
    }
  }
}

void ContactPhase::sparsity(int n, PointSparsity& s) const {
  s.fill(numRows(), n, true, false, false, false);
  if (freeGroundPoints())
    for (size_t r = 0; r < rows_.size(); ++r)
      if (rows_[r].axis != 1) s.qd.row(static_cast<int>(r)).setConstant(true);
}

std::string ContactPhase::rowName(int row) const {
  const Row& r = rows_.at(row);
  const std::string& marker = markers.get().at(r.marker);
  if (r.axis == 1) return marker + " height";
  return marker + (freeGroundPoints() ? " speed along " : " position along ") + (r.axis == 0 ? "x" : "z");
}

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
}

Eigen::VectorXd ContactPhase::ownInitialGuess() const {
  // The model's weight shared by the markers: standing still on the ground.
  Eigen::VectorXd y = Eigen::VectorXd::Zero(numOwnVariables());
  for (size_t m = 0; m < markers.get().size(); ++m)
    for (int j = 0; j < numNodes(); ++j) y[forceIndex(static_cast<int>(m), j, 1)] = weightPerMarker_;
  return y;
}

std::string ContactPhase::ownVariableName(int i) const {
  const int axis = i % 3, node = (i / 3) % numNodes(), m = i / 3 / numNodes();
  return markers.get().at(m) + " force_" + "xyz"[axis] + " at t = " + formatDouble(nodes_.at(node)) + " s";
}

void ContactPhase::ownLinearConstraints(SparseRows& A, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  // |F_t| <= mu F_y per tangential axis as two rows F_t - mu F_y <= 0, -F_t - mu F_y <= 0; in 3D
  // the pyramid |F_x|, |F_z| <= mu F_y / sqrt(2) lies inside the cone.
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
  A.resize(row, numOwnVariables());
  A.setFromTriplets(t.begin(), t.end());
  lower = Eigen::VectorXd::Constant(row, -std::numeric_limits<double>::infinity());
  upper = Eigen::VectorXd::Zero(row);
}

void ContactPhase::markerForces(double time, std::vector<MarkerForceMap>& forces) const {
  if (!appliesAt(time)) return;
  // Piecewise linear in time between the force nodes.
  const auto upper = std::upper_bound(nodes_.begin(), nodes_.end(), time);
  const int j = std::clamp(static_cast<int>(upper - nodes_.begin()) - 1, 0, numNodes() - 2);
  const double w = std::clamp((time - nodes_[j]) / (nodes_[j + 1] - nodes_[j]), 0.0, 1.0);
  for (size_t m = 0; m < markerIndices_.size(); ++m) {
    MarkerForceMap f{markerIndices_[m], Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, numOwnVariables())};
    for (int axis = 0; axis < 3; ++axis) {
      f.map(axis, forceIndex(static_cast<int>(m), j, axis)) += 1 - w;
      f.map(axis, forceIndex(static_cast<int>(m), j + 1, axis)) += w;
    }
    forces.push_back(std::move(f));
  }
}

}  // namespace spacetime
