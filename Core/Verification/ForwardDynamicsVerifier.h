#pragma once
/// @file The forward-dynamics verifier: does a spacetime solution replay physically?
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "Core/Component/Component.h"
#include "Core/Model/Model.h"
#include "Core/Trajectory/Trajectory.h"
#include "Core/Verification/SolutionMotion.h"

namespace spacetime {

/// How far one coordinate's replay strayed from the solution.
struct CoordinateDeviation {
  std::string name;  ///< "q1"
  std::string path;  ///< "/jointset/shoulder/q1"
  bool rotational = true;  ///< rad (else m)
  bool actuated = false;
  double maxError = 0;  ///< max over the fine grid of |replayed q - solution q|
  double rmsError = 0;  ///< root mean square over the fine grid
  double timeOfMax = 0;
  /// The first grid time at which |error| exceeded max_coordinate_error; NaN: never.
  double firstExceedance = std::numeric_limits<double>::quiet_NaN();
  /// Unactuated coordinates only (NaN otherwise): the generalized force the solution's motion
  /// needs there by inverse dynamics (with its contact forces) on the fine grid, which nothing
  /// supplies; zero at the evaluation points of a converged solution, and between them only as
  /// far as the parameterization is consistent.
  double maxResidual = std::numeric_limits<double>::quiet_NaN();
  double rmsResidual = std::numeric_limits<double>::quiet_NaN();
  double timeOfMaxResidual = std::numeric_limits<double>::quiet_NaN();
};

/// One stretch of the replay between restarts.
struct VerificationSegment {
  double start = 0, end = 0;
  double maxError = 0;  ///< over all coordinates
  bool passed = true;
};

/// CVODES's counters over the whole replay.
struct IntegratorStatistics {
  long steps = 0;
  long rhsEvaluations = 0;       ///< including those of the difference-quotient Jacobian
  long jacobianEvaluations = 0;
  long errorTestFailures = 0;
  long nonlinearConvergenceFailures = 0;
  double seconds = 0;
};

/// What a verification found.
struct VerificationReport {
  bool passed = false;
  std::string source;       ///< SolutionMotion::source
  std::string integrator;   ///< "bdf" or "adams"
  double relativeTolerance = 0, absoluteTolerance = 0, maxCoordinateError = 0, outputStep = 0;
  std::vector<double> restartTimes;  ///< the restarts made (restart_times and phase boundaries)
  double initialTime = 0, finalTime = 0;
  double maxError = 0;  ///< over all coordinates and the whole grid
  /// The coordinate that exceeded the tolerance first (-1: none), when, and by how much.
  int firstCoordinate = -1;
  double firstTime = std::numeric_limits<double>::quiet_NaN();
  double firstError = 0;
  /// Non-empty when the integrator (or the model's forward dynamics) failed; the replay ends
  /// at integratorFailureTime and the report covers the grid up to there.
  std::string integratorFailure;
  double integratorFailureTime = std::numeric_limits<double>::quiet_NaN();
  /// Further reasons to fail found outside the replay (e.g. the tool's time-range check).
  std::vector<std::string> problems;
  std::vector<CoordinateDeviation> coordinates;  ///< coordinate order
  std::vector<VerificationSegment> segments;
  IntegratorStatistics statistics;
  /// The fine grid and, per grid time (rows) and coordinate (columns), q of the solution and of
  /// the replay (rows up to the last time reached).
  std::vector<double> times;
  Eigen::MatrixXd solutionQ, replayedQ;
};

/// Replays a solution by forward dynamics and compares: the spacetime solution satisfies the
/// physical law only at its evaluation points; this checks that its forces, fed to an ordinary
/// forward simulation, reproduce its motion.
///
/// The replay starts from the solution's q and q' at the initial time and integrates the full
/// model, M(q) q'' = tau - C(q, q') + G(q) + sum_i J_i^T F_i (Model::forwardDynamics), with
/// SUNDIALS CVODES (BDF or Adams, Newton iteration with a dense linear solver, the setup's
/// tolerances). tau holds the solution's generalized forces of the ACTUATED coordinates only
/// (the unactuated ones are free, their tau zero); F_i are the solution's contact forces at their
/// markers. The forces are those of the SolutionMotion: the parameterization's own, evaluated
/// exactly at any time, after a solve; a file's samples, interpolated, in `verify`. The
/// integrator never steps across a breakpoint (sample time) of the motion.
///
/// On the fine grid t0, t0 + output_step, ..., tf it compares the replayed q with the
/// solution's: per coordinate the maximum and RMS deviation and the first time
/// max_coordinate_error is exceeded; and, for unactuated coordinates, the residual of the
/// physical law (CoordinateDeviation::maxResidual). At each restart time (restart_times, and
/// the contact phase boundaries when restart_at_phase_boundaries) the replay resets its state to
/// the solution's, and each stretch is reported as a segment. Passed: every |error| <=
/// max_coordinate_error and the integrator reached tf.
class ForwardDynamicsVerifier : public ComponentOfKind<ForwardDynamicsVerifier> {
 public:
  static constexpr const char* kKind = "Verifier";
  std::string typeName() const override { return "ForwardDynamicsVerifier"; }

