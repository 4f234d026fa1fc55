// The problem's interval and the one normalization of a named time.
#include <gtest/gtest.h>

#include "Core/Common/Error.h"
#include "Core/Problem/TranscriptionTimes.h"
#include "Plugins/Constraints/PoseAtTime.h"

namespace spacetime {
namespace {

ProblemTimeSettings interval(double t0, double tf) {
  ProblemTimeSettings s;
  s.initialTime = t0;
  s.finalTime = tf;
  return s;
}

TimePoint seconds(double t) {
  TimePoint p;
  p.seconds = t;
  return p;
}

TEST(TranscriptionTimes, AnIntervalThatDoesNotAdvanceIsAnError) {
  EXPECT_THROW(TranscriptionTimes(interval(1, 1)), Error);
  ProblemTimeSettings free = interval(0, 1);
  free.freeFinalTime = true;
  free.finalTimeLower = 0.5;
  free.finalTimeUpper = 0.4;
  EXPECT_THROW(TranscriptionTimes{free}, Error);
}

TEST(TranscriptionTimes, NamedTimesAreNormalizedToTheInterval) {
  const TranscriptionTimes times(interval(1, 3));
  PoseAtTime owner;
  TimePoint start, end;
  start.kind = TimePoint::Kind::Start;
  end.kind = TimePoint::Kind::End;
  EXPECT_EQ(times.toNormalized(start, owner), 0);
  EXPECT_EQ(times.toNormalized(end, owner), 1);
  EXPECT_DOUBLE_EQ(times.toNormalized(seconds(1.5), owner), 0.25);
  EXPECT_DOUBLE_EQ(times.pointTime(0.25, 2), 1.5);
  EXPECT_EQ(times.clampedNormalized(5, 2), 1);
}

TEST(TranscriptionTimes, ATimeOutsideTheIntervalOrInSecondsWithAFreeFinalTimeIsTheOwnersError) {
  PoseAtTime owner;
  EXPECT_THROW(TranscriptionTimes(interval(0, 1)).toNormalized(seconds(1.5), owner), InputError);
  ProblemTimeSettings free = interval(0, 1);
  free.freeFinalTime = true;
  free.finalTimeLower = 0.5;
  free.finalTimeUpper = 2;
  EXPECT_THROW(TranscriptionTimes(free).toNormalized(seconds(0.5), owner), InputError);
  EXPECT_EQ(TranscriptionTimes(free).toNormalized(seconds(0), owner), 0);
}

}  // namespace
}  // namespace spacetime
