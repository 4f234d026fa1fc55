#include "Core/Problem/VariableLayout.h"

#include <limits>

namespace spacetime {

VariableLayout::VariableLayout(int numTrajectoryVariables, bool freeFinalTime,
                               const std::vector<Constraint*>& constraints, ForceVariableCoordinates forceVariables)
    : numTrajectoryVariables_(numTrajectoryVariables),
      freeFinalTime_(freeFinalTime),
      numVariables_(numTrajectoryVariables + (freeFinalTime ? 1 : 0)),
      constraints_(constraints),
      forces_(std::move(forceVariables)) {
  for (Constraint* c : constraints_) {
    ownFirst_.push_back(numVariables_);
    const ForceVariables* own = c->forceVariables();
    owned_.push_back(own && own->numOwnVariables() > 0 ? own : nullptr);
    if (!owned_.back()) continue;
    numVariables_ += own->numOwnVariables();
    if (freeFinalTime_)
      throw c->error("a constraint with variables of its own needs a fixed final time (its variables are laid out "
                     "over times in seconds)");
  }
  forceFirst_ = numVariables_;
  numVariables_ += forces_.numPoints * static_cast<int>(forces_.coordinates.size());
}

void VariableLayout::bounds(const ProblemTimeSettings& times, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  const double inf = std::numeric_limits<double>::infinity();
  lower = Eigen::VectorXd::Constant(numVariables_, -inf);
  upper = Eigen::VectorXd::Constant(numVariables_, inf);
  if (freeFinalTime_) {
    lower[finalTimeIndex()] = times.finalTimeLower;
    upper[finalTimeIndex()] = times.finalTimeUpper;
  }
  Eigen::VectorXd l, u;
  for (size_t ci = 0; ci < constraints_.size(); ++ci) {
    if (!owned_[ci]) continue;
    const int m = owned_[ci]->numOwnVariables();
    owned_[ci]->ownVariableBounds(l, u);
    lower.segment(ownFirst_[ci], m) = l;
    upper.segment(ownFirst_[ci], m) = u;
  }
}

std::string VariableLayout::name(int i, const TrajectoryParameterization& parameterization) const {
  if (i == finalTimeIndex() && freeFinalTime_) return "final time";
  for (size_t ci = 0; ci < constraints_.size(); ++ci) {
    const int m = owned_[ci] ? owned_[ci]->numOwnVariables() : 0;
    if (m > 0 && i >= ownFirst_[ci] && i < ownFirst_[ci] + m)
      return constraints_[ci]->typeName() + " '" + constraints_[ci]->name() + "': " +
             owned_[ci]->ownVariableName(i - ownFirst_[ci]);
  }
  if (i >= forceFirst_ && !forces_.coordinates.empty()) {
    const int na = static_cast<int>(forces_.coordinates.size());
    return "generalized force of " + forces_.names[(i - forceFirst_) % na] + " at evaluation point " +
           std::to_string((i - forceFirst_) / na);
  }
  return parameterization.variableName(i);
}

}  // namespace spacetime
