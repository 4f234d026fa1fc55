#pragma once
/// @file The transcription's shape, built once per problem: times -> variable layout -> points ->
/// constraint bindings and linear rows. What every evaluation and assembly reads.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "Core/Model/Model.h"
#include "Core/Problem/Constraint.h"
#include "Core/Problem/ConstraintBindings.h"
#include "Core/Problem/EvaluationPoints.h"
#include "Core/Problem/LinearRows.h"
#include "Core/Problem/Objective.h"
#include "Core/Problem/TrajectoryParameterization.h"
#include "Core/Problem/TranscriptionTimes.h"
#include "Core/Problem/VariableLayout.h"

namespace spacetime {

/// How the transcription states the problem, where more than one statement is exact.
struct TranscriptionOptions {
  /// Each actuated coordinate's generalized force a variable at every evaluation point, held to
  /// inverse dynamics there by ActuatorForceDefinition's rows, instead of inverse dynamics itself
  /// inside the objective and the force bounds. The same optima, reached along another path: the
  /// lifted Newton method (Albersmeyer and Diehl 2010, SIAM J. Optim. 20(3)).
  bool actuatorForceVariables = false;
};

/// The parts of the program that do not change with x. Building it initializes the
/// parameterization and every term, and appends the constraints' companions.
struct Transcription {
  /// Throws Error or InputError for inconsistent input (see SpacetimeProblem's constructor).
  Transcription(const Model& model, TrajectoryParameterization& parameterization, std::vector<Objective*> objectives,
                std::vector<Constraint*> constraints, const ProblemTimeSettings& settings,
                const TranscriptionOptions& options = {});
  ~Transcription();

  const Model& model;
  TrajectoryParameterization& parameterization;
  std::vector<Objective*> objectives;
  std::vector<Constraint*> constraints;  ///< the given ones, their companions, then forceDefinition
  /// With force variables, the rows that define them (the last of `constraints`); else nullptr.
  std::unique_ptr<Constraint> forceDefinition;
  TranscriptionTimes times;
  int n = 0;  ///< coordinates
  VariableLayout layout;
  TranscriptionPoints points;
  ConstraintBindings bindings;
  LinearRows linear;
  /// What the user should know about this transcription before solving it (e.g. a constraint's
  /// discontinuity inside a mesh interval), one sentence each; also logged as warnings.
  std::vector<std::string> warnings;

  int numConstraints() const { return bindings.numRows() + linear.numRows(); }
  double finalTime(const Eigen::VectorXd& x) const {
    return times.freeFinalTime() ? x[layout.finalTimeIndex()] : times.settings().finalTime;
  }
  double duration(const Eigen::VectorXd& x) const { return finalTime(x) - times.initialTime(); }
  /// The time of point p at duration D.
  double pointTime(int p, double duration) const { return times.pointTime(points.all[p].s, duration); }
};

}  // namespace spacetime
