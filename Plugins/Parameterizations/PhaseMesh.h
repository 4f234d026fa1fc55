#pragma once
/// @file The mesh a collocation scheme lays over [0, 1] when a contact schedule splits it into
/// phases (not a component).
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Sparse>

#include "Core/Common/Error.h"
#include "Core/Problem/TrajectoryParameterization.h"
#include "Core/Trajectory/Side.h"

namespace spacetime {

/// A mesh of about N intervals on normalized time [0, 1], split into phases at the given
/// boundaries (Betts 2010, "Practical Methods for Optimal Control and Estimation Using Nonlinear
/// Programming", 2nd ed., SIAM, sec. 4.7, on multi-phase problems): phase g spans
/// [start(g), end(g)] with intervals(g) uniform intervals, N times its length rounded by largest
/// remainder (so the counts add up to N) and at least 1 (so a short phase may add one). Without
/// boundaries it is N uniform intervals, its times computed exactly as i / N.
///
/// Mesh refinement (split()) halves chosen intervals, so a phase's knots lie on a dyadic grid:
/// knot k of phase g is index(k) / denominator(g) of the way through it, computed as
/// start + (end - start) * index / denominator. Doubling index and denominator gives the same
/// correctly rounded quotient, so an interval that is never split keeps its times bit for bit.
class PhaseMesh {
 public:
  PhaseMesh() = default;
  /// `boundaries` sorted, unique, strictly inside (0, 1) (TrajectoryParameterization's
  /// phaseBoundaries()); numIntervals >= 1.
  PhaseMesh(int numIntervals, const std::vector<double>& boundaries);
  /// The uniform mesh of (numIntervals, boundaries), then each round of `splits` applied in order
  /// (split()). Throws Error as split() does.
  static PhaseMesh refined(int numIntervals, const std::vector<double>& boundaries,
                           const std::vector<std::vector<int>>& splits);

  int numPhases() const { return static_cast<int>(knots_.size()); }
  /// Intervals in all phases.
  int numIntervals() const { return firstInterval_.back(); }
  int intervals(int phase) const { return static_cast<int>(knots_[phase].size()) - 1; }
  /// The global index of the phase's first interval.
  int firstInterval(int phase) const { return firstInterval_[phase]; }
  double start(int phase) const { return edges_[phase]; }
  double end(int phase) const { return edges_[phase + 1]; }
  /// Knot k (0 .. intervals(phase)) of the phase: its start at 0, its end at intervals(phase).
  double node(int phase, int k) const { return at(phase, knots_[phase][k], denominator_[phase]); }
  /// The middle of the phase's interval k.
  double midpoint(int phase, int k) const {
    return at(phase, knots_[phase][k] + knots_[phase][k + 1], 2 * denominator_[phase]);
  }
  /// The length of the phase's interval k (the uniform step (end - start) / N unless split).
  double length(int phase, int k) const {
    return static_cast<double>(span(phase, k)) * ((end(phase) - start(phase)) / denominator_[phase]);
  }
  /// `fraction` of the phase's finest grid step times interval k's span in it: fraction times
  /// length(phase, k), computed for a uniform phase as fraction / N * (end - start).
  double scaledLength(int phase, int k, double fraction) const {
    return fraction / denominator_[phase] * static_cast<double>(span(phase, k)) * (end(phase) - start(phase));
  }
  /// Where s in [0, 1] lies: its phase (phaseAt(s, side)), its interval in the phase and the
  /// fraction t in [0, 1] of that interval.
  struct Location {
    int phase, interval;
    double t;
  };
  Location locate(double s, Side side) const;
  /// The phase holding s in [0, 1]: at a boundary the one before it on Side::Before, the one
  /// after it otherwise.
  int phaseAt(double s, Side side) const;
  /// The normalized times at which interval `k` (a global index, knots() order) starts and ends.
  std::pair<double, double> intervalSpan(int k) const;
  /// Every interval's ends, each once: 0, ..., 1.
  std::vector<double> knots() const;
  /// This mesh with the given intervals (global indices, in knots() order) halved at their
  /// middles; the phase boundaries stay knots. Throws Error for an index outside the mesh.
  PhaseMesh split(const std::vector<int>& intervals) const;

 private:
  /// The normalized time `index` / `parts` of the way through the phase (exactly its end at
  /// index == parts).
  double at(int phase, long long index, long long parts) const;
  long long span(int phase, int k) const { return knots_[phase][k + 1] - knots_[phase][k]; }
  void countIntervals();
  std::vector<double> edges_{0.0, 1.0};  // 0, the boundaries, 1
  std::vector<std::vector<long long>> knots_{{0, 1}};  // per phase: knot indices over denominator_
  std::vector<long long> denominator_{1};
  std::vector<int> firstInterval_{0, 1};
};

/// The linkage rows of a scheme whose variables are (3 p + c) n + i (point p, c = 0: q, 1: dq/ds,
/// 2: d2q/ds2; coordinate i): at boundary b, rows firstRow + (2 b + c) n + i make q and dq/ds of
/// its two points, `boundaryPoints[b]` = (the end of the phase before, the start of the phase
/// after), equal; d2q/ds2 stays free to jump.
void appendLinkageRows(int firstRow, int n, const std::vector<std::pair<int, int>>& boundaryPoints,
                       std::vector<Eigen::Triplet<double>>& triplets);
/// Linkage row `row` (counted from the first linkage row) of `mesh`'s boundaries, for diagnostics.
TrajectoryParameterization::LinearRowDescription describeLinkageRow(const PhaseMesh& mesh, int row, int n);
/// What a point's side says in a variable's name: which phase a boundary's point belongs to.
std::string sideSuffix(Side side);

/// A scheme's splitIntervals(): appends the round to `splits` and rebuilds the mesh with `build`;
/// for an interval the mesh does not have (Error) it takes the round out again, rebuilds and
/// rethrows, so nothing changes.
template <class Build>
void appendSplitRound(std::vector<std::vector<int>>& splits, const std::vector<int>& intervals, Build build) {
  splits.push_back(intervals);
  try {
    build();
  } catch (const Error&) {
    splits.pop_back();
    build();
    throw;
  }
}

}  // namespace spacetime
