// Text: the "did you mean" hint of input errors.
#include <gtest/gtest.h>

#include "Core/Common/Text.h"

namespace spacetime {
namespace {

const std::vector<std::string> kTypes{"PoseAtTime", "PiecewiseLinear", "IpoptSolver", "Periodicity"};

TEST(DidYouMean, ANearMissNamesTheCandidate) {
  EXPECT_EQ(didYouMean("IpoptSolvr", kTypes), " (did you mean 'IpoptSolver'?)");
}

TEST(DidYouMean, TheNameInAnotherCaseNamesTheCandidateHoweverManyLettersDiffer) {
  EXPECT_EQ(didYouMean("poseattime", kTypes), " (did you mean 'PoseAtTime'?)");
  EXPECT_EQ(didYouMean("PIECEWISELINEAR", kTypes), " (did you mean 'PiecewiseLinear'?)");
}

TEST(DidYouMean, NothingNearAndAnExactNameGiveNoHint) {
  EXPECT_EQ(didYouMean("NoSuchType", kTypes), "");
  EXPECT_EQ(didYouMean("PoseAtTime", kTypes), "");
}

// The edit distance of two names costs the product of their lengths: 4e8 steps here.
TEST(DidYouMean, ANameLongerThanAnyTypoGivesNoHintAndTakesNoTime) {
  const std::string longName(20000, 'a');
  EXPECT_EQ(didYouMean(longName, {longName + "b"}), "");
  const std::string longest(256, 'a');  // the longest name with a hint
  EXPECT_EQ(didYouMean(longest, {longest + "b"}), " (did you mean '" + longest + "b'?)");
}

}  // namespace
}  // namespace spacetime
