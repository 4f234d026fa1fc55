// Specification of spacetime::Trajectory: a strictly increasing time column plus named columns.
#include "Core/Trajectory/Trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "Core/Common/Error.h"
#include "Tests/Support/Expectations.h"
#include "Tests/Support/TrajectoryTestHelpers.h"

namespace spacetime {
namespace {

using test::errorMessage;
using test::vec;

/// Three rows of /x and /y: /x = 2 t, /y = 10 - t.
Trajectory sample() {
  Trajectory t({"/x", "/y"});
  t.name = "solution";
  t.appendRow(0.0, vec({0.0, 10.0}));
  t.appendRow(0.5, vec({1.0, 9.5}));
  t.appendRow(2.0, vec({4.0, 8.0}));
  return t;
}

TEST(Trajectory, StartsEmptyWithItsColumns) {
  const Trajectory t({"/a", "/b", "/c"});
  EXPECT_EQ(t.numRows(), 0);
  EXPECT_EQ(t.numColumns(), 3);
  EXPECT_EQ(t.labels(), (std::vector<std::string>{"/a", "/b", "/c"}));
  EXPECT_TRUE(t.times().empty());
  EXPECT_FALSE(t.inDegrees);
  EXPECT_TRUE(t.metadata.empty());
  const Trajectory none;
  EXPECT_EQ(none.numColumns(), 0);
  EXPECT_EQ(none.numRows(), 0);
}

TEST(Trajectory, RejectsLabelsThatCannotBeWrittenToAStoFile) {
  EXPECT_THROW(Trajectory({"/a", ""}), Error);
  EXPECT_THROW(Trajectory({"/a b"}), Error);
  EXPECT_THROW(Trajectory({"/a\tb"}), Error);
  EXPECT_THROW(Trajectory({"time"}), Error);
  EXPECT_THROW(Trajectory({"Time"}), Error);
  EXPECT_NE(errorMessage([] { Trajectory({"/a", "/b", "/a"}); }).find("'/a' appears twice"), std::string::npos);
}

TEST(Trajectory, AccessorsGiveRowsColumnsAndValues) {
  const Trajectory t = sample();
  EXPECT_EQ(t.numRows(), 3);
  EXPECT_EQ(t.times(), (std::vector<double>{0.0, 0.5, 2.0}));
  EXPECT_EQ(t.columnIndex("/y"), 1);
  EXPECT_TRUE(t.hasColumn("/x"));
  EXPECT_FALSE(t.hasColumn("/z"));
  EXPECT_EQ(t.column(0), vec({0.0, 1.0, 4.0}));
  EXPECT_EQ(t.column("/y"), vec({10.0, 9.5, 8.0}));
  EXPECT_EQ(t.row(1), vec({1.0, 9.5}));
  EXPECT_EQ(t.value(2, 1), 8.0);
}

TEST(Trajectory, UnknownColumnSuggestsTheClosestLabel) {
  const Trajectory t = sample();
  const std::string message = errorMessage([&] { t.columnIndex("/yy"); });
  EXPECT_NE(message.find("trajectory 'solution' has no column '/yy'"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean '/y'?"), std::string::npos) << message;
  EXPECT_THROW(t.column("/nothing"), Error);
}

TEST(Trajectory, IndexOutOfRangeThrows) {
  const Trajectory t = sample();
  EXPECT_THROW(t.column(2), Error);
  EXPECT_THROW(t.column(-1), Error);
  EXPECT_THROW(t.row(3), Error);
  EXPECT_THROW(t.value(0, 2), Error);
  EXPECT_THROW(t.value(-1, 0), Error);
}

TEST(Trajectory, AppendRowNeedsOneValuePerColumnAndIncreasingTimes) {
  Trajectory t = sample();
  EXPECT_THROW(t.appendRow(3.0, vec({1.0})), Error);
  EXPECT_THROW(t.appendRow(3.0, vec({1.0, 2.0, 3.0})), Error);
  EXPECT_NE(errorMessage([&] { t.appendRow(2.0, vec({1.0, 2.0})); }).find("does not increase"), std::string::npos);
  EXPECT_THROW(t.appendRow(1.0, vec({1.0, 2.0})), Error);
  EXPECT_THROW(t.appendRow(std::numeric_limits<double>::quiet_NaN(), vec({1.0, 2.0})), Error);
  EXPECT_THROW(t.appendRow(std::numeric_limits<double>::infinity(), vec({1.0, 2.0})), Error);
  EXPECT_EQ(t.numRows(), 3);  // failed appends change nothing
  // Values may be NaN (missing data).
  t.appendRow(3.0, vec({std::nan(""), 1.0}));
  EXPECT_TRUE(std::isnan(t.value(3, 0)));
}

TEST(Trajectory, InterpolatesLinearlyBetweenRows) {
  const Trajectory t = sample();
  EXPECT_EQ(t.interpolate(0, 0.25), 0.5);
  EXPECT_EQ(t.interpolate(1, 0.25), 9.75);
  EXPECT_DOUBLE_EQ(t.interpolate(0, 1.25), 2.5);  // second, longer segment
  EXPECT_DOUBLE_EQ(t.interpolate(1, 1.25), 8.75);
}

TEST(Trajectory, InterpolationIsExactAtTheRows) {
  const Trajectory t = sample();
  for (int i = 0; i < t.numRows(); ++i)
    for (int j = 0; j < t.numColumns(); ++j) EXPECT_EQ(t.interpolate(j, t.times()[i]), t.value(i, j));
}

TEST(Trajectory, InterpolationIsClampedAtTheEnds) {
  const Trajectory t = sample();
  EXPECT_EQ(t.interpolate(0, -1.0), 0.0);
  EXPECT_EQ(t.interpolate(0, 100.0), 4.0);
  EXPECT_EQ(t.interpolate(1, -std::numeric_limits<double>::infinity()), 10.0);
  EXPECT_EQ(t.interpolate(1, std::numeric_limits<double>::infinity()), 8.0);
}

TEST(Trajectory, InterpolationOfASingleRowIsConstant) {
  Trajectory t({"/x"});
  t.appendRow(1.0, vec({7.0}));
  EXPECT_EQ(t.interpolate(0, 0.0), 7.0);
  EXPECT_EQ(t.interpolate(0, 1.0), 7.0);
  EXPECT_EQ(t.interpolate(0, 5.0), 7.0);
}

TEST(Trajectory, InterpolationErrors) {
  const Trajectory empty({"/x"});
  EXPECT_THROW(empty.interpolate(0, 0.0), Error);
  const Trajectory t = sample();
  EXPECT_THROW(t.interpolate(2, 0.0), Error);
  EXPECT_THROW(t.interpolate(0, std::nan("")), Error);
}

}  // namespace
}  // namespace spacetime
