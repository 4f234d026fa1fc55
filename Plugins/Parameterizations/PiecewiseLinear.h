#pragma once
#include "Core/Problem/TrajectoryParameterization.h"

namespace spacetime {

/// Node values on a uniform mesh, with finite-difference derivatives: Witkin and Kass's (1988)
/// discretization of the spacetime particle.
///
/// Variables: q_i at nodes j = 0..N (node-major: x[j * n + i]). The physical law is evaluated at
/// the interior nodes j = 1..N-1, where q' is the central difference and q'' the second
/// difference (q_{j+1} - 2 q_j + q_{j-1}) / h^2; each interior node stands for one interval of
/// the quadrature (weight 1/N), which makes dt * sum_j |f_j|^2 the seed's objective exactly.
/// At the ends q' is one-sided: "at rest at t = 0" means q_1 = q_0, as in the seed. Between
/// nodes q is linear and q' the segment's slope. Objective error is O(h) (first order; observed
/// 1.00 on the double pendulum swing-up, Tests/Setups/DoublePendulumConvergenceTest.cpp).
class PiecewiseLinear : public TrajectoryParameterization {
 public:
  std::string typeName() const override { return "PiecewiseLinear"; }
  Property<int> num_intervals{this, "num_intervals", 20, "Number of mesh intervals N (at least 2)."};

  void validate() const override;
  void initialize(int numCoordinates) override;
  int numVariables() const override { return (num_intervals + 1) * n_; }
  std::vector<double> evaluationTimes() const override;
  std::vector<double> quadratureWeights() const override;
  KinematicMaps evaluationMaps(int k) const override;
  KinematicMaps mapsAt(double s, Side side) const override;
  Eigen::VectorXd fit(const std::function<Eigen::VectorXd(double s)>& q) const override;
  std::vector<double> outputTimes() const override;
  std::string fileKinematics() const override { return "central_differences"; }
  std::string variableName(int i) const override;
  int meshSize() const override { return num_intervals; }
  void setMeshSize(int intervals) override { num_intervals = intervals; }

 private:
  int n_ = 0;
};

}  // namespace spacetime
