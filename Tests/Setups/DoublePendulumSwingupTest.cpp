// Setups/double_pendulum_swingup.xml against its known converged optimum, 542.50 (+-0.05%).
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "Core/Component/Registry.h"
#include "Core/Tool/CoreComponents.h"
#include "Core/Tool/SpacetimeTool.h"

namespace spacetime {
namespace {

TEST(DoublePendulumSwingup, ReachesTheKnownOptimumWithHermiteSimpsonAt50Intervals) {
  Registry registry;
  registerCoreComponents(registry);
  registry.loadBuiltins();
  auto tool = readSetup(std::string(SPACETIME_SOURCE_DIR) + "/Setups/double_pendulum_swingup.xml", registry);
  const auto folder = std::filesystem::temp_directory_path() /
                      ("spacetime_double_pendulum_" + std::to_string(::getpid()));
  const auto result = tool->run(folder.string());
  ASSERT_TRUE(result.solver.success) << result.solver.status;
  EXPECT_NEAR(result.solver.objective, 542.50, 0.0005 * 542.50);
  // Hanging at rest to upright at rest.
  const Trajectory& s = result.solution;
  const Eigen::VectorXd q1 = s.column("/jointset/shoulder/q1/value");
  EXPECT_NEAR(q1[0], -M_PI / 2, 1e-8);
  EXPECT_NEAR(q1[q1.size() - 1], M_PI / 2, 1e-8);
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace spacetime
