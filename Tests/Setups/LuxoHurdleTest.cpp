// Setups/luxo_hurdle.xml end to end: it solves, its head clears the hurdle, and its replay
// restarts where the motion's instability asks only. The hurdle's
// MarkerHeightBound has a time_interval too, [0.56, 0.64] s, but that is where a bound holds, not
// where a force may jump: the replay must not restart there.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "Core/Component/Registry.h"
#include "Core/Model/Model.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"

namespace spacetime {
namespace {

bool containsTime(const std::vector<double>& times, double t) {
  return std::any_of(times.begin(), times.end(), [t](double s) { return std::abs(s - t) < 1e-9; });
}

TEST(LuxoHurdle, ReplayWindowsFollowTheMotionsInstabilityNotTheHurdleWindow) {
  auto tool = readSetup(std::string(SPACETIME_SOURCE_DIR) + "/Setups/luxo_hurdle.xml", test::builtinRegistry());
  const auto folder = std::filesystem::temp_directory_path() / ("spacetime_luxo_hurdle_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  const SpacetimeTool::Result r = tool->run(folder.string());
  std::filesystem::remove_all(folder);
  ASSERT_EQ(r.solver.status, "Solve_Succeeded");
  ASSERT_TRUE(r.verified);

  const std::vector<double>& restarts = r.verification.restartTimes;
  // The hurdle window's ends are not restarts: the setup lists none, and asks none at its phase
  // boundaries.
  EXPECT_FALSE(containsTime(restarts, 0.56));
  EXPECT_FALSE(containsTime(restarts, 0.64));
  // Only the windows the motion's instability chooses, fewer than the 25 once listed by hand.
  EXPECT_GT(restarts.size(), 2u);
  EXPECT_LT(restarts.size(), 27u);
  for (size_t k = 1; k < r.verification.segments.size(); ++k)
    EXPECT_FALSE(std::abs(r.verification.segments[k].start - 0.56) < 1e-9 ||
                 std::abs(r.verification.segments[k].start - 0.64) < 1e-9)
        << "a segment starts at " << r.verification.segments[k].start << " s";
  EXPECT_TRUE(r.verification.passed) << verificationSummaryLine(r.verification);

  // The hurdle itself: the head at least 0.6 m up over [0.56, 0.64] s at the solution's samples.
  const auto model = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/Models/luxo.osim");
  auto data = model->createData();
  const Trajectory& s = r.solution;
  Eigen::VectorXd q(model->numCoordinates());
  int inWindow = 0;
  for (int row = 0; row < s.numRows(); ++row) {
    if (s.times()[row] < 0.56 - 1e-9 || s.times()[row] > 0.64 + 1e-9) continue;
    for (int i = 0; i < model->numCoordinates(); ++i)
      q[i] = s.value(row, s.columnIndex(model->coordinates()[i].path + "/value"));
    EXPECT_GE(model->markerPosition(*data, q, model->markerIndex("head")).y(), 0.6 - 1e-6) << "t = " << s.times()[row];
    ++inWindow;
  }
  EXPECT_GT(inWindow, 2);
}

}  // namespace
}  // namespace spacetime
