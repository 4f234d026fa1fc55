#pragma once
/// @file How far a replay strays from the solution it replays, gathered time by time.
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "Core/Model/Model.h"
#include "Core/Verification/SolutionMotion.h"
#include "Core/Verification/VerificationReport.h"

namespace spacetime {

/// What the backward error of each coordinate is a share of: on an unactuated coordinate the
/// model's weight M g (without gravity, the actuated coordinates' scale); on an actuated one the
/// largest actuated generalized force the motion uses (1 N if it uses none), so that a 5% error in
/// an arm's torques is 5% whatever its weight.
struct BackwardErrorScales {
  Eigen::VectorXd perCoordinate;
  std::vector<std::string> names;  ///< "the weight M g", "the largest actuated force", "1 N"
};
/// The scales of `model` for `motion` sampled at `times`.
BackwardErrorScales backwardErrorScales(const Model& model, const SolutionMotion& motion,
                                        const std::vector<double>& times);

/// Keeps in `report` the largest backward error so far, as a share of its coordinate's scale: at
/// time t, per coordinate, the force the motion `needed` by inverse dynamics and did not get (all
/// of it on an unactuated coordinate, the difference from `tau` on an actuated one). A NaN counts
/// as infinite. Returns, per coordinate in `lacking`, that force over its scale.
void recordBackwardError(const Model& model, const Eigen::VectorXd& needed, const Eigen::VectorXd& tau, double t,
                         const BackwardErrorScales& scales, VerificationReport& report, Eigen::VectorXd& lacking);

/// Gathers, over a replay's output times in order, per coordinate the maximum and RMS of
/// |replayed q - solution q|, the first time it exceeds the tolerance plus what the motion
/// explains (ExplainedDrift, times the motion's amplification of deviations), and (unactuated
/// coordinates) the residual of the physical law: the generalized force that the solution's
/// motion needs there by inverse dynamics (with its contact forces) and that nothing supplies.
/// It also splits the replay into segments at its restarts. Writes into the report it is given:
/// coordinates, first exceedance, segments, times, solutionQ, replayedQ and backwardErrorShare.
class DeviationAccumulator {
 public:
  /// `report` and `scales` must outlive this; `outputTimes` are the replay's (the first is its
  /// start). `maxCoordinateError` is the tolerance (rad or m).
  DeviationAccumulator(const Model& model, double maxCoordinateError, const std::vector<double>& outputTimes,
                       const BackwardErrorScales& scales, VerificationReport& report);
  /// Records output time k (in order, from 0): the replay's q (the first numCoordinates values of
  /// `replayed`) against `solution`, the solution's sample at that time; `explained` is, per
  /// coordinate, the drift the motion explains there (added to the tolerance), `amplification`
  /// how many times the motion has amplified a deviation since the last restart.
  void record(int k, const double* replayed, const MotionSample& solution, const Eigen::VectorXd& explained,
              double amplification);
  /// Ends the current segment at output time k (a restart) and begins the next there.
  void restartAt(int k);
  /// Ends the last segment at the last output time recorded (failed if `integratorFailed`) and
  /// completes the report: the times reached, the RMS values, the overall maximum.
  void finish(bool integratorFailed);

 private:
  const Model& model_;
  double tolerance_;
  const BackwardErrorScales& scales_;
  const std::vector<double>& outputTimes_;
  VerificationReport& report_;
  bool anyUnactuated_ = false;
  std::vector<double> sumSquares_, residualSquares_;
  std::unique_ptr<ModelData> data_;  // for the residual's inverse dynamics
  Eigen::VectorXd needed_, lacking_;
  VerificationSegment segment_;
  int rows_ = 0;  // output times recorded
};

}  // namespace spacetime
