#pragma once
#include "Core/Problem/Constraint.h"

namespace spacetime {

/// Values and/or speeds of chosen coordinates at one time: boundary conditions and via points.
/// Linear in the variables (the parameterization's maps at that time).
class PoseAtTime : public PointConstraint {
 public:
  std::string typeName() const override { return "PoseAtTime"; }
  Property<std::string> time{this, "time", "start", "When: 'start', 'end', or a time in seconds."};
  Property<std::vector<std::string>> coordinates{this, "coordinates", {}, "Which coordinates.", Required::Yes};
  Property<std::vector<double>> values{this, "values", {}, "Their values (rad or m), one each; empty: free."};
  Property<std::vector<double>> speeds{this, "speeds", {}, "Their speeds (rad/s or m/s), one each; empty: free."};

  void validate() const override;
  void initialize(const ProblemInfo& info) override;
  std::vector<TimePoint> times() const override { return {time_}; }
  int numRows() const override { return static_cast<int>(values.get().size() + speeds.get().size()); }
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const override;
  void jacobian(const PointState& point, PointJacobian& jacobian) const override;
  void sparsity(int numCoordinates, PointSparsity& sparsity) const override;
  std::string rowName(int row) const override;
  void guessHints(std::vector<GuessHint>& hints) const override;

 private:
  TimePoint time_;
  std::vector<int> indices_;
  std::vector<std::string> names_;
};

}  // namespace spacetime
