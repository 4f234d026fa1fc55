#pragma once
#include "Core/Problem/Objective.h"

namespace spacetime {

/// A smoothness regularizer: the integral of the squared rate of change of the generalized forces
/// ("force_rate", integral of |d tau / dt|^2) or of the accelerations ("jerk", integral of
/// |d q'' / dt|^2) of chosen coordinates, as a sum over adjacent evaluation points of
/// |x_b - x_a|^2 / (t_b - t_a) (the difference quotient's square times dt). Small weights of it
/// remove the chatter that effort goals leave in underdetermined forces (cf. the force-rate
/// regularization of Moco's MocoControlGoal derivatives; Witkin and Kass 1988 used smoothness of
/// the motion itself).
class SmoothnessRegularizer : public Objective {
 public:
  std::string typeName() const override { return "SmoothnessRegularizer"; }
  Property<std::string> quantity{this, "quantity", "force_rate", "force_rate (d tau/dt) or jerk (d q''/dt)."};
  Property<std::vector<std::string>> coordinates{
      this, "coordinates", {}, "Which coordinates; empty: every actuated one (force_rate) or every one (jerk)."};

  void initialize(const ProblemInfo& info) override;
  bool hasIntegral() const override { return false; }
  bool hasPairs() const override { return true; }
  PairInputs pairInputs() const override { return {false, false, !forceRate(), forceRate()}; }
  double pairCost(const PointState& a, const PointState& b, double dt) const override;
  void pairGradient(const PointState& a, const PointState& b, double dt, PointJacobian& gradientA,
                    PointJacobian& gradientB, double& gradientDt) const override;
  void pairHessian(const PointState& a, const PointState& b, double dt, Eigen::MatrixXd& hessian) const override;

 private:
  bool forceRate() const { return quantity.get() == "force_rate"; }
  const Eigen::VectorXd& of(const PointState& p) const { return forceRate() ? p.tau : p.qdd; }
  std::vector<int> indices_;
};

}  // namespace spacetime
