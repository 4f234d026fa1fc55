#pragma once
/// @file The initial guess of a contact schedule: flight arcs between contact phases, and
/// contact forces fitted to a previous solution's force columns.
#include <Eigen/Dense>

#include "Core/Problem/Constraint.h"

namespace spacetime {

/// Reshapes the generated guess for the problem's contact schedule: unactuated coordinates (a
/// floating base) change only during flight (the evaluation times at which no constraint applies
/// a marker force, between two at which one does), and the one that moves a contact marker
/// straight up rises there as high as a free-fall arc of the flight, on a (1 - cos) bump that
/// leaves and lands at rest. So the guess's speeds do not jump at a phase boundary, as a marker
/// held on the ground requires; the free-fall arc itself takes off at a speed the stance side does
/// not have (an impulse no contact force balances), and from it the solver found worse optima of
/// the longer jumps (Tests/Benchmarks/RESULTS.md). Unchanged without flight.
void shapeGuessForFlight(const GuessContext& context, GuessMotion& motion);

/// Least squares of a constraint's own variables y to a trajectory's force columns
/// (markerForceColumn() of its forceColumnGroup()) at the evaluation times, through its
/// markerForces() maps (F(t) = map(t) y), drawn weakly toward y's value on entry so that
/// variables no column determines keep it. Unchanged when the trajectory has none of them.
void fitMarkerForcesToTrajectory(const ForceVariables& forces, const GuessContext& context,
                                 const Trajectory& trajectory, Eigen::VectorXd& y);

}  // namespace spacetime
