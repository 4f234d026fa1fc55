#pragma once
#include "Core/Problem/TrajectoryParameterization.h"
#include "Plugins/Parameterizations/PhaseMesh.h"

namespace spacetime {

/// Hermite-Simpson direct collocation, separated form, on a uniform mesh of N intervals (per phase), with
/// q, dq/ds and d2q/ds2 as variables at the nodes and the interval midpoints (Kelly 2017, "An
/// Introduction to Trajectory Optimization: How to Do Your Own Direct Collocation", SIAM Review
/// 59(4), sec. 4; Betts 2010, "Practical Methods for Optimal Control and Estimation Using
/// Nonlinear Programming", 2nd ed., SIAM, ch. 4; the transcription OpenSim Moco calls
/// "hermite-simpson", Dembia et al. 2020, PLOS Comput. Biol. 16(12): e1008493).
///
/// Method: the chain q' = v, v' = a in normalized time (h = 1/N); per interval k (nodes k,
/// k + 1, midpoint m) and coordinate four linear defects:
///   q_{k+1} - q_k - h/6 (v_k + 4 v_m + v_{k+1}) = 0        (Simpson)
///   q_m - (q_k + q_{k+1})/2 - h/8 (v_k - v_{k+1}) = 0      (Hermite midpoint)
/// and the same two for v with a. They do not involve the final time. The physical law and the
/// integrands are evaluated at the nodes and midpoints (the points' own variables), integrated
/// with Simpson's weights h/6, 4h/6, h/6 per interval.
///
/// Variables: points j = 0..2N (even j: node j/2, odd j: a midpoint), per point the values,
/// then v = dq/ds, then a = d2q/ds2, n each: x[(3 j + c) n + i], c = 0 (q), 1 (v), 2 (a).
/// mapsAt(s) off the points (t = (s - s_k) / h): q is the cubic Hermite interpolant of q_k, v_k,
/// q_{k+1}, v_{k+1}, v the quadratic through v_k, v_m, v_{k+1}, a the quadratic through a_k,
/// a_m, a_{k+1}. When the defects hold, the cubic passes through q_m and its slope is exactly
/// that quadratic v (the interpolation Moco and Kelly use). Cubic q (quadratic v, linear a) is
/// reproduced exactly. fit(): values interpolated at every point, v and a from a 5-point
/// (quartic) difference of q(s) over a stencil h wide (never outside [0, 1]).
/// Output: nodes and midpoints.
///
/// Phases (setPhaseBoundaries(), a contact schedule's touchdowns and takeoffs): the mesh is
/// split there (PhaseMesh), each phase with its own uniform intervals and its own points, so a
/// boundary is a knot with two nodes, the end of the phase before (Side::Before) and the start of
/// the phase after (Side::After). Linkage rows make q and dq/ds continuous across it, and
/// d2q/ds2 may jump (Betts 2010, sec. 4.7). pointInterpolation() is the quadratic of the
/// accelerations, through an interval's node, midpoint and node.
///
/// Convergence order: 4 (local error O(h^5), global O(h^4) in q, v and the objective; Kelly
/// 2017, Betts 2010). The block move (optimum a cubic) is exact on any mesh; the pendulum
/// swing's objective converges at the observed order 3.9 (Tests/Plugins/Parameterizations), the
/// double pendulum swing-up's at 4.1 (Tests/Setups/DoublePendulumConvergenceTest.cpp). The
/// accelerations (so tau) at the nodes and midpoints converge at second order only (pendulum
/// swing-up: 4.5e-3 -> 1.1e-3 from 50 to 100 to 200 intervals; Tests/Setups/PendulumSwingupTest.cpp).
class HermiteSimpsonCollocation : public TrajectoryParameterization {
 public:
  std::string typeName() const override { return "HermiteSimpsonCollocation"; }
  Property<int> num_intervals{this, "num_intervals", 20, "Number of mesh intervals N (at least 1)."};

  void validate() const override;
  void initialize(int numCoordinates) override;
  int numVariables() const override { return 3 * numPoints_ * n_; }
  std::vector<double> evaluationTimes() const override;
  std::vector<double> quadratureWeights() const override;
  std::vector<Side> evaluationSides() const override;
  KinematicMaps evaluationMaps(int k) const override;
  KinematicMaps mapsAt(double s, Side side) const override;
  std::vector<std::pair<int, double>> pointInterpolation(double s, Side side) const override;
  /// Per interval: its nodes and the quadratic's middle Bernstein point, 2 f_m - (f_k + f_k+1) / 2.
  std::vector<std::vector<std::pair<int, double>>> interpolationControlPoints() const override;
  void linearConstraints(SparseRows& A, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  LinearRowDescription describeLinearConstraint(int row) const override;
  Eigen::VectorXd fit(const std::function<Eigen::VectorXd(double s)>& q) const override;
  /// Each point's q, dq/ds and d2q/ds2 as the motion gives them.
  Eigen::VectorXd fitMotion(const std::function<void(double s, Side side, Eigen::VectorXd& q, Eigen::VectorXd& dq,
                                                     Eigen::VectorXd& ddq)>& motion) const override;
  std::vector<double> outputTimes() const override;
  std::string variableName(int i) const override;
  int meshSize() const override { return num_intervals; }
  /// Also drops the splits (the mesh is uniform again).
  void setMeshSize(int intervals) override {
    num_intervals = intervals;
    splits_.clear();
    buildMesh();
  }
  std::vector<double> meshKnots() const override { return mesh_.knots(); }
  bool supportsMeshRefinement() const override { return true; }
  void splitIntervals(const std::vector<int>& intervals) override;

 private:
  /// The mesh of num_intervals, the phase boundaries and the splits, and the points' layout on it.
  void buildMesh();
  /// The normalized time of point j (0 .. 2 intervals) of a phase: a node at even j, a midpoint at odd.
  double pointTime(int phase, int j) const;
  /// The global index of point j (0 .. 2 intervals) of a phase.
  int point(int phase, int j) const { return firstPoint_[phase] + j; }
  int n_ = 0;
  PhaseMesh mesh_;
  std::vector<std::vector<int>> splits_;  // splitIntervals()'s rounds, in order
  std::vector<int> firstPoint_{0};
  int numPoints_ = 0;
};

}  // namespace spacetime
