#pragma once
#include "Core/Problem/Objective.h"

namespace spacetime {

/// Integral of the squared torque that joint springs do not supply:
///     sum_j (tau_j + k_j (q_j - r_j))^2
/// over chosen coordinates j, with stiffness k_j and rest value r_j. A spring at coordinate j
/// supplies -k_j (q_j - r_j), so tau_j + k_j (q_j - r_j) is what the "muscle" must add. This is
/// the performance metric of Luxo Jr. in Witkin and Kass (1988), "Spacetime Constraints",
/// SIGGRAPH, section 4 (muscle power beyond what springs at the joints would give for free).
/// With every k_j = 0 it is Effort with unit weights.
///
/// Properties:
/// - `coordinates` (required): the coordinates (names or paths), each at most once.
/// - `stiffness` (required): k_j >= 0, one per coordinate, in N m/rad (rotational) or N/m.
/// - `rest_values` (required): r_j, one per coordinate, in rad or m.
class JointSpringEffort : public Objective {
 public:
  std::string typeName() const override { return "JointSpringEffort"; }
  Property<std::vector<std::string>> coordinates{this, "coordinates", {}, "Coordinates with a joint spring.",
                                                 Required::Yes};
  Property<std::vector<double>> stiffness{
      this, "stiffness", {}, "Spring stiffness k >= 0 per coordinate (N m/rad or N/m), same order.", Required::Yes};
  Property<std::vector<double>> rest_values{
      this, "rest_values", {}, "Spring rest value per coordinate (rad or m), same order.", Required::Yes};

  void validate() const override;
  void initialize(const ProblemInfo& info) override;
  double integrand(const PointState& point) const override;
  void integrandGradient(const PointState& point, PointJacobian& gradient) const override;
  void integrandHessian(const PointState& point, Eigen::MatrixXd& hessian) const override;

 private:
  std::vector<int> indices_;
};

}  // namespace spacetime
