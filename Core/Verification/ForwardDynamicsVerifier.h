#pragma once
/// @file The forward-dynamics verifier: does a spacetime solution replay physically?
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "Core/Component/Component.h"
#include "Core/Model/Model.h"
#include "Core/Trajectory/Trajectory.h"
#include "Core/Verification/DeviationAccumulator.h"
#include "Core/Verification/PhysicalSoundness.h"
#include "Core/Verification/SolutionMotion.h"
#include "Core/Verification/VerificationReport.h"

namespace spacetime {

/// Checks that a spacetime solution is physically real: the solution satisfies the physical law
/// only at its evaluation points, and this measures it everywhere, then replays its forces in an
/// ordinary forward simulation and explains how far the replay strays.
///
/// The verdict rests first on the backward error (Higham 2002, "Accuracy and Stability of
/// Numerical Algorithms", sec. 1.5, for the idea): the generalized force the solution's motion
/// needs by inverse dynamics and does not get, on the fine grid after a solve (at a file's samples
/// for `verify`), at most max_backward_error of the model's weight M g. Beside it: a file's
/// kinematic defect (max_kinematic_defect), and after a solve the contact conditions between the
/// points (checkContactConditions). The replay is reported beside them: it passes when its
/// deviation stays within max_coordinate_error plus the drift the motion itself explains
/// (ExplainedDrift: its backward error and kinematic departures integrated as on a free body,
/// plus the integrator's tolerance, times the amplification of deviations the motion shows or
/// max_amplification, the most a window allows, whichever is larger), so an
/// open-loop instability does not fail a good motion, and a replay that departs further (dynamics
/// the motion does not share) does.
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
/// max_coordinate_error is exceeded; the backward error (the generalized force the motion lacks,
/// max_backward_error of the weight at most); and, for unactuated coordinates, the residual of the
/// physical law (CoordinateDeviation::maxResidual). At each restart the replay resets its state
/// to the solution's, and each stretch is reported as a segment. The restarts are chosen from the
/// motion's instability: a second replay starts from the solution's state with q nudged by 1e-5
/// along a fixed direction, and where the two replays have drifted apart more than
/// max_amplification times the nudge (the motion amplifies errors that much: an open-loop replay
/// of a stance on prescribed forces, or of an inverted pendulum, diverges from any error, however
/// small), the next window begins (a difference of flows, the finite-difference form of the
/// variational equations; Hairer, Norsett and Wanner 1993, "Solving Ordinary Differential
/// Equations I", sec. I.14). Also at restart_times and, when restart_at_phase_boundaries, at the
/// contact phase boundaries. Passed: the backward error (and the other checks) within their
/// tolerances, the integrator reached tf, and every |error| <= max_coordinate_error plus the drift
/// explained.
///
/// The parts: CvodesIntegrator (the CVODES objects and calls), makeReplayGrid (output times,
/// breakpoints, restarts) and DeviationAccumulator (the deviations, residuals and segments);
/// VerificationReport.h holds the report and its text forms.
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
                                        "Largest allowed |replayed q - solution q| of any coordinate beyond the "
                                        "drift the motion explains (its backward error and kinematics integrated, "
                                        "times its amplification of deviations), rad or m."};
  Property<bool> restart_at_phase_boundaries{this, "restart_at_phase_boundaries", false,
                                             "Restart from the solution's state at each contact phase boundary "
                                             "(for unstable motions; no effect without contact phases)."};
  Property<std::vector<double>> restart_times{this, "restart_times", {},
                                              "Times (s) at which the replay restarts from the solution's state "
                                              "(for unstable motions); each stretch is reported separately."};
  Property<double> max_amplification{
      this, "max_amplification", 2,
      "Restart from the solution's state wherever the motion has amplified a small deviation of q more "
      "than this many times since the last restart (measured by a second replay from a nudged state): "
      "the windows of an unstable motion, chosen from its own instability. 0: no automatic restarts."};
  Property<double> max_backward_error{
      this, "max_backward_error", 0.01,
      "Largest backward error allowed on the grid: the generalized force the solution's motion needs and does "
      "not get (on an unactuated coordinate, all it needs; on an actuated one, the difference from the "
      "solution's tau), as a share of its scale: on an unactuated coordinate the model's weight M g, on an actuated "
      "one (and without gravity on every one) the largest actuated force the motion uses. 0: not checked."};
  Property<double> max_kinematic_defect{
      this, "max_kinematic_defect", 0.01,
      "Largest kinematic defect allowed in a solution file (verify): over any run of sample intervals, the departure "
      "of a coordinate's values from the integral of its speeds, as a share of its span of motion (a coordinate at rest, "
      "its span within 1e-9 of its size, is not checked). 0: not checked."};
  Property<double> max_penetration{
      this, "max_penetration", 1e-3,
      "After a solve: deepest a marker the constraints hold at or above the ground may go below it between the "
      "points (m). 0: not checked."};
  Property<double> output_step{this, "output_step", 1e-3,
                               "Step (s) of the fine grid on which q is compared and the residual checked."};

  void validate() const override;

  /// Replays `motion` on `model` and compares (see the class comment). `discontinuities` are
  /// the times at which the forcing may jump (the constraints' Constraint::discontinuityTimes(),
  /// such as the contact phases' start and end): breakpoints always, restart points when
  /// restart_at_phase_boundaries.
  /// Restart times outside (t0, tf) are ignored. Throws Error if the motion does not fit the model
  /// or CVODES cannot be set up; an integration failure is a failed report, not an exception.
  VerificationReport verify(const Model& model, const SolutionMotion& motion,
                            const std::vector<double>& discontinuities = {}) const;

  /// Fails `report` (a problem each, naming the marker or the time) when the contact conditions
  /// between the points break (`soundness`, the solution's motion on the fine grid): a marker
  /// deeper than max_penetration, or a normal force that pulls, below -1e-6 of the soundness's
  /// residual scale (the solver holds F_n >= 0 to its tolerance, 1e-8 N), or a force outside its
  /// friction cone, |F_t| / F_n above mu by more than 1e-3 (assessPhysicalSoundness's ratio is
  /// within 1e-4 of what the solver holds).
  void checkContactConditions(const PhysicalSoundness& soundness, VerificationReport& report) const;

 private:
  /// Fails the report (a problem) when its backward error exceeds max_backward_error of the scale.
  /// For an interpolated motion it measures the error at its samples first (between them the
  /// error would be the interpolation's).
  void checkBackwardError(const Model& model, const SolutionMotion& motion, const BackwardErrorScales& scales,
                          VerificationReport& report) const;
  /// Fails the report when the values of an interpolated motion (a file's samples) are not the
  /// integral of its speeds to max_kinematic_defect of each coordinate's span: a value column
  /// edited apart from its speeds, which the replay may not see on an unstable motion or within
  /// a loose max_coordinate_error. The parameterization's own motion holds it by construction.
  void checkKinematicDefect(const Model& model, const SolutionMotion& motion, VerificationReport& report) const;
  /// An empty report carrying this verifier's settings and the motion's time range.
  VerificationReport settingsReport(const SolutionMotion& motion) const;
};

}  // namespace spacetime
