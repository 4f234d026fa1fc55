// Setups/cartpole_swingup.xml, the underactuated swing-up: it solves from the generated guess;
// the pole, which has no actuator, feels no generalized force between the points either (the
// residual on the 1 ms grid is under 1 % of the weight); the pole ends balanced upright; and the
// replay verifies at the verifier's default tolerance, through the windows its instability
// chooses, where a replay without them diverges from the balance as an inverted pendulum does.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Tests/Support/Expectations.h"
#include "Tests/Support/ToolRuns.h"

namespace spacetime {
namespace {

SpacetimeTool::Result solveCartpole(const std::vector<std::pair<std::string, std::string>>& edits,
                                    const std::string& name) {
  const auto folder = test::freshTestFolder("spacetime_cartpole", name);
  std::ofstream(folder / "setup.xml") << test::editedSetup("cartpole_swingup", edits);
  auto tool = readSetup((folder / "setup.xml").string(), test::builtinRegistry());
  return tool->run((folder / "results").string());
}

TEST(CartpoleSwingup, BalancesThePoleUprightAndVerifiesAtTheDefaultTolerance) {
  const SpacetimeTool::Result r = solveCartpole({}, "shipped");
  ASSERT_EQ(r.solver.status, "Solve_Succeeded");
  const Trajectory& s = r.solution;
  const int last = s.numRows() - 1;
  EXPECT_NEAR(s.value(last, s.columnIndex("/jointset/hinge/theta/value")), M_PI / 2, 1e-6);
  EXPECT_NEAR(s.value(last, s.columnIndex("/jointset/rail/x/value")), 0, 1e-6);
  const double weight = 1.5 * 9.81;
  EXPECT_LT(r.soundness.maxUnactuatedResidual, 0.01 * weight);
  EXPECT_EQ(r.soundness.residualCoordinate, "/jointset/hinge/theta");
  ASSERT_TRUE(r.verified);
  EXPECT_DOUBLE_EQ(r.verification.maxCoordinateError, 1e-3);
  EXPECT_TRUE(r.verification.passed) << verificationSummaryLine(r.verification);
  EXPECT_FALSE(r.verification.restartTimes.empty());

  // Without the automatic windows the open-loop replay leaves the balance, and the verdict,
  // resting on the backward error, still passes: the report shows the amplification.
  const SpacetimeTool::Result whole = solveCartpole(
      {{"</constraints>", "</constraints>\n    <verifier><ForwardDynamicsVerifier name=\"replay\">"
                          "<max_amplification>0</max_amplification></ForwardDynamicsVerifier></verifier>"}},
      "no_windows");
  ASSERT_TRUE(whole.verified);
  EXPECT_TRUE(whole.verification.passed) << verificationSummaryLine(whole.verification);
  EXPECT_GT(whole.verification.maxError, 2e-3);  // twice the tolerance the windows hold
  EXPECT_GT(whole.verification.maxAmplification, 10);  // an inverted pendulum, open loop
  EXPECT_CONTAINS(verificationSummaryLine(whole.verification), "deviations amplified up to ");
}

}  // namespace
}  // namespace spacetime
