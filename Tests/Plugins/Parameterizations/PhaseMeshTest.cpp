// PhaseMesh: the mesh of a collocation scheme split into phases at a contact schedule's
// boundaries.
#include "Plugins/Parameterizations/PhaseMesh.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "Core/Common/Error.h"

namespace spacetime {
namespace {

TEST(PhaseMesh, WithoutBoundariesItIsTheUniformMeshExactly) {
  const PhaseMesh mesh(7, {});
  ASSERT_EQ(mesh.numPhases(), 1);
  EXPECT_EQ(mesh.numIntervals(), 7);
  for (int k = 0; k <= 7; ++k) EXPECT_EQ(mesh.node(0, k), k == 7 ? 1.0 : static_cast<double>(k) / 7);
  for (int k = 0; k < 7; ++k) {
    EXPECT_EQ(mesh.midpoint(0, k), static_cast<double>(2 * k + 1) / 14);
    EXPECT_EQ(mesh.length(0, k), 1.0 / 7);
  }
}

TEST(PhaseMesh, BoundariesAreKnotsAndTheIntervalsAddUpToTheRequestedCount) {
  // Luxo's schedule at 40 intervals: takeoff 1/3 and touchdown 2/3 fall between the uniform knots.
  const PhaseMesh mesh(40, {1.0 / 3, 2.0 / 3});
  ASSERT_EQ(mesh.numPhases(), 3);
  EXPECT_EQ(mesh.numIntervals(), 40);
  EXPECT_EQ(mesh.intervals(0) + mesh.intervals(1) + mesh.intervals(2), 40);
  for (int g = 0; g < 3; ++g) EXPECT_GE(mesh.intervals(g), 13);
  const std::vector<double> knots = mesh.knots();
  ASSERT_EQ(knots.size(), 41u);
  EXPECT_EQ(knots.front(), 0.0);
  EXPECT_EQ(knots.back(), 1.0);
  EXPECT_NE(std::find(knots.begin(), knots.end(), 1.0 / 3), knots.end());
  EXPECT_NE(std::find(knots.begin(), knots.end(), 2.0 / 3), knots.end());
  EXPECT_EQ(mesh.phaseAt(1.0 / 3, Side::Before), 0);
  EXPECT_EQ(mesh.phaseAt(1.0 / 3, Side::After), 1);
  EXPECT_EQ(mesh.phaseAt(1.0 / 3, Side::Either), 1);
  EXPECT_EQ(mesh.phaseAt(0.5, Side::Before), 1);
}

TEST(PhaseMesh, AShortPhaseGetsAtLeastOneInterval) {
  const PhaseMesh mesh(4, {0.01});
  EXPECT_EQ(mesh.intervals(0), 1);
  EXPECT_GE(mesh.intervals(1), 3);
}

TEST(PhaseMesh, SplittingHalvesTheChosenIntervalsAndKeepsEveryOtherTimeBitForBit) {
  const PhaseMesh uniform(10, {0.35});
  const PhaseMesh split = uniform.split({2, 7});  // one interval in each phase
  ASSERT_EQ(split.numIntervals(), 12);
  const std::vector<double> before = uniform.knots(), after = split.knots();
  for (double s : before) EXPECT_NE(std::find(after.begin(), after.end(), s), after.end()) << s;
  // The new knots are the old midpoints, exactly.
  EXPECT_NE(std::find(after.begin(), after.end(), uniform.midpoint(0, 2)), after.end());
  const int g = 1, local = 7 - uniform.firstInterval(1);
  EXPECT_NE(std::find(after.begin(), after.end(), uniform.midpoint(g, local)), after.end());
  // An interval not split keeps its length and midpoint bit for bit.
  EXPECT_EQ(split.length(0, 0), uniform.length(0, 0));
  EXPECT_EQ(split.midpoint(0, 0), uniform.midpoint(0, 0));
  EXPECT_DOUBLE_EQ(split.length(0, 2), uniform.length(0, 2) / 2);
  // Lengths still add up to each phase's span; the boundary is still a knot.
  for (int p = 0; p < split.numPhases(); ++p) {
    double total = 0;
    for (int k = 0; k < split.intervals(p); ++k) total += split.length(p, k);
    EXPECT_NEAR(total, split.end(p) - split.start(p), 1e-15);
  }
  EXPECT_EQ(split.end(0), 0.35);
}

TEST(PhaseMesh, LocateFindsTheIntervalAndItsFractionOnANonUniformMesh) {
  const PhaseMesh mesh = PhaseMesh(4, {}).split({1}).split({2});  // 0, .25, .375, .4375, .5, .75, 1
  ASSERT_EQ(mesh.numIntervals(), 6);
  const auto at = mesh.locate(0.40625, Side::Either);
  EXPECT_EQ(at.interval, 2);
  EXPECT_DOUBLE_EQ(at.t, 0.5);
  EXPECT_EQ(mesh.locate(1.0, Side::Either).interval, 5);
  EXPECT_DOUBLE_EQ(mesh.locate(1.0, Side::Either).t, 1.0);
  EXPECT_EQ(mesh.locate(0.4375, Side::Either).interval, 3);
  EXPECT_DOUBLE_EQ(mesh.locate(0.4375, Side::Either).t, 0.0);
}

TEST(PhaseMesh, SplittingAnIntervalItDoesNotHaveIsAnError) {
  EXPECT_THROW(PhaseMesh(4, {}).split({4}), Error);
  EXPECT_THROW(PhaseMesh(4, {}).split({-1}), Error);
}

}  // namespace
}  // namespace spacetime
