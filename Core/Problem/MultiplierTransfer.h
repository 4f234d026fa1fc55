#pragma once
/// @file A solution's multipliers carried to the same components on another mesh: sampled over
/// normalized time, keyed by the row or variable each belongs to, and evaluated at the other
/// mesh's points.
#include <map>
#include <tuple>
#include <vector>

#include <Eigen/Dense>

#include "Core/Problem/Transcription.h"

namespace spacetime {

/// A solution's multipliers without its mesh (SolverResult's lambda, zL, zU). Each is keyed by
/// what it belongs to, in terms that do not change with the mesh: a constraint (by its index in
/// binding order, companions included) and its row within a point, a multi-point constraint's
/// row, the free final time's bounds, a constraint's own variable by the marker and axis its
/// force acts on. A key's samples are in time order, each a value at a normalized time on a side.
///
/// A row at an evaluation point has a multiplier that scales with the point's quadrature weight
/// (the objective's integral and the rows' share of the Lagrangian's gradient there are both
/// O(weight)), so what is sampled is its density, lambda / weight, which varies smoothly in time;
/// an own variable's bound multiplier likewise, with the weight of the point its force acts at.
/// Rows at a point constraint's times and multi-point rows are sampled as they are.
struct MultiplierSamples {
  struct Sample {
    double s = 0;
    Side side = Side::Either;
    double value = 0;
  };
  /// (kind, constraint index, row or marker, axis); kind: 0 a point's row, 1 a multi-point row,
  /// 2 the final time's bounds, 3 an own variable's bounds.
  using Key = std::tuple<int, int, int, int>;
  std::map<Key, std::vector<Sample>> lambda, zL, zU;
};

/// The samples of a solution's multipliers over `transcription`: lambda one per constraint row,
/// zL and zU one per variable (SolverResult's convention). Throws Error when a size differs.
MultiplierSamples sampleMultipliers(const Transcription& transcription, const Eigen::VectorXd& lambda,
                                    const Eigen::VectorXd& zL, const Eigen::VectorXd& zU);

/// `transcription`'s multipliers from samples of another mesh's: each row or bounded variable
/// whose key has samples gets their linear interpolation in time at its point (the nearest
/// sample outside their span), times its weight there; fixed variables get none. Left at zero:
/// keys without samples, and all linear rows: the parameterization's (collocation defects) and
/// the constraints' own (friction cones). Being linear, they do not enter the Hessian, and an
/// interior-point method's first full step sets their multipliers whatever they started at
/// (least-squares values fitted to the rest changed no iteration count: Tests/Benchmarks/RESULTS.md).
void carryMultipliers(const Transcription& transcription, const MultiplierSamples& samples, Eigen::VectorXd& lambda,
                      Eigen::VectorXd& zL, Eigen::VectorXd& zU);

}  // namespace spacetime
