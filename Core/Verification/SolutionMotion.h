#pragma once
/// @file A solution as functions of time: what the ForwardDynamicsVerifier replays and compares
/// with. Either the parameterization itself (exact at any time, built by SpacetimeTool from the
/// SpacetimeProblem) or a solution file's samples, interpolated (interpolateSolution).
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "Core/Model/Model.h"
#include "Core/Trajectory/Side.h"
#include "Core/Trajectory/Trajectory.h"

namespace spacetime {

/// The solution at one time.
struct MotionSample {
  Eigen::VectorXd q, qd, qdd;  ///< coordinate order
  /// The generalized force of every coordinate (`<coordinate path>/generalized_force`). The
  /// verifier applies only the actuated coordinates' entries; the unactuated coordinates are free.
  Eigen::VectorXd tau;
  /// Contact forces (ground frame, N) at markers, one per contact force column triple; zero
  /// outside their phase.
  std::vector<MarkerForce> markerForces;
};

/// The solution on [initialTime, finalTime] as functions of time.
struct SolutionMotion {
  double initialTime = 0;
  double finalTime = 0;
  /// Times at which the motion or the forces may have a kink or a jump (sample times, mesh
  /// nodes); the integrator never steps across one.
  std::vector<double> breakpoints;
  /// Fills `out` at time t (clamped to [initialTime, finalTime]) on `side` of it: at a phase
  /// boundary the accelerations and forces may jump. May throw Error.
  std::function<void(double t, Side side, MotionSample& out)> evaluate;
  /// Where the functions come from, for reports ("parameterization", "interpolated samples").
  std::string source;
  /// True when the functions interpolate samples (the breakpoints): exact only there, so the
  /// backward error is measured at them, not between.
  bool interpolated = false;
  /// For interpolated samples: how their speeds relate to their values
  /// (TrajectoryParameterization::fileKinematics(): "integrated" or "central_differences").
  std::string kinematics = "integrated";
};

/// One marker force in a solution file: the columns `<group>/<marker>/force_x`, `force_y`,
/// `force_z` (SolutionColumns.h; ground frame, N, zero where the constraint applies none).
struct ContactForceColumns {
  std::string group;
  std::string marker;
  int markerIndex = 0;                ///< Model::markerIndex(marker)
  int columns[3] = {-1, -1, -1};      ///< column indices of force_x, force_y, force_z
};

/// The marker force columns of a trajectory (those whose last segment starts with "force_"), in
/// column order of their first component. Throws Error for such a column that is not
/// `<group>/<marker>/force_{x,y,z}`, a triple missing a component, or a marker the model does
/// not have.
std::vector<ContactForceColumns> findContactForceColumns(const Trajectory& trajectory, const Model& model);

/// The contact forces of a trajectory at any time, by monotone cubic (Fritsch-Carlson, PCHIP)
/// interpolation of each column: no overshoot at the jumps of phase boundaries, and a force that
/// is zero over a run of samples stays exactly zero there. Clamped outside the samples. Throws
/// Error as findContactForceColumns does.
std::function<void(double t, std::vector<MarkerForce>& out)> interpolateContactForces(const Trajectory& trajectory,
                                                                                      const Model& model);

/// The solution as a file holds it (solution.sto), interpolated between its samples
/// consistently with the parameterizations that write such files:
/// - q and q' by cubic Hermite interpolation of `<path>/value` and `<path>/speed` (exact for a
///   motion that is cubic between samples: Hermite-Simpson's, a cubic B-spline's); a natural
///   cubic spline of the values and its derivative where the speed column is missing;
/// - q'' by AccelerationInterpolant of `<path>/accel` and the speeds (a natural cubic spline of
///   the accelerations without speeds; the Hermite interpolant's second derivative without
///   accelerations);
/// - tau: when every coordinate has value, speed and accel, inverse dynamics of the
///   interpolated (q, q', q'', contact forces) plus the file's own departure from it at the
///   samples, tau_k - ID(q_k, q'_k, q''_k, F_k), interpolated linearly: so tau(t_k) is the file's
///   tau_k exactly and between samples it follows the motion as the parameterization's does (a
///   natural cubic spline of tau_k rings at the kinks tau has at mesh nodes). Otherwise natural
///   cubic splines of `<path>/generalized_force`. Zero for
///   an unactuated coordinate without the column;
/// - contact forces as interpolateContactForces.
/// The accelerations being made consistent with the speeds, a file whose accelerations disagree
/// with its speeds passes on that count: PiecewiseLinear's one-sided speed at t = 0 (its first
/// order "at rest") is absorbed in the first interval, so `verify` of particle_A's file reports
/// less error than the exact replay after the solve. What it does check: the
/// file's tau against its motion at every sample, and the motion's values against its speeds.
/// Breakpoints: the sample times. `model` must outlive the result, whose evaluate() is not
/// thread-safe. Throws Error naming the first missing column: `/value` of every coordinate,
/// `/generalized_force` of every actuated one; or if the file has fewer than 2 rows or is in
/// degrees.
SolutionMotion interpolateSolution(const Trajectory& trajectory, const Model& model);

namespace interpolation {

/// A natural cubic spline through (x_i, y_i), x strictly increasing; linear for 2 points,
/// constant for 1; clamped (constant) outside [x_0, x_n].
class NaturalCubicSpline {
 public:
  NaturalCubicSpline() = default;
  NaturalCubicSpline(std::vector<double> x, std::vector<double> y);
  double value(double t) const;
  double derivative(double t) const;
  double secondDerivative(double t) const;

 private:
  std::vector<double> x_, y_, m_;  // m: second derivatives at the knots
};

/// A piecewise cubic Hermite interpolant of values y_i and slopes d_i at x_i; clamped outside.
class CubicHermite {
 public:
  CubicHermite() = default;
  CubicHermite(std::vector<double> x, std::vector<double> y, std::vector<double> slopes);
  double value(double t) const;
  double derivative(double t) const;
  double secondDerivative(double t) const;

 private:
  std::vector<double> x_, y_, d_;
};

/// Linear interpolation between (x_i, y_i); clamped outside.
class PiecewiseLinear {
 public:
  PiecewiseLinear() = default;
  PiecewiseLinear(std::vector<double> x, std::vector<double> y);
  double value(double t) const;

 private:
  std::vector<double> x_, y_;
};

/// Accelerations between samples consistent with the speeds: on each [x_k, x_{k+1}] the
/// quadratic through a_k and a_{k+1} whose integral is v_{k+1} - v_k. It reproduces exactly
/// every acceleration that is linear between samples (a cubic B-spline sampled at least at its
/// knots, PiecewiseLinear's between interior nodes) and Hermite-Simpson's quadratic
/// accelerations sampled at nodes and midpoints (when its defects hold, the speeds' change over
/// each half interval is the quadratic's integral there).
class AccelerationInterpolant {
 public:
  AccelerationInterpolant() = default;
  AccelerationInterpolant(std::vector<double> x, std::vector<double> accelerations, const std::vector<double>& speeds);
  double value(double t) const;

 private:
  std::vector<double> x_, a_, c_;  // c_k: the bubble s (1 - s) coefficient on interval k
};

/// The monotone piecewise cubic Hermite interpolant (Fritsch & Carlson 1980, slopes as in
/// Fritsch & Butland 1984 / SciPy's PchipInterpolator).
CubicHermite monotoneCubic(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace interpolation

}  // namespace spacetime
