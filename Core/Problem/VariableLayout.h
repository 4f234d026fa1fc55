#pragma once
/// @file Where each part of the decision vector lives.
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "Core/Problem/Constraint.h"
#include "Core/Problem/TrajectoryParameterization.h"
#include "Core/Problem/TranscriptionTimes.h"

namespace spacetime {

/// The actuated coordinates whose generalized forces are variables at every evaluation point
/// (TranscriptionOptions::actuatorForceVariables): none by default.
struct ForceVariableCoordinates {
  std::vector<int> coordinates;   ///< increasing
  std::vector<std::string> names;  ///< theirs
  int numPoints = 0;               ///< the evaluation points that carry them
};

/// The decision vector: the parameterization's variables, then tf when it is free, then each
/// constraint's own variables in constraint order, then the force variables point by point.
class VariableLayout {
 public:
  VariableLayout() = default;
  /// Throws the constraint's InputError when a constraint has variables of its own and the final
  /// time is free (its variables are laid out over times in seconds).
  VariableLayout(int numTrajectoryVariables, bool freeFinalTime, const std::vector<Constraint*>& constraints,
                 ForceVariableCoordinates forceVariables = {});

  int numVariables() const { return numVariables_; }
  int numTrajectoryVariables() const { return numTrajectoryVariables_; }
  bool freeFinalTime() const { return freeFinalTime_; }
  /// The final time's index (valid when it is free): right after the trajectory's variables.
  int finalTimeIndex() const { return numTrajectoryVariables_; }
  /// Constraint ci's first own variable.
  int ownFirst(size_t ci) const { return ownFirst_[ci]; }
  /// Constraint ci's variables of its own, or nullptr when it has none (or zero of them).
  const ForceVariables* ownVariables(size_t ci) const { return owned_[ci]; }
  /// The coordinates whose forces are variables (empty: none).
  const std::vector<int>& forceVariableCoordinates() const { return forces_.coordinates; }
  /// The force variable of forceVariableCoordinates()[a] at evaluation point k.
  int forceVariableIndex(int k, int a) const {
    return forceFirst_ + k * static_cast<int>(forces_.coordinates.size()) + a;
  }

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
  ForceVariableCoordinates forces_;
  int forceFirst_ = 0;
};

}  // namespace spacetime
