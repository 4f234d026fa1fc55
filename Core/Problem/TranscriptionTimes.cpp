#include "Core/Problem/TranscriptionTimes.h"

#include <algorithm>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"

namespace spacetime {

TranscriptionTimes::TranscriptionTimes(const ProblemTimeSettings& settings) : settings_(settings) {
  if (!(settings_.finalTime > settings_.initialTime))
    throw Error("the final time (" + formatDouble(settings_.finalTime) + ") must exceed the initial time (" +
                formatDouble(settings_.initialTime) + ")");
  if (settings_.freeFinalTime && !(settings_.finalTimeLower > settings_.initialTime &&
                                   settings_.finalTimeUpper >= settings_.finalTimeLower))
    throw Error("final time bounds must satisfy initial time < lower <= upper");
}

double TranscriptionTimes::clampedNormalized(double t, double duration) const {
  return std::clamp((t - settings_.initialTime) / duration, 0.0, 1.0);
}

double TranscriptionTimes::toNormalized(const TimePoint& time, const Component& owner) const {
  switch (time.kind) {
    case TimePoint::Kind::Start: return 0;
    case TimePoint::Kind::End: return 1;
    case TimePoint::Kind::Seconds: break;
  }
  if (settings_.freeFinalTime && time.seconds != settings_.initialTime)
    throw owner.error("a time in seconds (" + formatDouble(time.seconds) +
                      ") needs a fixed final time; with a free final time use 'start' or 'end'");
  const double s = (time.seconds - settings_.initialTime) / (settings_.finalTime - settings_.initialTime);
  if (s < -1e-12 || s > 1 + 1e-12)
    throw owner.error("time " + formatDouble(time.seconds) + " s is outside the problem's time range [" +
                      formatDouble(settings_.initialTime) + ", " + formatDouble(settings_.finalTime) + "]");
  return std::clamp(s, 0.0, 1.0);
}

double TranscriptionTimes::finalTimeGuess() const {
  return std::clamp(settings_.finalTime, settings_.finalTimeLower, settings_.finalTimeUpper);
}

}  // namespace spacetime
