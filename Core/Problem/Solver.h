#pragma once
/// @file The kind that solves the transcribed problem.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "Core/Component/Component.h"
#include "Core/Problem/NonlinearProgram.h"

namespace spacetime {

/// One line of a solver's progress.
struct IterationRecord {
  int iteration = 0;
  double objective = 0;
  double primalInfeasibility = 0;  ///< largest constraint violation
  double dualInfeasibility = 0;
  double elapsedSeconds = 0;
};

/// What a solve produced.
struct SolverResult {
  bool success = false;
  std::string status;  ///< the solver's own word, e.g. "Solve_Succeeded"; "Interrupted" when interrupted
  /// Stopped at the end of an iteration because interruptionRequested() (Ctrl-C): x is that
  /// iteration's point.
  bool interrupted = false;
  /// Stopped because an objective term or a constraint row evaluated to NaN or infinity: which, and where
  /// (NonlinearProgram::nonFiniteEvaluation); empty otherwise.
  std::string evaluationError;
  int iterations = 0;
  Eigen::VectorXd x;
  /// The multipliers at x, in the sign convention grad f + J^T lambda - zL + zU = 0 at a
  /// solution: lambda one per constraint row (positive at an upper bound, negative at a lower
  /// one), zL and zU (non-negative) one per variable for its lower and upper bounds (zero where a
  /// bound is missing). Empty when the solver has none (LbfgsPenaltySolver). A warm start on a
  /// refined mesh starts from them (SpacetimeProblem::setInitialMultipliers).
  Eigen::VectorXd lambda, zL, zU;
  double objective = 0;
  double primalInfeasibility = 0;
  double seconds = 0;
  /// The largest constraint violation the solver accepts (a bound's relative to max(1, |bound|)).
  double constraintTolerance = 0;
  /// After a failure: the solver's own options worth trying, one sentence each, best first.
  std::vector<std::string> whatToTry;
  /// What the solver did beyond one plain solve (a retry with another linear solver), one sentence each.
  std::vector<std::string> notes;
  std::vector<IterationRecord> history;
};

/// Solves a NonlinearProgram. Never aborts the process: bad options are InputErrors raised
/// before the solve, failures are a result with success = false. A solver stops at the end of
/// the iteration in which interruptionRequested() (Core/Common/Interruption.h) became true, and
/// at the end of the one in which the program's nonFiniteEvaluation() became non-empty.
class Solver : public ComponentOfKind<Solver> {
 public:
  static constexpr const char* kKind = "Solver";
  virtual SolverResult solve(NonlinearProgram& program) = 0;
};

}  // namespace spacetime
