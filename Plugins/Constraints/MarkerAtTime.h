#pragma once
#include "Core/Problem/Constraint.h"

namespace spacetime {

/// A model marker at a given position in ground at one time: a task-space target (Witkin and
/// Kass 1988: "the lamp's base lands at the mark"). Rows: the marker's ground position along
/// each chosen axis, equal to the target. Nonlinear in q (forward kinematics); its Jacobian is
/// the model's marker Jacobian (analytic), and it depends on q alone.
///
/// Properties:
/// - `marker` (required): the marker's name (the .osim MarkerSet).
/// - `time`: when: "start", "end" (the default) or seconds (seconds need a fixed final time).
/// - `axes`: which ground axes to constrain, a subset of "x y z" in any order, each at most once
///   (default all three).
/// - `position` (required): the target, one number (m) per axis, in the order of `axes`.
class MarkerAtTime : public PointConstraint {
 public:
  std::string typeName() const override { return "MarkerAtTime"; }
  Property<std::string> marker{this, "marker", "", "The marker's name.", Required::Yes};
  Property<std::string> time{this, "time", "end", "When: 'start', 'end', or a time in seconds."};
  Property<std::vector<std::string>> axes{this, "axes", {"x", "y", "z"},
                                          "Ground axes to constrain: a subset of x y z."};
  Property<std::vector<double>> position{this, "position", {},
                                         "Target position in ground (m), one per axis in the order of <axes>.",
                                         Required::Yes};

  void validate() const override;
  void initialize(const ProblemInfo& info) override;
  std::vector<TimePoint> times() const override { return {time_}; }
  int numRows() const override { return static_cast<int>(axisIndex_.size()); }
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const override;
  void jacobian(const PointState& point, PointJacobian& jacobian) const override;
  void sparsity(int numCoordinates, PointSparsity& sparsity) const override;
  std::string rowName(int row) const override;

 private:
  TimePoint time_;
  int marker_ = -1;
  std::vector<int> axisIndex_;
};

}  // namespace spacetime
