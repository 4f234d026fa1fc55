#pragma once
/// @file The motion the transcription represents at x: at any time, and as the solution table.
#include <vector>

#include <Eigen/Dense>

#include "Core/Model/Model.h"
#include "Core/Problem/Transcription.h"
#include "Core/Trajectory/Trajectory.h"

namespace spacetime {

/// A force a constraint applies at a marker (ground frame, N).
struct AppliedMarkerForce {
  int constraint;  ///< index into the transcription's constraints
  int marker;
  Eigen::Vector3d force;
};

/// The forces every constraint applies at markers at `time` seconds on `side`, at x (their
/// markerForces() maps times their own variables).
std::vector<AppliedMarkerForce> markerForcesAt(const Transcription& transcription, const Eigen::VectorXd& x,
                                               double time, Side side);

/// The motion at one instant.
struct MotionInstant {
  double time = 0;
  Eigen::VectorXd q, qd, qdd, tau;
  std::vector<AppliedMarkerForce> forces;
  std::vector<MarkerForce> markerForces;  ///< the same forces as inverse dynamics takes them
};

/// The motion at normalized time s at x, on `side` of a phase boundary: q, q', q'' from the
/// parameterization's maps at s, the constraints' marker forces, tau by inverse dynamics with
/// them (on `data`). The one kinematics both the solution table and the replay read.
void motionAtNormalized(const Transcription& transcription, const Eigen::VectorXd& x, double s, Side side,
                        ModelData& data, MotionInstant& out);

/// The motion at the parameterization's output times (each once; at a phase boundary two rows,
/// the end of the phase before it a nanosecond per second of the motion earlier, then the start of
/// the phase after it): per coordinate `<path>/value`, `/speed`,
/// `/accel`, `/generalized_force`, `/forceset/<actuator>` (the actuator's control, tau /
/// optimal_force), then every marker force some constraint applies at some output time
/// (markerForceColumn() of its forceColumnGroup(); zero where it applies none).
Trajectory solutionTrajectory(const Transcription& transcription, const Eigen::VectorXd& x, ModelData& data);
/// The same table at the given normalized times (sorted, in [0, 1]; a phase boundary among
/// them gives its two rows) instead of the output times.
Trajectory solutionTrajectory(const Transcription& transcription, const Eigen::VectorXd& x, ModelData& data,
                              std::vector<double> times);

}  // namespace spacetime
