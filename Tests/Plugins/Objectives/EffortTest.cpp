// Specification: Effort is sum_i w_i tau_i^2 over the chosen coordinates, with exact first and
// second derivatives (the Hessian 2 w_i on the tau diagonal).
#include "Plugins/Objectives/Effort.h"

#include <gtest/gtest.h>

#include "Core/Problem/ProblemInfo.h"
#include "Tests/Plugins/TermTestSupport.h"

namespace spacetime {
namespace {

TEST(Effort, IsTheWeightedSquaredGeneralizedForceWithItsExactDerivatives) {
  auto model = Model::load(test::modelPath("double_pendulum.osim"));
  Effort effort;
  effort.coordinates = std::vector<std::string>{"q2"};
  effort.coordinate_weights = std::vector<double>{3};
  effort.initialize(ProblemInfo{*model, 0, 1, false});
  test::LocalPoint p(*model, Eigen::Vector2d(0.5, -1.1), Eigen::Vector2d(0.3, -0.4), Eigen::Vector2d(1.2, 0.7));
  EXPECT_NEAR(effort.integrand(p.state()), 3 * p.tau[1] * p.tau[1], 1e-12);
  test::expectObjectiveDerivativesMatch(effort, p);
  Eigen::MatrixXd H;
  effort.integrandHessian(p.state(), H);
  EXPECT_EQ(H(7, 7), 6);  // (q, qd, qdd, tau): tau_2 is input 3n + 1
  EXPECT_EQ(H.cwiseAbs().sum(), 6);
}

}  // namespace
}  // namespace spacetime
