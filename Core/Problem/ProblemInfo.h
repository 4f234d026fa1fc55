#pragma once
/// @file What a component learns about the problem it is part of when it is initialized.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "Core/Trajectory/Side.h"

namespace spacetime {

class Model;

/// A marker a constraint holds on the ground during [start, end] seconds
/// (Constraint::groundContacts()).
struct GroundContact {
  int marker = 0;
  double start = 0, end = 0;
};

/// Passed to every objective and constraint's initialize().
struct ProblemInfo {
  const Model& model;
  double initialTime;   ///< seconds
  double finalTime;     ///< seconds (the guess, when the final time is free)
  bool freeFinalTime;   ///< true when final_time_bounds frees it
  /// The parameterization's evaluation times in seconds, in its point order, which is time
  /// order (at the guess final time). At a phase boundary two points share a time.
  std::vector<double> evaluationTimes = {};
  /// Each evaluation point's side (TrajectoryParameterization::evaluationSides()).
  std::vector<Side> evaluationSides = {};
  /// The weights of the evaluation points (indices into evaluationTimes) with which a quantity
  /// known at them, such as a contact force, varies between them as the motion's accelerations
  /// do, at `time` seconds on `side` (TrajectoryParameterization::pointInterpolation()). Empty
  /// when the problem has no parameterization (a component tested alone).
  std::function<std::vector<std::pair<int, double>>(double time, Side side)> pointInterpolation = {};
  /// Combinations of the evaluation points whose convex hull holds that interpolation
  /// (TrajectoryParameterization::interpolationControlPoints()).
  std::vector<std::vector<std::pair<int, double>>> interpolationControlPoints = {};
  /// Every marker the problem's constraints hold on the ground, and when, as they said at their
  /// first initialization (empty at that one): so a contact phase knows which of its markers are
  /// already down, held by the phase before it (a heel strike, then the flat foot).
  std::vector<GroundContact> groundContacts = {};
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
