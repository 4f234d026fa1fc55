#include "Plugins/Constraints/Periodicity.h"

#include <algorithm>

#include "Core/Model/Model.h"
#include "Core/Problem/CoordinateNames.h"
#include "Plugins/Contact/GroundFrame.h"

namespace spacetime {

void Periodicity::initialize(const ProblemInfo& info) {
  indices_ = resolveCoordinates(info.model, coordinates);
  if (indices_.empty()) throw coordinates.error("expected at least one coordinate name");
  if (!values && !speeds) throw error("set <values> or <speeds> (or both) to true");
  if (!value_offsets.get().empty() && value_offsets.get().size() != indices_.size())
    throw value_offsets.error("expected " + std::to_string(indices_.size()) + " offsets (one per coordinate), got " +
                              std::to_string(value_offsets.get().size()));
  forceRows_.clear();
  if (!contact_forces) return;
  const Eigen::Matrix3d frame = groundFrame(info.model.up());
  for (const GroundContact& g : info.groundContacts) {
    const bool listed = std::any_of(forceRows_.begin(), forceRows_.end(),
                                    [&](const ForceContinuity& c) { return c.marker == g.marker; });
    if (!listed) forceRows_.push_back({g.marker, info.finalTime, info.initialTime, {frame.col(0), frame.col(1), frame.col(2)}});
  }
}

std::vector<ForceContinuity> Periodicity::forceContinuities() const {
  // Asked once the problem knows its ground contacts (after the constraints' last initialize).
  if (contact_forces && forceRows_.empty())
    throw contact_forces.error("no contact phase holds a marker on the ground: there is no contact force to repeat");
  return forceRows_;
}

void Periodicity::shapeGuess(const GuessContext&, GuessMotion& motion) const {
  if (!values) return;
  std::vector<std::pair<int, double>> ramps;  // (coordinate, advance still missing)
  const Eigen::VectorXd start = motion(0), end = motion(1);
  for (size_t j = 0; j < value_offsets.get().size(); ++j) {
    if (value_offsets.get()[j] == 0) continue;  // a coordinate that returns keeps its guess
    const int i = indices_[j];
    const double missing = value_offsets.get()[j] - (end[i] - start[i]);
    if (missing != 0) ramps.emplace_back(i, missing);
  }
  if (ramps.empty()) return;
  motion = [previous = motion, ramps](double s) {
    Eigen::VectorXd q = previous(s);
    for (const auto& [i, missing] : ramps) q[i] += s * missing;
    return q;
  };
}

std::vector<TimePoint> Periodicity::times() const {
  return {TimePoint{TimePoint::Kind::Start, 0}, TimePoint{TimePoint::Kind::End, 0}};
}

int Periodicity::numRows() const {
  return static_cast<int>(coordinates.get().size()) * ((values ? 1 : 0) + (speeds ? 1 : 0));
}

void Periodicity::bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower = Eigen::VectorXd::Zero(numRows());
  if (values)
    for (size_t j = 0; j < value_offsets.get().size(); ++j) lower[static_cast<int>(j)] = value_offsets.get()[j];
  upper = lower;
}

void Periodicity::evaluate(const std::vector<PointState>& points, Eigen::Ref<Eigen::VectorXd> out) const {
  const PointState& start = points.at(0);
  const PointState& end = points.at(1);
  int r = 0;
  if (values)
    for (int i : indices_) out[r++] = end.q[i] - start.q[i];
  if (speeds)
    for (int i : indices_) out[r++] = end.qd[i] - start.qd[i];
}

void Periodicity::jacobian(const std::vector<PointState>& points, std::vector<PointJacobian>& J) const {
  const int n = static_cast<int>(points.at(0).q.size());
  J.assign(2, PointJacobian{});
  J[0].resize(numRows(), n);
  J[1].resize(numRows(), n);
  int r = 0;
  if (values)
    for (int i : indices_) {
      J[0].q(r, i) = -1;
      J[1].q(r++, i) = 1;
    }
  if (speeds)
    for (int i : indices_) {
      J[0].qd(r, i) = -1;
      J[1].qd(r++, i) = 1;
    }
}

void Periodicity::sparsity(int n, PointSparsity& s) const {
  s.fill(numRows(), n, false, false, false, false);
  int r = 0;
  if (values)
    for (int i : indices_) s.q(r++, i) = true;
  if (speeds)
    for (int i : indices_) s.qd(r++, i) = true;
}

std::string Periodicity::rowName(int row) const {
  const int n = static_cast<int>(coordinates.get().size());
  if (values) {
    if (row < n) return coordinates.get()[row] + " value, end minus start";
    row -= n;
  }
  return coordinates.get().at(row) + " speed, end minus start";
}

}  // namespace spacetime
