#pragma once
#include "Core/Problem/TrajectoryParameterization.h"

namespace spacetime {

/// Piecewise cubic Bezier curves on a uniform mesh of M segments, joined C1: the seed's
/// trajectory representation.
///
/// Method: each coordinate is, on segment j = [s_j, s_{j+1}] (h = 1/M, t = (s - s_j) / h), the
/// cubic Hermite interpolant of the node values q_j, q_{j+1} and node slopes v_j, v_{j+1}
/// (v = dq/ds, normalized time). That is the Bezier segment with control points q_j,
/// q_j + h v_j / 3, q_{j+1} - h v_{j+1} / 3, q_{j+1}; the node slopes being shared by the two
/// segments at a node makes the C1 joints structural, so no linear constraints are needed
/// (Farin 2002, "Curves and Surfaces for CAGD: A Practical Guide", 5th ed., Morgan Kaufmann, on
/// C1 piecewise Bezier curves; de Boor 1978, "A Practical Guide to Splines", Springer, on
/// piecewise cubic Hermite interpolation).
///
/// Variables: per node j = 0..M the values q_j then the slopes v_j, each n coordinates:
/// x[(2 j) n + i] = q_{j,i}, x[(2 j + 1) n + i] = v_{j,i}.
/// Evaluation points: `points_per_segment` Gauss-Legendre points per segment with their weights
/// (g points are exact for integrands of degree 2g - 1). The default 2 integrates the square of
/// the (linear) q'' of a cubic exactly, keeps the quadrature error O(h^4), and is the count of
/// cubic Hermite collocation (de Boor and Swartz 1973, "Collocation at Gaussian points", SIAM J. Numer. Anal. 10(4)): a path
/// constraint such as UnactuatedDynamics then adds 2 rows per segment per passive coordinate,
/// as many as its 2 new variables; 3 or more points over-constrain such a coordinate (the
/// solver then stalls or reports too few degrees of freedom). Output: nodes and Gauss points.
/// fit(): node values interpolated, node slopes from a 5-point (quartic) difference of q(s)
/// over a stencil h wide (never sampling outside [0, 1]).
///
/// Convergence order: cubics are represented exactly; for smooth q the interpolation error is
/// O(h^4) in q, O(h^3) in q', O(h^2) in q''. The objective of an effort problem (a Ritz method
/// over C1 cubics) converges as O(h^4); the block move (optimum a cubic) is exact on any mesh,
/// the pendulum swing converges at the observed order 4.1 (Tests/Plugins/Parameterizations), the
/// double pendulum swing-up at 4.0 (Tests/Setups/DoublePendulumConvergenceTest.cpp).
class CubicBezier : public TrajectoryParameterization {
 public:
  std::string typeName() const override { return "CubicBezier"; }
  Property<int> num_segments{this, "num_segments", 10, "Number of cubic segments M (at least 1)."};
  Property<int> points_per_segment{this, "points_per_segment", 2,
                                   "Gauss-Legendre evaluation points per segment, 1 to 5 (see the class notes)."};

  void validate() const override;
  void initialize(int numCoordinates) override;
  int numVariables() const override { return 2 * (num_segments + 1) * n_; }
  std::vector<double> evaluationTimes() const override;
  std::vector<double> quadratureWeights() const override;
  KinematicMaps evaluationMaps(int k) const override;
  KinematicMaps mapsAt(double s, Side side) const override;
  Eigen::VectorXd fit(const std::function<Eigen::VectorXd(double s)>& q) const override;
  std::vector<double> outputTimes() const override;
  std::string variableName(int i) const override;
  int meshSize() const override { return num_segments; }
  void setMeshSize(int intervals) override { num_segments = intervals; }

 private:
  int n_ = 0;
};

}  // namespace spacetime
