// PhaseMesh: the mesh of a collocation scheme split into phases at a contact schedule's
// boundaries.
#include "Plugins/Parameterizations/PhaseMesh.h"

#include <gtest/gtest.h>

namespace spacetime {
namespace {

TEST(PhaseMesh, WithoutBoundariesItIsTheUniformMeshExactly) {
  const PhaseMesh mesh(7, {});
  ASSERT_EQ(mesh.numPhases(), 1);
  EXPECT_EQ(mesh.numIntervals(), 7);
  for (int i = 0; i <= 14; ++i) EXPECT_EQ(mesh.at(0, i, 14), i == 14 ? 1.0 : static_cast<double>(i) / 14);
  EXPECT_EQ(mesh.step(0), 1.0 / 7);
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

}  // namespace
}  // namespace spacetime
