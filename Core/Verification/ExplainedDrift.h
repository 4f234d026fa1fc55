#pragma once
/// @file How far an open-loop replay may drift from a motion on account of the motion itself.
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "Core/Model/Model.h"
#include "Core/Verification/SolutionMotion.h"

namespace spacetime {

/// The drift of a forward-dynamics replay that a motion's own departures from physics account
/// for, per coordinate, since the replay's last restart.
///
/// A replay integrates q'' = f(q, q', t), the model's forward dynamics under the motion's
/// actuated tau and contact forces, from the motion's state at a restart t_w. The motion departs
/// from that law in two ways, and a replay drifts by what they integrate to:
/// - its forces do not produce its accelerations: a(t) = f(q(t), q'(t), t) - q''(t), the
///   backward error through M(q)^-1. Integrated twice as on a free body, it moves the replay by
///   at most int_{t_w}^t (t - s) |a(s)| ds;
/// - its kinematics are not consistent: q'(t) is not the derivative of q(t), or q''(t) not that of
///   q'(t) (a first-order parameterization's finite differences, a file's interpolation), which
///   moves it by |q(t) - q(t_w) - int q'| + int |q'(s) - q'(t_w) - int_{t_w}^s q''|.
/// A third source is the replay's own integrator, whose local error per step is its tolerance,
/// rtol |q| + atol: summed over the output steps since the restart.
/// The sum of the three is the drift the motion explains. A replay whose motion amplifies
/// deviations (the verifier measures how much) may drift that many times further; beyond that
/// its departure is the replay's own (integrator error, or dynamics the motion does not share).
///
/// Integrals are trapezoidal (corrected by q'' for the integral of q') over pieces split at the
/// motion's breakpoints, each piece evaluated from inside: forces and accelerations may jump
/// there.
class ExplainedDrift {
 public:
  /// `model` and `motion` must outlive this; the drift starts at the motion's initial time.
  /// `relativeTolerance` and `absoluteTolerance` are the replay integrator's.
  ExplainedDrift(const Model& model, const SolutionMotion& motion, double relativeTolerance, double absoluteTolerance);
  /// Starts a new window at t (a replay's restart): the drift is zero there.
  void restartAt(double t);
  /// Integrates from the current time to t (later, the next output time), across the motion's
  /// breakpoints.
  void advanceTo(double t);
  /// Per coordinate (rad or m), at the current time: from the forces, from the kinematics, from
  /// the integrator, and their sum.
  const Eigen::VectorXd& fromForces() const { return fromForces_; }
  Eigen::VectorXd fromKinematics() const { return positionDefect_.cwiseAbs() + speedDefectIntegral_; }
  const Eigen::VectorXd& fromIntegrator() const { return fromIntegrator_; }
  Eigen::VectorXd total() const { return fromForces_ + fromKinematics() + fromIntegrator_; }

 private:
  /// The motion's sample on `side` of t and the acceleration mismatch |f - q''| there.
  void sampleAt(double t, Side side, MotionSample& sample, Eigen::VectorXd& mismatch);
  void integratePiece(double a, double b);

  const Model& model_;
  const SolutionMotion& motion_;
  std::unique_ptr<ModelData> data_;
  double relativeTolerance_, absoluteTolerance_;
  double time_;
  size_t nextBreak_ = 0;
  Eigen::VectorXd windowSpeed_;  // q' at the window's start
  Eigen::VectorXd mismatchIntegral_, fromForces_;  // int |a|, int int |a|
  Eigen::VectorXd speedIntegral_, accelerationIntegral_;  // int q', int q'' since the window's start
  Eigen::VectorXd positionDefect_, speedDefectIntegral_;  // q - q_w - int q', int |q' - q'_w - int q''|
  Eigen::VectorXd windowPosition_, fromIntegrator_;
  MotionSample start_, end_;
  double endTime_ = 0;
  bool endReusable_ = false;  // end_ holds the motion at endTime_ from both sides (no breakpoint there)
  Eigen::VectorXd tau_, qdd_, startMismatch_, endMismatch_;
};

}  // namespace spacetime
