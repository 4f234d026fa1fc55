// The solution's marker force columns: one definition, written and read back.
#include <gtest/gtest.h>

#include "Core/Common/Error.h"
#include "Core/Trajectory/SolutionColumns.h"

namespace spacetime {
namespace {

TEST(SolutionColumns, AMarkerForceColumnIsGroupMarkerAndAxis) {
  EXPECT_EQ(markerForceColumn("/contactset/stance", "heel", 0), "/contactset/stance/heel/force_x");
  EXPECT_EQ(markerForceColumn("/grip", "tip", 2), "/grip/tip/force_z");
}

TEST(SolutionColumns, ParsingAWrittenColumnGivesBackItsParts) {
  for (int axis = 0; axis < 3; ++axis) {
    MarkerForceColumn column;
    ASSERT_TRUE(parseMarkerForceColumn(markerForceColumn("/contactset/stance", "heel", axis), column));
    EXPECT_EQ(column.group, "/contactset/stance");
    EXPECT_EQ(column.marker, "heel");
    EXPECT_EQ(column.axis, axis);
  }
}

TEST(SolutionColumns, ColumnsWhoseLastSegmentIsNotAForceAreNotMarkerForces) {
  MarkerForceColumn column;
  EXPECT_FALSE(parseMarkerForceColumn("/jointset/pin/q/value", column));
  EXPECT_FALSE(parseMarkerForceColumn("/forceset/shoulder", column));
  EXPECT_FALSE(parseMarkerForceColumn("/contactset/stance/heel/speed", column));
}

TEST(SolutionColumns, AMalformedForceColumnIsAnError) {
  MarkerForceColumn column;
  for (const char* label : {"/contactset/stance/heel/force_w", "/contactset/stance/heel/force_", "force_x",
                            "/heel/force_x", "/contactset//force_x", "/contactset/stance/heel/force_xy"})
    EXPECT_THROW(parseMarkerForceColumn(label, column), Error) << label;
}

}  // namespace
}  // namespace spacetime
