// Specification of DeviationAccumulator (Core/Verification): a replay fails where it departs
// from the solution by more than the tolerance and the drift the motion explains.
#include <gtest/gtest.h>

#include <cmath>

#include "Core/Model/Model.h"
#include "Core/Verification/DeviationAccumulator.h"
#include "Tests/Core/Model/ModelTestSupport.h"

namespace spacetime {
namespace {

using test::shippedModel;

TEST(DeviationAccumulator, AnErrorBeyondTheToleranceAndTheExplainedDriftIsTheFirstExceedance) {
  const auto model = Model::load(shippedModel("block.osim"));
  const std::vector<double> times{0, 0.1, 0.2, 0.3};
  VerificationReport report;
  BackwardErrorScales scales{Eigen::VectorXd::Ones(1), {"1 N"}};
  DeviationAccumulator deviations(*model, 1e-3, times, scales, report);
  MotionSample solution;
  solution.q = solution.qd = solution.qdd = solution.tau = Eigen::VectorXd::Zero(1);
  const double errors[] = {0, 0.004, 0.006, 0.02};
  const double explained[] = {0, 0.004, 0.004, 0.004};
  for (int k = 0; k < 4; ++k)
    deviations.record(k, &errors[k], solution, Eigen::VectorXd::Constant(1, explained[k]), 1.5);
  deviations.finish(false);
  // At 0.1 s the error is what the motion explains; at 0.2 s it exceeds 0.001 + 0.004.
  EXPECT_EQ(report.firstCoordinate, 0);
  EXPECT_DOUBLE_EQ(report.firstTime, 0.2);
  EXPECT_DOUBLE_EQ(report.firstError, 0.006);
  EXPECT_DOUBLE_EQ(report.firstExplained, 0.004);
  EXPECT_DOUBLE_EQ(report.coordinates[0].maxError, 0.02);
  EXPECT_DOUBLE_EQ(report.coordinates[0].explainedAtMax, 0.004);
  EXPECT_DOUBLE_EQ(report.maxAmplification, 1.5);
  ASSERT_EQ(report.segments.size(), 1u);
  EXPECT_FALSE(report.segments[0].passed);
}

TEST(DeviationAccumulator, ABackwardErrorIsAShareOfItsCoordinatesScale) {
  // The particle's two coordinates with scales given by hand (5 N and 9.81 N): the largest share
  // wins, not the largest force.
  const auto model = Model::load(shippedModel("particle.osim"));
  BackwardErrorScales scales{Eigen::Vector2d(5, 9.81), {"the largest actuated force", "the weight M g"}};
  VerificationReport report;
  Eigen::VectorXd lacking;
  recordBackwardError(*model, Eigen::Vector2d(1.5, 0.9), Eigen::Vector2d(1.0, 0.9), 0.2, scales, report, lacking);
  // Both particle coordinates are actuated: each lacks needed - tau, over its scale.
  EXPECT_NEAR(lacking[0], 0.1, 1e-12);
  EXPECT_NEAR(lacking[1], 0.0, 1e-12);
  EXPECT_EQ(report.backwardErrorCoordinate, 0);
  EXPECT_DOUBLE_EQ(report.maxBackwardError, 0.5);
  EXPECT_DOUBLE_EQ(report.backwardErrorScale, 5);
  EXPECT_EQ(report.backwardErrorScaleName, "the largest actuated force");
  recordBackwardError(*model, Eigen::Vector2d(1.0, 2.9), Eigen::Vector2d(1.0, 0.9), 0.3, scales, report, lacking);
  EXPECT_EQ(report.backwardErrorCoordinate, 1);  // 2 / 9.81 = 20% beats 10%
  EXPECT_DOUBLE_EQ(report.timeOfMaxBackwardError, 0.3);
  EXPECT_EQ(report.backwardErrorScaleName, "the weight M g");
}

}  // namespace
}  // namespace spacetime
