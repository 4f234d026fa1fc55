#pragma once
/// @file The Hessian of the Lagrangian's structure: its lower-triangle entries, one index for
/// every part that adds to them.
#include <map>
#include <utility>
#include <vector>

#include "Core/Problem/EvaluationPoints.h"

namespace spacetime {

/// Lower-triangle entries (row >= column) in the order they are first met: every pair of columns
/// that share a point, then the pairs' unions of two adjacent points' columns, then a free final
/// time's row (it meets every variable: it scales every speed and acceleration).
class HessianPattern {
 public:
  HessianPattern() = default;
  HessianPattern(const TranscriptionPoints& points, bool freeFinalTime, int finalTimeIndex);

  const std::vector<int>& rows() const { return rows_; }
  const std::vector<int>& cols() const { return cols_; }
  int numEntries() const { return static_cast<int>(rows_.size()); }
  /// Point p's entry of its local columns (a, b) at [a * cols + b], both triangles.
  const std::vector<int>& ofPoint(int p) const { return ofPoint_[p]; }
  /// Adjacent pair k's entry of its union columns (i, j), i >= j, at [i * cols + j] (-1 above).
  const std::vector<int>& ofPair(int k) const { return ofPair_[k]; }
  /// The entries (tf, j) for j = 0 .. tf.
  const std::vector<int>& ofFinalTime() const { return ofFinalTime_; }

 private:
  /// The entry of variables (a, b) in either order, added when it is new.
  int entry(int a, int b);
  std::map<std::pair<int, int>, int> entries_;
  std::vector<int> rows_, cols_;
  std::vector<std::vector<int>> ofPoint_, ofPair_;
  std::vector<int> ofFinalTime_;
};

}  // namespace spacetime
