// Setups/sliding_mass_mintime.xml end to end through the tool: the bang-bang minimum time of a
// force-limited sliding mass (FinalTime, GeneralizedForceBounds, a free final time).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "Core/Component/Registry.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Plugins/Parameterizations/PiecewiseLinear.h"

namespace spacetime {
namespace {

SpacetimeTool::Result solve(std::unique_ptr<TrajectoryParameterization> replacement, const std::string& name) {
  auto tool = readSetup(std::string(SPACETIME_SOURCE_DIR) + "/Setups/sliding_mass_mintime.xml", test::builtinRegistry());
  if (replacement) tool->parameterization.set(std::move(replacement));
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
  EXPECT_NEAR(r.finalTime, 0.4, 1e-5);  // 2 sqrt(1 m / (50 N / 2 kg))
  EXPECT_NEAR(r.solver.objective, r.finalTime, 1e-12);
  // Bang-bang: the force sits at its limits.
  const Eigen::VectorXd F = r.solution.column("/forceset/F");
  EXPECT_NEAR(F.maxCoeff(), 50, 1e-3);
  EXPECT_NEAR(F.minCoeff(), -50, 1e-3);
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
