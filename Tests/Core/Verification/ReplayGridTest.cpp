// ReplayGrid: where a replay compares, where it must not step across and where it restarts.
#include "Core/Verification/ReplayGrid.h"

#include <gtest/gtest.h>

namespace spacetime {
namespace {

TEST(ReplayGrid, OutputTimesAreTheUniformStepsWithTheRestartsOnThem) {
  const ReplayGrid grid = makeReplayGrid(0, 1, 0.25, {0.6}, {}, false, {});
  EXPECT_EQ(grid.restarts, (std::vector<double>{0.6}));
  EXPECT_EQ(grid.outputTimes, (std::vector<double>{0, 0.25, 0.5, 0.6, 0.75, 1}));
  EXPECT_EQ(grid.breakpoints, (std::vector<double>{0.6, 1}));
}

TEST(ReplayGrid, DiscontinuitiesAreBreakpointsAlwaysAndRestartsOnlyWhenAsked) {
  const std::vector<double> jumps{0.4, 0.8};
  const ReplayGrid plain = makeReplayGrid(0, 1, 0.5, {}, jumps, false, {0.3});
  EXPECT_TRUE(plain.restarts.empty());
  EXPECT_EQ(plain.outputTimes, (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(plain.breakpoints, (std::vector<double>{0.3, 0.4, 0.8, 1}));
  const ReplayGrid restarting = makeReplayGrid(0, 1, 0.5, {}, jumps, true, {0.3});
  EXPECT_EQ(restarting.restarts, jumps);
  EXPECT_EQ(restarting.outputTimes, (std::vector<double>{0, 0.4, 0.5, 0.8, 1}));
}

TEST(ReplayGrid, TimesOutsideTheRangeAndNearDuplicatesAreDropped) {
  const ReplayGrid grid = makeReplayGrid(0, 1, 1, {-0.5, 0, 0.5, 0.5 + 1e-14, 1, 2}, {}, false, {});
  EXPECT_EQ(grid.restarts, (std::vector<double>{0.5}));
  EXPECT_EQ(grid.outputTimes, (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(timesInside({0.7, 0.2, 0.2, 1.5}, 0, 1), (std::vector<double>{0.2, 0.7}));
}

}  // namespace
}  // namespace spacetime
