#pragma once
/// @file The kind that turns decision variables into a motion.
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "Core/Component/Component.h"
#include "Core/Trajectory/Side.h"

namespace spacetime {

using SparseRows = Eigen::SparseMatrix<double, Eigen::RowMajor>;

/// q, dq/ds and d2q/ds2 at one normalized time s, each an n x numVariables linear map of the
/// parameterization's variables. Derivatives are with respect to s = (t - t0) / (tf - t0);
/// the problem divides by the duration (and its square), which is what frees the final time.
struct KinematicMaps {
  SparseRows position, velocity, acceleration;
};

/// How q(t) is represented by a finite set of variables (spacetime's motion unknowns).
///
/// Every map is linear and constant: all nonlinearity of a spacetime problem lives in inverse
/// dynamics and kinematics, none in the parameterization (design.md).
class TrajectoryParameterization : public ComponentOfKind<TrajectoryParameterization> {
 public:
  static constexpr const char* kKind = "TrajectoryParameterization";

  /// Sets the parameterization up for `numCoordinates` coordinates. Throws InputError.
  virtual void initialize(int numCoordinates) = 0;
  /// Number of variables it owns.
  virtual int numVariables() const = 0;
  /// Normalized times s_k in [0, 1] at which path terms (the physical law) are evaluated.
  virtual std::vector<double> evaluationTimes() const = 0;
  /// Weights w_k such that integral_0^1 f(s) ds ~ sum_k w_k f(s_k).
  virtual std::vector<double> quadratureWeights() const = 0;
  /// The side of each evaluation point, in evaluationTimes() order: where a phase boundary makes
  /// two points share a time, the first is Side::Before and the second Side::After; Either
  /// elsewhere. Default: Either everywhere.
  virtual std::vector<Side> evaluationSides() const;
  /// The maps at the k-th evaluation time (a scheme may use its own stencil there).
  virtual KinematicMaps evaluationMaps(int k) const = 0;
  /// The maps at any normalized time s in [0, 1] (for pose constraints and output), on `side` of
  /// a phase boundary (the accelerations may jump there; q and dq/ds do not).
  virtual KinematicMaps mapsAt(double s, Side side) const = 0;
  /// The weights w_k of the evaluation points (indices into evaluationTimes()) with which a
  /// quantity known at the points, such as a contact force, varies between them as this scheme's
  /// accelerations do: f(s) = sum_k w_k f_k on `side`. Then a law that holds at the points, with
  /// the force on one side and the accelerations on the other, holds between them to the
  /// scheme's order. Default: linear between the two points around s (one at a point's time).
  virtual std::vector<std::pair<int, double>> pointInterpolation(double s, Side side) const;
  /// Combinations of the evaluation points' values (weights over their indices) whose convex
  /// hull holds pointInterpolation()'s curve at every time: each interval's Bernstein control
  /// points (Farin 2002, "Curves and Surfaces for CAGD", 5th ed., ch. 5). A convex condition
  /// imposed on them, such as a force inside its friction cone, holds between the points too.
  /// Default: the points themselves (linear interpolation).
  virtual std::vector<std::vector<std::pair<int, double>>> interpolationControlPoints() const;
  /// Linear constraints lower <= A x <= upper that the scheme itself needs; default none.
  virtual void linearConstraints(SparseRows& A, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;
  /// One of those linear rows, for diagnostics: what it ties, the coordinate it belongs to (or -1),
  /// and the span of normalized time it ties together.
  struct LinearRowDescription {
    std::string what;          ///< e.g. "Simpson defect of q (from dq/ds)"
    int coordinate = -1;
    /// Normalized times, begin == end at a point; NaN for a row without a time.
    double begin = std::numeric_limits<double>::quiet_NaN(), end = begin;
  };
  virtual LinearRowDescription describeLinearConstraint(int row) const;
  /// Variables that represent the trajectory q(s) (interpolation or least-squares fit).
  virtual Eigen::VectorXd fit(const std::function<Eigen::VectorXd(double s)>& q) const = 0;
  /// Normalized times at which the solution is written.
  virtual std::vector<double> outputTimes() const = 0;
  /// How the speeds written at outputTimes() relate to the values, for `verify`'s kinematic
  /// check (the solution file's `kinematics` header entry): "integrated", the speeds integrate to
  /// the values between samples (a motion at most quartic between them: every scheme with a
  /// smooth q); "central_differences", a sample's speed is the central difference of its
  /// neighbours' values, one-sided at the ends (a piecewise linear q, whose slope jumps at them).
  virtual std::string fileKinematics() const { return "integrated"; }
  /// Human-readable name of variable i, for diagnostics.
  virtual std::string variableName(int i) const;
  /// The mesh: how many intervals (segments, knot spans) split [t0, tf]. Mesh continuation solves
  /// on coarser meshes first (SpacetimeTool's mesh_continuation).
  virtual int meshSize() const = 0;
  /// Sets the mesh size (takes effect at the next initialize()). Throws InputError when the
  /// scheme cannot have that many (e.g. a B-spline needs at least one span).
  virtual void setMeshSize(int intervals) = 0;
  /// The mesh's knots in normalized time, 0 = s_0 < ... < s_N = 1: inside an interval the motion
  /// is one polynomial, so its accelerations cannot jump there. Default: N = meshSize() uniform
  /// intervals.
  virtual std::vector<double> meshKnots() const;
  /// Whether splitIntervals() works: a collocation scheme's mesh need not be uniform (mesh
  /// refinement). Default false.
  virtual bool supportsMeshRefinement() const { return false; }
  /// Halves the given intervals (indices into meshKnots()'s intervals, as they are now) at their
  /// middles, at once and at every initialize() after; phase boundaries stay knots. A problem
  /// built over the parameterization before is stale: build it again. Rounds accumulate;
  /// setMeshSize() clears them. Throws Error (and changes nothing) for an interval the mesh does
  /// not have, or when the scheme does not support refinement (the default).
  virtual void splitIntervals(const std::vector<int>& intervals);
  /// Variables that represent a motion known with its derivatives: `motion(s, side, q, dq, ddq)`
  /// fills q, dq/ds and d2q/ds2 at s on `side` of a phase boundary (a previous solution, for a
  /// warm start). Default: fit() of its q.
  virtual Eigen::VectorXd fitMotion(
      const std::function<void(double s, Side side, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq)>&
          motion) const;

  /// Normalized times strictly inside (0, 1) where the accelerations and forces may jump (a
  /// contact schedule's touchdowns and takeoffs; Betts 2010, ch. 4, on phases): a scheme that
  /// supports phases splits the mesh there into phases, each with its own segment of about its
  /// share of the intervals (at least one), makes every boundary a knot, keeps q and dq/ds
  /// continuous across it and lets d2q/ds2 jump. Takes effect at the next initialize(); a scheme
  /// without phases ignores them (its meshKnots() then tell, and the problem warns). Values
  /// outside (0, 1) are dropped, the rest sorted, and values within 1e-12 of another merged.
  void setPhaseBoundaries(std::vector<double> boundaries);
  const std::vector<double>& phaseBoundaries() const { return phaseBoundaries_; }

 private:
  std::vector<double> phaseBoundaries_;
};

}  // namespace spacetime
