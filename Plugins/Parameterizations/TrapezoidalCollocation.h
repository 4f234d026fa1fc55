#pragma once
#include "Core/Problem/TrajectoryParameterization.h"
#include "Plugins/Parameterizations/PhaseMesh.h"

namespace spacetime {

/// Trapezoidal direct collocation on a uniform mesh of N intervals, with q, dq/ds and d2q/ds2
/// as variables at the nodes (Betts 2010, "Practical Methods for Optimal Control and Estimation
/// Using Nonlinear Programming", 2nd ed., SIAM, ch. 4; Kelly 2017, "An Introduction to
/// Trajectory Optimization: How to Do Your Own Direct Collocation", SIAM Review 59(4), sec. 3).
///
/// Method: the second-order system is the first-order chain q' = v, v' = a, transcribed with
/// the trapezoidal rule in normalized time (h = 1/N): per interval k and coordinate the linear
/// defects q_{k+1} - q_k - h/2 (v_k + v_{k+1}) = 0 and v_{k+1} - v_k - h/2 (a_k + a_{k+1}) = 0.
/// They do not involve the final time (the problem divides by it). The physical law and the
/// integrands are evaluated at the nodes, where q, q', q'' are the node variables themselves;
/// the trapezoidal weights h/2, h, ..., h, h/2 integrate.
///
/// Variables: per node k = 0..N the values, then v = dq/ds, then a = d2q/ds2, n each:
/// x[(3 k + c) n + i], c = 0 (q), 1 (v), 2 (a).
/// mapsAt(s) between nodes (tau = s - s_k, w = tau / h): a and v linear in w, q the quadratic
/// q_k + v_k tau + (v_{k+1} - v_k) tau^2 / (2h), whose slope is exactly that linear v and which
/// reaches q_{k+1} at the next node because of the defect (the trapezoidal rule integrates the
/// linear v exactly). Quadratic q (linear v, constant a) is reproduced exactly.
/// fit(): node values interpolated, v and a from a 5-point (quartic) difference of q(s) over a
/// stencil h wide (never outside [0, 1]). Output: nodes and interval midpoints.
///
/// Phases (setPhaseBoundaries()): the mesh is split there (PhaseMesh), each phase with its own
/// uniform intervals and nodes, so a boundary has two nodes, the end of the phase before
/// (Side::Before) and the start of the phase after (Side::After), whose q and dq/ds linkage rows
/// make equal while d2q/ds2 may jump (Betts 2010, sec. 4.7). pointInterpolation() is linear
/// between a phase's nodes, as the accelerations are.
///
/// Convergence order: 2 (local error O(h^3), global O(h^2) in q, v and the objective; Betts
/// 2010, Kelly 2017). The block move's objective converges to 12 at the observed order 1.98, the
/// double pendulum swing-up's at 1.97 (Tests/Setups/DoublePendulumConvergenceTest.cpp).
class TrapezoidalCollocation : public TrajectoryParameterization {
 public:
  std::string typeName() const override { return "TrapezoidalCollocation"; }
  Property<int> num_intervals{this, "num_intervals", 20, "Number of mesh intervals N (at least 1)."};

  void validate() const override;
  void initialize(int numCoordinates) override;
  int numVariables() const override { return 3 * numNodes_ * n_; }
  std::vector<double> evaluationTimes() const override;
  std::vector<double> quadratureWeights() const override;
  std::vector<Side> evaluationSides() const override;
  KinematicMaps evaluationMaps(int k) const override;
  KinematicMaps mapsAt(double s, Side side) const override;
  std::vector<std::pair<int, double>> pointInterpolation(double s, Side side) const override;
  void linearConstraints(SparseRows& A, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  LinearRowDescription describeLinearConstraint(int row) const override;
  Eigen::VectorXd fit(const std::function<Eigen::VectorXd(double s)>& q) const override;
  /// Each node's q, dq/ds and d2q/ds2 as the motion gives them.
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
  /// The global index of a phase's node k (0 .. intervals).
  int node(int phase, int k) const { return firstNode_[phase] + k; }
  int n_ = 0;
  PhaseMesh mesh_;
  std::vector<std::vector<int>> splits_;  // splitIntervals()'s rounds, in order
  std::vector<int> firstNode_{0};
  int numNodes_ = 0;
};

}  // namespace spacetime
