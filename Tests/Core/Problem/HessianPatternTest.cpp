// The Hessian's structure: every part that adds to an entry finds it through one index.
#include <gtest/gtest.h>

#include "Core/Problem/HessianPattern.h"

namespace spacetime {
namespace {

TranscriptionPoints pointsOver(const std::vector<std::vector<int>>& columns) {
  TranscriptionPoints points;
  for (const auto& cols : columns) {
    EvaluationPoint p;
    p.cols = cols;
    points.all.push_back(p);
  }
  points.numEvaluation = static_cast<int>(points.all.size());
  return points;
}

TEST(HessianPattern, PointsThatShareAColumnShareItsEntriesInTheLowerTriangle) {
  const HessianPattern pattern(pointsOver({{0, 1}, {1, 2}}), false, 3);
  // (0,0) (1,0) (1,1) from the first point, (2,1) (2,2) from the second.
  ASSERT_EQ(pattern.numEntries(), 5);
  for (int k = 0; k < pattern.numEntries(); ++k) EXPECT_GE(pattern.rows()[k], pattern.cols()[k]);
  EXPECT_EQ(pattern.ofPoint(0)[1 * 2 + 1], pattern.ofPoint(1)[0 * 2 + 0]);  // variable 1 with itself
  EXPECT_EQ(pattern.ofPoint(0)[0 * 2 + 1], pattern.ofPoint(0)[1 * 2 + 0]);  // either order
}

TEST(HessianPattern, AdjacentPairsReuseThePointsEntriesAndAddOnlyTheirCrossTerms) {
  TranscriptionPoints points = pointsOver({{0, 1}, {2, 3}});
  AdjacentPair pair;
  pair.a = 0;
  pair.b = 1;
  pair.cols = {0, 1, 2, 3};
  points.pairs.push_back(pair);
  const HessianPattern pattern(points, false, 4);
  EXPECT_EQ(pattern.numEntries(), 10);  // the lower triangle of 4 variables
  EXPECT_EQ(pattern.ofPair(0)[1 * 4 + 0], pattern.ofPoint(0)[1 * 2 + 0]);
  EXPECT_EQ(pattern.ofPair(0)[0 * 4 + 1], -1);  // above the diagonal: none
}

TEST(HessianPattern, AFreeFinalTimesRowMeetsEveryVariable) {
  const HessianPattern pattern(pointsOver({{0, 1}}), true, 2);
  ASSERT_EQ(pattern.ofFinalTime().size(), 3u);
  for (int j = 0; j <= 2; ++j) {
    EXPECT_EQ(pattern.rows()[pattern.ofFinalTime()[j]], 2);
    EXPECT_EQ(pattern.cols()[pattern.ofFinalTime()[j]], j);
  }
  EXPECT_EQ(pattern.numEntries(), 6);
}

}  // namespace
}  // namespace spacetime
