#pragma once
/// @file The mesh a collocation scheme lays over [0, 1] when a contact schedule splits it into
/// phases (not a component).
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Sparse>

#include "Core/Trajectory/Side.h"

namespace spacetime {

/// A mesh of about N intervals on normalized time [0, 1], split into phases at the given
/// boundaries (Betts 2010, "Practical Methods for Optimal Control and Estimation Using Nonlinear
/// Programming", 2nd ed., SIAM, sec. 4.7, on multi-phase problems): phase g spans
/// [start(g), end(g)] with intervals(g) uniform intervals, N times its length rounded by largest
/// remainder (so the counts add up to N) and at least 1 (so a short phase may add one). Without
/// boundaries it is N uniform intervals, its times computed exactly as i / N.
class PhaseMesh {
 public:
  PhaseMesh() = default;
  /// `boundaries` sorted, unique, strictly inside (0, 1) (TrajectoryParameterization's
  /// phaseBoundaries()); numIntervals >= 1.
  PhaseMesh(int numIntervals, const std::vector<double>& boundaries);

  int numPhases() const { return static_cast<int>(count_.size()); }
  /// Intervals in all phases.
  int numIntervals() const { return firstInterval_.back(); }
  int intervals(int phase) const { return count_[phase]; }
  /// The global index of the phase's first interval.
  int firstInterval(int phase) const { return firstInterval_[phase]; }
  double start(int phase) const { return edges_[phase]; }
  double end(int phase) const { return edges_[phase + 1]; }
  /// The phase's interval length.
  double step(int phase) const { return (end(phase) - start(phase)) / count_[phase]; }
  /// The normalized time `index` / `parts` of the way through the phase (exactly its end at
  /// index == parts).
  double at(int phase, int index, int parts) const;
  /// The phase holding s in [0, 1]: at a boundary the one before it on Side::Before, the one
  /// after it otherwise.
  int phaseAt(double s, Side side) const;
  /// Every interval's ends, each once: 0, ..., 1.
  std::vector<double> knots() const;

 private:
  std::vector<double> edges_{0.0, 1.0};  // 0, the boundaries, 1
  std::vector<int> count_{1};
  std::vector<int> firstInterval_{0, 1};
};

/// The linkage rows of a scheme whose variables are (3 p + c) n + i (point p, c = 0: q, 1: dq/ds,
/// 2: d2q/ds2; coordinate i): at boundary b, rows firstRow + (2 b + c) n + i make q and dq/ds of
/// its two points, `boundaryPoints[b]` = (the end of the phase before, the start of the phase
/// after), equal; d2q/ds2 stays free to jump.
void appendLinkageRows(int firstRow, int n, const std::vector<std::pair<int, int>>& boundaryPoints,
                       std::vector<Eigen::Triplet<double>>& triplets);
/// The name of linkage row `row` (counted from the first linkage row) of `mesh`'s boundaries.
std::string linkageRowName(const PhaseMesh& mesh, int row, int n);
/// What a point's side says in a variable's name: which phase a boundary's point belongs to.
std::string sideSuffix(Side side);

}  // namespace spacetime
