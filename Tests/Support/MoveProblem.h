#pragma once
/// @file A point-to-point move of a one-coordinate model at rest at both ends, minimum effort:
/// the end-to-end problem the parameterization tests solve (Models/block.osim: the analytic
/// optimum of x 0 -> 1 in 1 s is integral (6 - 12 t)^2 dt = 12).
#include <string>

#include "Core/Problem/TrajectoryParameterization.h"

namespace spacetime::test {

struct MoveResult {
  bool success = false;
  std::string status;
  int iterations = 0;
  double objective = 0;
  double maxLinearViolation = 0;  ///< of the parameterization's own linear constraints at the solution
};

/// Solves: `coordinate` of Models/<model> from `from` to `to` in [0, duration], at rest at both
/// ends, minimizing the Effort objective, with IpoptSolver (default options except tolerance).
MoveResult solveMove(TrajectoryParameterization& parameterization, const std::string& model = "block.osim",
                     const std::string& coordinate = "x", double from = 0, double to = 1, double duration = 1,
                     double tolerance = 1e-9);

}  // namespace spacetime::test
