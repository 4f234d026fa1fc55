#pragma once
/// @file What the tool tells a user after a failed solve: the likely causes read off the
/// solver's last point, physical first (what holds the motion at a limit, what the motion misses),
/// then what to try.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "Core/Problem/NonlinearProgram.h"

namespace spacetime {

/// The physical causes at x, most likely first, at most `count`, one sentence each:
/// - a variable at one of its bounds (a free final time at the end of its range);
/// - an inequality constraint held at its bound: which component and quantity, at how many of
///   its points, over which times (a force limit that cannot do the task, a joint at its range);
/// - a constraint of the task or the law that x misses (by how much, where), worst first.
/// A row counts as at its bound within max(1e-6, 10 `tolerance`) of it, relative to max(1, |bound|);
/// as missed beyond `tolerance` so. The parameterization's own rows are numerics, left to
/// numericalCauses().
std::vector<std::string> physicalCauses(NonlinearProgram& program, const Eigen::VectorXd& x, double tolerance,
                                        int count = 4);

/// The parameterization's rows at x: "the kinematics between the points do not hold: ... misses by
/// up to V on t = a to b s", or nothing when they hold within `tolerance`.
std::vector<std::string> numericalCauses(NonlinearProgram& program, const Eigen::VectorXd& x, double tolerance);

}  // namespace spacetime
