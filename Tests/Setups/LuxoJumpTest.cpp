// Setups/luxo_jump.xml end to end, the flagship: it solves to Ipopt
// success from the generated guess; the base ends at rest 0.4 m ahead (within 1 mm); at every
// output sample the contact forces are unilateral and inside the friction cone (mu = 0.8); no
// marker sinks more than 1 mm into the ground on the 1 ms grid of summary.json's soundness
// figures; in flight the unactuated base feels no force; between the points the law's residual is
// within 1% of the weight; the joints stay within their ranges; and the replay's error is within
// the verifier's default tolerance.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "Core/Component/Registry.h"
#include "Core/Model/Model.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"

namespace spacetime {
namespace {

TEST(LuxoJump, JumpsPointFourMetresAndLandsWithSoundContactForces) {
  auto tool = readSetup(std::string(SPACETIME_SOURCE_DIR) + "/Setups/luxo_jump.xml", test::builtinRegistry());
  const auto folder = std::filesystem::temp_directory_path() / ("spacetime_luxo_jump_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  const SpacetimeTool::Result r = tool->run(folder.string());
  std::filesystem::remove_all(folder);
  ASSERT_EQ(r.solver.status, "Solve_Succeeded");
  std::cout << "[ luxo_jump ] " << r.solver.iterations << " iterations, " << r.solver.seconds << " s, objective "
            << r.solver.objective << "\n";

  const Trajectory& s = r.solution;
  const int last = s.numRows() - 1;
  auto at = [&](int row, const std::string& column) { return s.value(row, s.columnIndex(column)); };
  EXPECT_NEAR(at(0, "/jointset/base_joint/base_tx/value"), 0.0, 1e-3);
  EXPECT_NEAR(at(last, "/jointset/base_joint/base_tx/value"), 0.4, 1e-3);
  EXPECT_NEAR(at(last, "/jointset/base_joint/base_ty/value"), 0.0, 1e-3);
  EXPECT_NEAR(at(last, "/jointset/base_joint/base_tx/speed"), 0.0, 1e-3);
  // The lamp leaves the ground: the base is well above it in mid-flight.
  double highest = 0;
  for (int row = 0; row <= last; ++row) highest = std::max(highest, at(row, "/jointset/base_joint/base_ty/value"));
  EXPECT_GT(highest, 0.05);

  const double mu = 0.8;
  int forces = 0;
  for (const std::string phase : {"takeoff", "landing"})
    for (const std::string marker : {"heel", "toe"})
      for (int row = 0; row <= last; ++row) {
        const std::string stem = "/contactset/" + phase + "/" + marker + "/force_";
        const double fx = at(row, stem + "x"), fy = at(row, stem + "y");
        EXPECT_GE(fy, -1e-8) << stem << " at t = " << s.times()[row];
        EXPECT_LE(std::abs(fx), mu * fy + 1e-8) << stem << " at t = " << s.times()[row];
        forces += fy > 0;
      }
  EXPECT_GT(forces, 40);  // the ground does carry the lamp

  // Within its joints' ranges at every sample (clamped in luxo.osim, so bounded by default): no
  // link swings through the next.
  const auto model = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/Models/luxo.osim");
  for (const CoordinateInfo& c : model->coordinates()) {
    if (!c.clamped) continue;
    for (int row = 0; row <= last; ++row) {
      EXPECT_GE(at(row, c.path + "/value"), c.rangeMin - 1e-6) << c.name << " at t = " << s.times()[row];
      EXPECT_LE(at(row, c.path + "/value"), c.rangeMax + 1e-6) << c.name << " at t = " << s.times()[row];
    }
  }

  EXPECT_TRUE(r.soundness.hasContact);
  EXPECT_LE(r.soundness.maxPenetration, 1e-3) << r.soundness.penetratingMarker << " at t = "
                                              << r.soundness.timeOfMaxPenetration;
  EXPECT_GE(r.soundness.minNormalForce, -1e-8);
  EXPECT_LE(r.soundness.maxFrictionConeRatio, mu + 1e-6);
  // In flight the base's generalized forces are zero at the output samples (the law holds there).
  for (int row = 0; row <= last; ++row) {
    if (s.times()[row] <= 0.4 + 1e-9 || s.times()[row] >= 0.8 - 1e-9) continue;
    for (const std::string c : {"base_rz", "base_tx", "base_ty"})
      EXPECT_NEAR(at(row, "/jointset/base_joint/" + c + "/generalized_force"), 0, 1e-6) << c << " at t = " << s.times()[row];
  }
  // Between the points the law holds to 1% of the lamp's weight (its mesh refinement's work),
  // and the replay holds at the verifier's default tolerance.
  EXPECT_LE(r.soundness.maxUnactuatedResidual, 0.01 * r.soundness.residualScale)
      << "at t = " << r.soundness.timeOfMaxUnactuatedResidual;
  EXPECT_TRUE(r.verified);
  EXPECT_TRUE(r.verification.passed) << verificationSummaryLine(r.verification);
  // The replay of the parameterization is within the verifier's default tolerance even before
  // the drift its backward error explains.
  EXPECT_LE(r.verification.maxError, ForwardDynamicsVerifier().max_coordinate_error.get());
}

}  // namespace
}  // namespace spacetime
