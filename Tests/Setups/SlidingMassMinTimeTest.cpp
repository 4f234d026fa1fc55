// Setups/sliding_mass_mintime.xml end to end through the tool: the bang-bang minimum time of a
// force-limited sliding mass (FinalTime, GeneralizedForceBounds, a free final time).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "Core/Component/Registry.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"
#include "Plugins/Parameterizations/PiecewiseLinear.h"

namespace spacetime {
namespace {

// The shipped setup, its parameterization replaced (without mesh refinement, which a replacement
// may not support) or its mesh set to `intervals` (0: as shipped).
SpacetimeTool::Result solve(std::unique_ptr<TrajectoryParameterization> replacement, const std::string& name,
                            int intervals = 0) {
  auto tool = readSetup(std::string(SPACETIME_SOURCE_DIR) + "/Setups/sliding_mass_mintime.xml", test::builtinRegistry());
  if (replacement) {
    tool->parameterization.set(std::move(replacement));
    tool->mesh_refinement.set(nullptr);
  }
  if (intervals > 0) dynamic_cast<HermiteSimpsonCollocation&>(tool->parameterization.get()).num_intervals = intervals;
  const auto folder = std::filesystem::temp_directory_path() /
                      ("spacetime_sliding_mass_mintime_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  SpacetimeTool::Result r = tool->run(folder.string());
  EXPECT_TRUE(std::filesystem::is_regular_file(folder / "solution.sto"));
  std::filesystem::remove_all(folder);
  return r;
}

TEST(SlidingMassMinTimeSetup, ReachesTheAnalyticBangBangMinimumTime) {
  const SpacetimeTool::Result r = solve(nullptr, "setup");
  ASSERT_TRUE(r.solver.success) << r.solver.status;
  EXPECT_EQ(r.refinement.status, "converged");
  EXPECT_NEAR(r.finalTime, 0.4, 0.4e-6);  // 2 sqrt(1 m / (50 N / 2 kg)), to a part in a million
  EXPECT_NEAR(r.solver.objective, r.finalTime, 1e-12);
  // Bang-bang: the force sits at its limits.
  const Eigen::VectorXd F = r.solution.column("/forceset/F");
  EXPECT_NEAR(F.maxCoeff(), 50, 1e-3);
  EXPECT_NEAR(F.minCoeff(), -50, 1e-3);
}

// On these meshes the switch at t = 0.2 s falls inside an interval, where the given mesh alone
// ends 1.5e-4 to 3e-4 s late.
TEST(SlidingMassMinTimeSetup, RefinementFindsTheSwitchOnOtherMeshes) {
  for (int intervals : {11, 15, 21}) {
    const SpacetimeTool::Result r = solve(nullptr, "mesh" + std::to_string(intervals), intervals);
    ASSERT_TRUE(r.solver.success) << intervals << ": " << r.solver.status;
    EXPECT_EQ(r.refinement.status, "converged") << intervals;
    ASSERT_GE(r.refinement.rounds.size(), 2u) << intervals;
    EXPECT_GT(r.refinement.rounds.front().objective - 0.4, 1e-4) << intervals;
    EXPECT_NEAR(r.finalTime, 0.4, 0.4e-6) << intervals;
    // The refined intervals cluster at the switch: each one shorter than the given mesh's lies
    // within one given interval of it, and a knot sits on it.
    const std::vector<double>& knots = r.refinement.knots;
    const double given = 0.4 / intervals;
    double nearest = 1;
    for (size_t k = 0; k + 1 < knots.size(); ++k) {
      nearest = std::min(nearest, std::abs(knots[k] - 0.2));
      if (knots[k + 1] - knots[k] < 0.9 * given)
        EXPECT_LT(std::max(std::abs(knots[k] - 0.2), std::abs(knots[k + 1] - 0.2)), given) << intervals;
    }
    EXPECT_LT(nearest, 1e-6) << intervals;
  }
}

TEST(SlidingMassMinTimeSetup, WithoutSwitchRefinementTheGivenMeshRoundsTheSwitchOff) {
  auto tool = readSetup(std::string(SPACETIME_SOURCE_DIR) + "/Setups/sliding_mass_mintime.xml", test::builtinRegistry());
  tool->mesh_refinement->refine_switches = false;
  const SpacetimeTool::Result r = tool->run();
  ASSERT_TRUE(r.solver.success) << r.solver.status;
  EXPECT_EQ(r.refinement.rounds.size(), 1u);
  EXPECT_GT(r.finalTime - 0.4, 1e-4);
}

TEST(SlidingMassMinTimeSetup, PiecewiseLinearReachesItsDiscreteOptimum) {
  // 40 intervals, 39 interior nodes: 19 at +25 m/s^2, one at 0, 19 at -25, so
  // tf = 40 / sqrt(25 * 380) (first-order mesh error against 0.4 s).
  auto mesh = std::make_unique<PiecewiseLinear>();
  mesh->num_intervals = 40;
  mesh->setName("mesh");
  const SpacetimeTool::Result r = solve(std::move(mesh), "piecewise_linear");
  ASSERT_TRUE(r.solver.success) << r.solver.status;
  EXPECT_NEAR(r.finalTime, 40 / std::sqrt(25.0 * 380.0), 1e-5);
}

}  // namespace
}  // namespace spacetime