  Property<bool> enabled{this, "enabled", true, "Verify after each solve (spacetime-tool verify runs it regardless)."};
  Property<std::string> integrator{this, "integrator", "bdf",
                                   "CVODES linear multistep method: bdf or adams (Newton iteration, dense "
                                   "linear solver)."};
  Property<double> relative_tolerance{this, "relative_tolerance", 1e-8, "CVODES relative error tolerance."};
  Property<double> absolute_tolerance{this, "absolute_tolerance", 1e-10,
                                      "CVODES absolute error tolerance (rad, m, rad/s, m/s)."};
  Property<double> max_coordinate_error{this, "max_coordinate_error", 1e-3,
                                        "Largest allowed |replayed q - solution q| of any coordinate over the "
                                        "whole duration (rad or m)."};
  Property<bool> restart_at_phase_boundaries{this, "restart_at_phase_boundaries", false,
                                             "Restart from the solution's state at each contact phase boundary "
                                             "(for unstable motions; no effect without contact phases)."};
  Property<std::vector<double>> restart_times{this, "restart_times", {},
                                              "Times (s) at which the replay restarts from the solution's state "
                                              "(for unstable motions); each stretch is reported separately."};
  Property<double> output_step{this, "output_step", 1e-3,
                               "Step (s) of the fine grid on which q is compared and the residual checked."};

  void validate() const override;

  /// Replays `motion` on `model` and compares (see the class comment). `phaseBoundaries` are
  /// the contact phases' start and end times: breakpoints always (the contact forces jump
  /// there), restart points when restart_at_phase_boundaries.
  /// Restart times outside (t0, tf) are ignored. Throws Error if the motion does not fit the model
  /// or CVODES cannot be set up; an integration failure is a failed report, not an exception.
  VerificationReport verify(const Model& model, const SolutionMotion& motion,
                            const std::vector<double>& phaseBoundaries = {}) const;
};

/// The verification's one-line verdict: "passed, max |q error| ..." or, for a failure, which
/// coordinate diverged first and when (or why the replay stopped), e.g.
/// "coordinate q (/jointset/pin/q) diverged first, at t = 0.412 s: |q error| 0.0011 rad > 0.001".
std::string verificationSummaryLine(const VerificationReport& report);

/// The report as a JSON object (the `verification` object of summary.json): passed, source,
/// tolerances, max_error, first_exceedance, per-coordinate deviations, segments, integrator
/// statistics, problems.
std::string verificationJson(const VerificationReport& report);

/// verification.sto's table: time, then per coordinate `<path>/value` (the solution's q) and
/// `<path>/replayed_value` (the replay's), over the grid times reached.
Trajectory verificationTrajectory(const VerificationReport& report);

}  // namespace spacetime
