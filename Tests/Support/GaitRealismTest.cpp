// The gait realism measures on the reference stride itself: a person's walk meets the bands the
// walk is judged by, and a curve against itself has r = 1 and no difference.
#include "Tests/Support/GaitRealism.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace spacetime::test {
namespace {

const std::string kStride = std::string(SPACETIME_SOURCE_DIR) + "/Tests/data/winter2009_walking_stride.csv";

TEST(GaitRealism, WintersStrideHasTwoVerticalForcePeaksOfAboutABodyWeightAndASixtyDegreeSwingKnee) {
  const GaitCurves w = readWinterStride(kStride);
  ASSERT_EQ(w.percent.size(), 24u);
  const VerticalForceShape shape = verticalForceShape(w.percent, w.forceY, 61);
  EXPECT_NEAR(shape.firstPeak, 604.5 / (56.7 * 9.81), 1e-12);
  EXPECT_NEAR(shape.trough, 362.3 / (56.7 * 9.81), 1e-12);
  EXPECT_NEAR(shape.secondPeak, 602.3 / (56.7 * 9.81), 1e-12);
  EXPECT_TRUE(shape.personLike());
  double swingKnee = 0;
  for (size_t i = 0; i < w.percent.size(); ++i)
    if (w.percent[i] > 61) swingKnee = std::max(swingKnee, w.knee[i]);
  EXPECT_GE(swingKnee, 45);
  EXPECT_LE(swingKnee, 75);
}

TEST(GaitRealism, ACurveAgainstItselfCorrelatesFullyAndAgainstItsNegativeNegatively) {
  const GaitCurves w = readWinterStride(kStride);
  EXPECT_NEAR(correlation(w.knee, w.knee), 1, 1e-12);
  EXPECT_EQ(rmsDifference(w.knee, w.knee), 0);
  std::vector<double> negative = w.knee;
  for (double& v : negative) v = -v;
  EXPECT_NEAR(correlation(w.knee, negative), -1, 1e-12);
  std::vector<double> shifted = w.knee;
  for (double& v : shifted) v += 3;
  EXPECT_NEAR(rmsDifference(w.knee, shifted), 3, 1e-12);
}

TEST(GaitRealism, AForceWithASingleHumpIsNotAPersonsAndNeitherIsOneWithoutATrough) {
  const std::vector<double> percent{0, 10, 20, 30, 40, 50, 60};
  EXPECT_FALSE(verticalForceShape(percent, {0, 0.5, 1.0, 1.6, 1.0, 0.5, 0}, 60).personLike());  // one hump
  EXPECT_FALSE(verticalForceShape(percent, {0, 1.1, 1.0, 1.0, 1.0, 1.1, 0}, 60).personLike());  // no trough
  EXPECT_TRUE(verticalForceShape(percent, {0, 1.1, 0.8, 0.7, 0.8, 1.1, 0}, 60).personLike());
}

}  // namespace
}  // namespace spacetime::test
