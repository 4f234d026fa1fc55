// Setups/sliding_mass_mintime.xml end to end through the tool: the bang-bang minimum time of a
// force-limited sliding mass (FinalTime, GeneralizedForceBounds, a free final time).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "Core/Component/Registry.h"
#include "Core/Tool/SpacetimeTool.h"

namespace spacetime {
namespace {

TEST(SlidingMassMinTimeSetup, SolvesToTheDiscreteBangBangOptimum) {
  Registry registry;
  registerCoreComponents(registry);
  registry.loadBuiltins();
  auto tool = readSetup(std::string(SPACETIME_SOURCE_DIR) + "/Setups/sliding_mass_mintime.xml", registry);
  const auto folder = std::filesystem::temp_directory_path() /
                      ("spacetime_sliding_mass_mintime_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  const SpacetimeTool::Result r = tool->run(folder.string());
  ASSERT_TRUE(r.solver.success) << r.solver.status;
  // 40 intervals: tf = 40 / sqrt(25 * 380) (see the setup's comment); continuous optimum 0.4 s.
  EXPECT_NEAR(r.finalTime, 40 / std::sqrt(25.0 * 380.0), 1e-5);
  EXPECT_NEAR(r.solver.objective, r.finalTime, 1e-12);
  EXPECT_TRUE(std::filesystem::is_regular_file(folder / "solution.sto"));
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace spacetime
