#pragma once
/// @file The problem's time interval, and the one place that turns a named time into normalized
/// time s in [0, 1].
#include "Core/Component/Component.h"
#include "Core/Problem/ProblemInfo.h"

namespace spacetime {

/// The problem's time interval as a setup gives it.
struct ProblemTimeSettings {
  double initialTime = 0;
  double finalTime = 1;       ///< fixed final time, or the guess when free
  bool freeFinalTime = false;
  double finalTimeLower = 0;  ///< bounds when free
  double finalTimeUpper = 0;
};

/// The transcription's time: the variables live in normalized time s in [0, 1], t = t0 + s D with
/// D = tf - t0 (tf a variable when it is free).
class TranscriptionTimes {
 public:
  TranscriptionTimes() = default;
  /// Throws Error unless initialTime < finalTime and, with a free final time, initialTime <
  /// finalTimeLower <= finalTimeUpper.
  explicit TranscriptionTimes(const ProblemTimeSettings& settings);

  const ProblemTimeSettings& settings() const { return settings_; }
  double initialTime() const { return settings_.initialTime; }
  bool freeFinalTime() const { return settings_.freeFinalTime; }
  /// tf - t0 at the settings' final time (the fixed one, or the guess).
  double fixedDuration() const { return settings_.finalTime - settings_.initialTime; }
  /// The time in seconds of normalized time s at duration D.
  double pointTime(double s, double duration) const { return settings_.initialTime + s * duration; }
  /// The normalized time of a time in seconds at the settings' duration (fixedDuration()), not
  /// clamped.
  double normalized(double t) const { return (t - settings_.initialTime) / fixedDuration(); }
  /// The normalized time of a time in seconds at duration D, clamped to [0, 1].
  double clampedNormalized(double t, double duration) const;
  /// The normalized time of a named time: 0 for start, 1 for end, (t - t0) / (tf - t0) for
  /// seconds. Throws owner.error() for seconds other than t0 with a free final time, or outside
  /// [t0, tf].
  double toNormalized(const TimePoint& time, const Component& owner) const;
  /// The final time's guess: the settings' final time within its bounds.
  double finalTimeGuess() const;

 private:
  ProblemTimeSettings settings_;
};

}  // namespace spacetime
