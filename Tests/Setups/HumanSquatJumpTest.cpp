// Setups/human_squat_jump.xml end to end: from the generated guess it solves to Ipopt success
// and verifies; the squat starts at rest with the knees at 90 degrees and the feet on their
// standing points; the ground's impulse over the push gives the mass centre the vertical speed a
// 0.25 s rise to the apex needs (g 0.25 s); the apex is reached at rest; the torques stay within
// the model's limits and the joints within their ranges; the law holds between the points.
#include <gtest/gtest.h>

#include <cmath>

#include "Core/Component/Registry.h"
#include "Core/Model/Model.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Tests/Support/HumanSetupChecks.h"

namespace spacetime {
namespace {

TEST(HumanSquatJump, LeavesTheGroundFastEnoughToRiseToItsApexAtRestWithinTheTorqueLimits) {
  const SpacetimeTool::Result r = test::solveShippedSetup("human_squat_jump");
  ASSERT_EQ(r.solver.status, "Solve_Succeeded");

  const Trajectory& s = r.solution;
  const int last = s.numRows() - 1;
  auto at = [&](int row, const std::string& column) { return test::valueAt(s, row, column); };
  const auto model = test::human2d();
  const double mass = model->totalMass(), g = 9.81, takeoff = 0.35;
  EXPECT_NEAR(at(0, "/jointset/knee_r/knee_angle_r/value"), -M_PI / 2, 1e-6);
  EXPECT_NEAR(at(0, "/jointset/knee_l/knee_angle_l/value"), -M_PI / 2, 1e-6);
  for (const CoordinateInfo& c : model->coordinates()) {
    EXPECT_NEAR(at(last, c.path + "/speed"), 0, 1e-6) << c.name;  // the apex, at rest
    if (c.actuated) EXPECT_NEAR(at(0, c.path + "/speed"), 0, 1e-6) << c.name;
  }

  // The ground's impulse over the push, less the weight's: the mass centre's vertical momentum
  // at takeoff (trapezoids over the output samples, whose forces are quadratic between nodes).
  double impulse = 0, peak = 0;
  auto verticalForce = [&](int row) {
    double sum = 0;
    for (const std::string marker : {"heel_r", "toe_r", "heel_l", "toe_l"})
      sum += at(row, "/contactset/push_off/" + marker + "/force_y");
    return sum;
  };
  for (int row = 0; row < last; ++row) {
    const double t0 = s.times()[row], t1 = s.times()[row + 1];
    if (t1 > takeoff + 1e-9) break;
    impulse += 0.5 * (verticalForce(row) + verticalForce(row + 1) - 2 * mass * g) * (t1 - t0);
    peak = std::max(peak, verticalForce(row + 1));
  }
  const double takeoffSpeed = impulse / mass;
  std::cout << "[ human_squat_jump ] takeoff speed " << takeoffSpeed << " m/s, rise "
            << takeoffSpeed * takeoffSpeed / (2 * g) << " m, peak vertical force " << peak / (mass * g)
            << " body weights, " << r.solver.iterations << " iterations in the last solve\n";
  EXPECT_NEAR(takeoffSpeed, g * (0.6 - takeoff), 0.01 * g * (0.6 - takeoff));
  // In flight the feet are off the ground and carry nothing.
  for (int row = 0; row <= last; ++row)
    if (s.times()[row] > takeoff + 1e-9)
      EXPECT_EQ(verticalForce(row), 0) << "at t = " << s.times()[row];

  test::expectWithinTheModelsLimitsAndPhysical(*model, r);
}

}  // namespace
}  // namespace spacetime
