#pragma once
#include <string>
#include <vector>

#include "Core/Problem/Constraint.h"

namespace spacetime {

/// The rows that hold the actuated coordinates' force variables to the motion's inverse
/// dynamics, tau_j - ID_j(q, q', q'', F) = 0 at every evaluation point, where the transcription
/// makes those forces variables (TranscriptionOptions::actuatorForceVariables). The objective and
/// the force bounds then read tau_j as a variable: a least-effort objective becomes a convex
/// quadratic, and the dynamics' nonlinearity sits in these rows, which Newton's method
/// linearizes (the lifted Newton method: Albersmeyer and Diehl 2010, SIAM J. Optim. 20(3)).
///
/// The transcription builds and binds it; it is not a setup component. One row per actuated
/// coordinate, in coordinate order; each is linear in tau and in inverse dynamics, whose own
/// curvature the Hessian adds with these rows' multipliers (DynamicsCurvature.h).
///
/// Properties: none (besides `name`).
class ActuatorForceDefinition : public PathConstraint {
 public:
  /// `coordinates`: the coordinates whose forces are variables, increasing.
  explicit ActuatorForceDefinition(std::vector<int> coordinates);
  std::string typeName() const override { return "ActuatorForceDefinition"; }

  void initialize(const ProblemInfo& info) override;
  int numRows() const override { return static_cast<int>(coordinates_.size()); }
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  /// Throws Error at a point whose tau is inverse dynamics (PointState::inverseDynamics null).
  void evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const override;
  void jacobian(const PointState& point, PointJacobian& jacobian) const override;
  /// Zero: linear in tau and in inverse dynamics.
  void hessian(const PointState& point, const Eigen::VectorXd& multipliers, Eigen::MatrixXd& hessian) const override;
  void sparsity(int numCoordinates, PointSparsity& sparsity) const override;
  std::string rowName(int row) const override;

 private:
  std::vector<int> coordinates_;
  std::vector<std::string> names_;
};

}  // namespace spacetime
