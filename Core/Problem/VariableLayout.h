#pragma once
/// @file Where each part of the decision vector lives.
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "Core/Problem/Constraint.h"
#include "Core/Problem/TrajectoryParameterization.h"
#include "Core/Problem/TranscriptionTimes.h"

namespace spacetime {

/// The decision vector: the parameterization's variables, then tf when it is free, then each
/// constraint's own variables in constraint order.
class VariableLayout {
 public:
  VariableLayout() = default;
  /// Throws the constraint's InputError when a constraint has variables of its own and the final
  /// time is free (its variables are laid out over times in seconds).
  VariableLayout(int numTrajectoryVariables, bool freeFinalTime, const std::vector<Constraint*>& constraints);

  int numVariables() const { return numVariables_; }
  int numTrajectoryVariables() const { return numTrajectoryVariables_; }
  bool freeFinalTime() const { return freeFinalTime_; }
  /// The final time's index (valid when it is free): right after the trajectory's variables.
  int finalTimeIndex() const { return numTrajectoryVariables_; }
  /// Constraint ci's first own variable.
  int ownFirst(size_t ci) const { return ownFirst_[ci]; }
  /// Constraint ci's variables of its own, or nullptr when it has none (or zero of them).
  const ForceVariables* ownVariables(size_t ci) const { return owned_[ci]; }

  /// No bounds on the trajectory's variables, tf's bounds, the constraints' own bounds.
  void bounds(const ProblemTimeSettings& times, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;
  /// "final time", a constraint's name for its variable, or the parameterization's name.
  std::string name(int i, const TrajectoryParameterization& parameterization) const;

 private:
  int numTrajectoryVariables_ = 0;
  bool freeFinalTime_ = false;
  int numVariables_ = 0;
  std::vector<Constraint*> constraints_;
  std::vector<int> ownFirst_;  // per constraint
  std::vector<const ForceVariables*> owned_;  // per constraint
};

}  // namespace spacetime
