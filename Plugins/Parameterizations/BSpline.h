#pragma once
#include "Core/Problem/TrajectoryParameterization.h"

namespace spacetime {

/// A clamped B-spline of degree p (3 to 5) on uniform knots: q(s) = sum_j N_{j,p}(s) c_j.
///
/// Method: m control points c_j per coordinate; knot vector with p + 1 zeros, the interior knots
/// u = i / L (i = 1..L-1, L = m - p knot spans) and p + 1 ones, so q(0) = c_0, q(1) = c_{m-1} and
/// q is C^{p-1} (q'' continuous for p >= 3). Basis functions and their first two derivatives by
/// the Cox-de Boor recursion and de Boor's derivative formula (de Boor 1978, "A Practical Guide
/// to Splines", Springer; evaluated as in Piegl and Tiller 1997, "The NURBS Book", 2nd ed.,
/// Springer, algorithm A2.3). Derivatives are w.r.t. normalized time s.
///
/// Variables: x[j n + i] = control point j of coordinate i. No linear constraints.
/// Evaluation points: `points_per_span` Gauss-Legendre points per knot span with their weights
/// (g points are exact for integrands of degree 2g - 1 per span). The default 4 integrates the
/// square of q'' (degree 2p - 4) exactly for every p <= 5, with a quadrature error O(h^8), and
/// keeps the convergence monotone. Fewer points cost less per iteration, but their error of
/// opposite sign makes the objective's convergence non-monotone (Tests/Benchmarks/RESULTS.md).
/// Limitation: the evaluation points serve both the quadrature and path constraints. A path
/// constraint on a passive coordinate (UnactuatedDynamics) adds g rows per span while the spline
/// has one new variable per span, so g >= 2 over-constrains that coordinate and g = 1 (one
/// midpoint per span) integrates too weakly (the law holds at the midpoints only). BSpline is
/// meant for fully actuated problems; use CubicBezier or a collocation scheme otherwise.
/// Output: the knots and the Gauss points. fit(): least squares of the control points against
/// q(s) sampled at the knots and p + 1 Gauss points per span (values only, so kinks in q(s)
/// do not produce spikes).
///
/// Convergence order (h = 1/L): polynomials of degree <= p are represented exactly; for smooth q
/// the approximation error is O(h^{p+1}) in q, O(h^p) in q', O(h^{p-1}) in q''. The objective of
/// an effort problem (a Ritz method) converges as O(h^{2(p-1)}): h^4 for cubics; the block move
/// (optimum a cubic) is exact on any mesh, the pendulum swing converges at the observed orders
/// 4.2 (p = 3) and 6.7 (p = 4) (Tests/Plugins/Parameterizations), the double pendulum swing-up
/// at 4.3 (p = 3) and 6.9 (p = 4) (Tests/Setups/DoublePendulumConvergenceTest.cpp).
class BSpline : public TrajectoryParameterization {
 public:
  std::string typeName() const override { return "BSpline"; }
  Property<int> degree{this, "degree", 3, "Polynomial degree p, 3 to 5."};
  Property<int> num_control_points{this, "num_control_points", 12,
                                   "Control points per coordinate m (at least degree + 1)."};
  Property<int> points_per_span{this, "points_per_span", 4,
                                "Gauss-Legendre evaluation points per knot span, 1 to 6 (see the class notes)."};

  void validate() const override;
  void initialize(int numCoordinates) override;
  int numVariables() const override { return num_control_points * n_; }
  std::vector<double> evaluationTimes() const override;
  std::vector<double> quadratureWeights() const override;
  KinematicMaps evaluationMaps(int k) const override;
  KinematicMaps mapsAt(double s, Side side) const override;
  Eigen::VectorXd fit(const std::function<Eigen::VectorXd(double s)>& q) const override;
  std::vector<double> outputTimes() const override;
  std::string variableName(int i) const override;
  /// Knot spans: num_control_points - degree.
  int meshSize() const override { return num_control_points - degree; }
  void setMeshSize(int spans) override { num_control_points = spans + degree; }

  /// Number of knot spans L = m - p.
  int numSpans() const { return num_control_points - degree; }
  /// The knot vector (m + p + 1 knots).
  std::vector<double> knots() const;
  /// First control point index with a nonzero basis function at s, and the p + 1 nonzero basis
  /// functions there with their first and second derivatives: basis[d][r] is the d-th derivative
  /// of N_{first + r, p}(s).
  int basisAt(double s, std::vector<std::vector<double>>& basis) const;

 private:
  int n_ = 0;
};

}  // namespace spacetime
