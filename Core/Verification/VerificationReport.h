#pragma once
/// @file What a forward-dynamics verification found, and its text forms (summary line, JSON,
/// verification.sto's table).
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "Core/Trajectory/Trajectory.h"
#include "Core/Verification/CvodesIntegrator.h"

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
  /// The drift the motion explains (ExplainedDrift times the motion's amplification) at
  /// timeOfMax, and its largest value over the grid.
  double explainedAtMax = 0;
  double maxExplained = 0;
  /// The first grid time at which |error| exceeded max_coordinate_error plus the drift the motion
  /// explains; NaN: never.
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
  /// The largest amplification of a deviation the motion showed in it (1: none measured).
  double amplification = 1;
  bool passed = true;
};

/// What a verification found.
struct VerificationReport {
  bool passed = false;
  std::string source;       ///< SolutionMotion::source
  std::string integrator;   ///< "bdf" or "adams"
  double relativeTolerance = 0, absoluteTolerance = 0, maxCoordinateError = 0, outputStep = 0;
  std::vector<double> restartTimes;  ///< the restarts made (restart_times, phase boundaries, automatic)
  double initialTime = 0, finalTime = 0;
  double maxError = 0;  ///< over all coordinates and the whole grid
  /// The coordinate whose replay departed first by more than max_coordinate_error and the drift
  /// the motion explains (-1: none), when, by how much, and what was explained there.
  int firstCoordinate = -1;
  double firstTime = std::numeric_limits<double>::quiet_NaN();
  double firstError = 0, firstExplained = 0;
  /// The largest amplification of a small deviation the motion showed within a window.
  double maxAmplification = 1;
  /// Non-empty when the integrator (or the model's forward dynamics) failed; the replay ends
  /// at integratorFailureTime and the report covers the grid up to there.
  std::string integratorFailure;
  double integratorFailureTime = std::numeric_limits<double>::quiet_NaN();
  /// Ctrl-C (interruptionRequested()) stopped the replay at integratorFailureTime: the report
  /// covers the grid up to there and does not pass, and says nothing of the rest.
  bool interrupted = false;
  /// The backward error: the largest generalized force the solution's motion needs by inverse
  /// dynamics (with its contact forces) and does not get, over the grid: on an unactuated
  /// coordinate all of it, on an actuated one its difference from the solution's tau (N or N m);
  /// where, and its scale (residualScale(): M |g|; without gravity the largest actuated force the
  /// motion uses, or 1 N), named for messages.
  double maxBackwardError = 0;
  double timeOfMaxBackwardError = std::numeric_limits<double>::quiet_NaN();
  int backwardErrorCoordinate = -1;
  double backwardErrorScale = 1, maxBackwardErrorShare = 0;  ///< the tolerance, a share of the scale
  std::string backwardErrorScaleName = "the weight M g";
  /// A solution file's kinematic defect (`verify` only): the largest departure of a coordinate's
  /// values from the integral of its speeds over any run of sample intervals, per interval
  /// q_{k+1} - q_k against h/2 (q'_k + q'_{k+1}) + h^2/12 (q''_k - q''_{k+1}) (exact for a
  /// quartic) summed over the run, as a share of the coordinate's span of motion (its largest
  /// minus smallest value); the run's start, the coordinate (-1: not measured), and the tolerance.
  double maxKinematicDefectShare = 0;
  double timeOfMaxKinematicDefect = std::numeric_limits<double>::quiet_NaN();
  int kinematicDefectCoordinate = -1;
  double maxKinematicDefectAllowed = 0;
  /// Further reasons to fail found outside the replay (e.g. the tool's time-range check).
  std::vector<std::string> problems;
  std::vector<CoordinateDeviation> coordinates;  ///< coordinate order
  std::vector<VerificationSegment> segments;
  IntegratorStatistics statistics;
  /// The fine grid and, per grid time (rows) and coordinate (columns), q of the solution and of
  /// the replay (rows up to the last time reached).
  std::vector<double> times;
  Eigen::MatrixXd solutionQ, replayedQ;
  /// Per grid time, the largest force the motion lacks there over the scale (backwardErrorScale):
  /// the backward error over time. For a file's samples interpolated, between the samples this
  /// holds the interpolation's error too (the verdict measures at the samples).
  std::vector<double> backwardErrorShare;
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
/// `<path>/replayed_value` (the replay's), then `backward_error_share`, over the grid times
/// reached.
Trajectory verificationTrajectory(const VerificationReport& report);

}  // namespace spacetime
