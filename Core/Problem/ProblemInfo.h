#pragma once
/// @file What a component learns about the problem it is part of when it is initialized.
#include <string>
#include <vector>

namespace spacetime {

class Model;

/// Passed to every objective and constraint's initialize().
struct ProblemInfo {
  const Model& model;
  double initialTime;   ///< seconds
  double finalTime;     ///< seconds (the guess, when the final time is free)
  bool freeFinalTime;   ///< true when final_time_bounds frees it
  /// The parameterization's evaluation times in seconds, sorted (at the guess final time).
  std::vector<double> evaluationTimes = {};
};

/// A time named in a setup: "start", "end", or a number of seconds.
struct TimePoint {
  enum class Kind { Start, End, Seconds };
  Kind kind = Kind::Seconds;
  double seconds = 0;
  /// Parses "start", "end" or a number; returns false on anything else.
  static bool parse(const std::string& text, TimePoint& out);
  std::string text() const;
};

}  // namespace spacetime
