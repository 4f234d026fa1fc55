// Specification: Effort is sum_i w_i tau_i^2 over the chosen coordinates, with exact first and
// second derivatives (the Hessian 2 w_i on the tau diagonal); normalized by the actuators' peak
// torques when asked.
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

TEST(Effort, NormalizedByLimitsDividesEachForceByItsActuatorsPeakTorque) {
  // human2d's right knee: flexors 112.018 N m, extensors 209.873 N m; its ankle: 122.318 and
  // 42.4896 N m. The peak is the larger of the two.
  auto model = Model::load(test::modelPath("human2d.osim"));
  Effort effort;
  effort.coordinates = std::vector<std::string>{"knee_angle_r", "ankle_angle_r"};
  effort.coordinate_weights = std::vector<double>{2, 1};
  effort.normalize_by_limits = true;
  effort.initialize(ProblemInfo{*model, 0, 1, false});
  Eigen::VectorXd q = Eigen::VectorXd::Zero(9), qd = Eigen::VectorXd::Zero(9), qdd = Eigen::VectorXd::Zero(9);
  q[2] = 0.9;
  qdd[4] = 3;
  qdd[5] = -2;
  test::LocalPoint p(*model, q, qd, qdd);
  const double expected = 2 * std::pow(p.tau[4] / 209.873, 2) + std::pow(p.tau[5] / 122.318, 2);
  EXPECT_NEAR(effort.integrand(p.state()), expected, 1e-12);
  test::expectObjectiveDerivativesMatch(effort, p);
}

TEST(Effort, NormalizedByLimitsRefusesACoordinateWithoutFiniteLimits) {
  auto model = Model::load(test::modelPath("double_pendulum.osim"));  // actuators without limits
  Effort effort;
  effort.normalize_by_limits = true;
  try {
    effort.initialize(ProblemInfo{*model, 0, 1, false});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no finite actuator limit"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("normalize_by_limits"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spacetime
