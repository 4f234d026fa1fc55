#pragma once
#include "Core/Problem/Objective.h"

namespace spacetime {

/// Integral of weighted squared generalized forces, sum_i w_i tau_i^2, over chosen coordinates:
/// the spacetime particle's fuel (Witkin and Kass 1988) and the usual minimum-effort goal
/// (Moco's MocoControlGoal with controls = tau / optimal force, up to scaling). With
/// `normalize_by_limits`, each tau_i is divided by its actuator's peak torque, the larger of
/// |min_control| and |max_control| times optimal_force, so that joints of very different strength
/// count alike (the normalized effort of predictive gait studies); the weights multiply that.
/// Throws InputError when a coordinate named has no finite limit to normalize by.
class Effort : public Objective {
 public:
  std::string typeName() const override { return "Effort"; }
  Property<std::vector<std::string>> coordinates{
      this, "coordinates", {}, "Coordinates whose generalized force counts; empty: every actuated one."};
  Property<std::vector<double>> coordinate_weights{
      this, "coordinate_weights", {}, "A weight per coordinate (same order); empty: all 1."};
  Property<bool> normalize_by_limits{
      this, "normalize_by_limits", false,
      "Divide each generalized force by its actuator's peak torque (max |min_control|, |max_control| times optimal_force)."};

  void initialize(const ProblemInfo& info) override;
  double integrand(const PointState& point) const override;
  void integrandGradient(const PointState& point, PointJacobian& gradient) const override;
  /// Exact: 2 w_i on the tau_i diagonal, zero elsewhere.
  void integrandHessian(const PointState& point, Eigen::MatrixXd& hessian) const override;

 private:
  std::vector<int> indices_;
  std::vector<double> weights_;
};

}  // namespace spacetime
