#pragma once
/// @file The guess the transcription starts from: made from the constraints' hints and hooks, or
/// fitted to a trajectory.
#include <functional>

#include <Eigen/Dense>

#include "Core/Problem/Transcription.h"
#include "Core/Trajectory/Trajectory.h"

namespace spacetime {

/// What the constraints' guess hooks see of the transcription.
GuessContext guessContext(const Transcription& transcription);

/// The force variables in x (TranscriptionOptions::actuatorForceVariables) set to the inverse
/// dynamics of x's motion at their points, so that a guess meets their definition. Every guess
/// below ends with it; nothing without force variables.
void setForceVariablesToInverseDynamics(const Transcription& transcription, Eigen::VectorXd& x);

/// Each coordinate interpolated linearly in normalized time between the values the constraints'
/// guess hints give it (its default value where none do), reshaped by each constraint's
/// shapeGuess(), then fitted by the parameterization; the constraints' own variables at their
/// ownInitialGuess(), a free final time at its guess within its bounds. Throws the hinting
/// constraint's InputError for a hint time the problem's interval does not hold.
Eigen::VectorXd generateInitialGuess(const Transcription& transcription);

/// The parameterization fitted to a trajectory's `<coordinate path>/value` columns (coordinates
/// without one at zero), and each constraint's own variables by its fitOwnVariables() (the
/// generated guess otherwise). Throws Error when no coordinate column matches or the trajectory
/// has no rows.
Eigen::VectorXd guessFromTrajectory(const Transcription& transcription, const Trajectory& trajectory);

/// A motion known with its derivatives in time: q, q', q'' at t (seconds) on `side` of a phase boundary.
using TimedMotion = std::function<void(double t, Side side, Eigen::VectorXd& q, Eigen::VectorXd& qd,
                                       Eigen::VectorXd& qdd)>;

/// The parameterization fitted to a motion with its derivatives (fitMotion(): a collocation
/// scheme takes q, q', q'' at its points as they are, so a previous solution's motion on a
/// refined mesh starts with its defects nearly met), a free final time at the trajectory's last
/// time, and each constraint's own variables by its fitOwnVariables() of `trajectory` (the
/// previous solution's force columns). Throws Error when the trajectory has no rows.
Eigen::VectorXd guessFromMotion(const Transcription& transcription, const TimedMotion& motion,
                                const Trajectory& trajectory);

}  // namespace spacetime
