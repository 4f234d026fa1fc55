#pragma once
/// @file The spacetime transcription: motion parameters -> a sparse nonlinear program.
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "Core/Common/WorkerPool.h"
#include "Core/Model/Model.h"
#include "Core/Problem/Constraint.h"
#include "Core/Problem/ConstraintAssembly.h"
#include "Core/Problem/HessianAssembly.h"
#include "Core/Problem/InitialGuess.h"
#include "Core/Problem/MultiplierTransfer.h"
#include "Core/Problem/NonlinearProgram.h"
#include "Core/Problem/Objective.h"
#include "Core/Problem/ObjectiveAssembly.h"
#include "Core/Problem/PointEvaluation.h"
#include "Core/Problem/SolutionOutput.h"
#include "Core/Problem/TrajectoryParameterization.h"
#include "Core/Problem/Transcription.h"
#include "Core/Trajectory/Trajectory.h"

namespace spacetime {

/// A row of a bound on the controls, and where it stands at a solution: an inequality row of a
/// constraint bound to one point that depends on the generalized forces alone (GeneralizedForceBounds).
struct ControlBoundRow {
  const Constraint* constraint = nullptr;
  int row = 0;       ///< the constraint's own row
  double time = 0;   ///< its point's time, s
  int activity = 0;  ///< -1 at its lower bound, +1 at its upper, 0 between them
};

/// Spacetime constraints (Witkin & Kass 1988, "Spacetime Constraints", SIGGRAPH): the motion
/// q(t) on [t0, tf] is the unknown, represented by a TrajectoryParameterization; the
/// generalized forces it needs come from inverse dynamics, tau = M(q) q'' + C(q, q') - G(q);
/// objectives are integrals of functions of (q, q', q'', tau) and constraints hold at every
/// evaluation point (path) or at given times.
///
/// Variables: the parameterization's, then tf when the final time is free. Because q, q', q''
/// are constant linear maps of the variables (scaled by 1/(tf - t0)^k), every derivative is the
/// chain rule of one point's local derivatives: d tau / d q'' = M(q) exactly (Simbody calcM),
/// d tau / d q and d tau / d q' by reverse sweeps of that point's inverse dynamics alone.
/// The Jacobian's sparsity is structural: each constraint row touches only the variables of
/// the point it is bound to, and only the inputs its sparsity() names.
class SpacetimeProblem : public NonlinearProgram {
 public:
  using TimeSettings = ProblemTimeSettings;

  /// Binds the components to the model and the parameterization's points; the components must
  /// outlive the problem. Calls initialize() on each. `options`: how the transcription states
  /// the problem (TranscriptionOptions: the actuated coordinates' forces as variables). Throws
  /// InputError for inconsistent input (unknown coordinates, a time outside the interval, ...).
  SpacetimeProblem(const Model& model, TrajectoryParameterization& parameterization,
                   std::vector<Objective*> objectives, std::vector<Constraint*> constraints,
                   TimeSettings times, const TranscriptionOptions& options = {});
  ~SpacetimeProblem() override;

  // NonlinearProgram
  int numVariables() const override { return transcription_.layout.numVariables(); }
  int numConstraints() const override { return transcription_.numConstraints(); }
  void variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  Eigen::VectorXd initialGuess() const override { return initialGuess_; }
  double objective(const Eigen::VectorXd& x) override;
  void objectiveGradient(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) override;
  void constraints(const Eigen::VectorXd& x, Eigen::VectorXd& values) override;
  void jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const override;
  void jacobianValues(const Eigen::VectorXd& x, Eigen::VectorXd& values) override;
  /// The Hessian of the Lagrangian, per point: the local second derivatives of every term
  /// w.r.t. (q, q', q'', tau), chained through inverse dynamics' first derivatives and the
  /// parameterization's maps. By default (GaussNewton) it leaves out the curvature of inverse
  /// dynamics itself: exact when inverse dynamics is linear in the motion (particles, sliders).
  /// A free final time's row and column are central differences of the Lagrangian's gradient in
  /// tf alone (one variable, never the whole vector). With HessianKind::Exact it adds, per point,
  /// the curvature of inverse dynamics weighted by the multipliers of everything that depends on
  /// tau there (DynamicsCurvature.h).
  bool hasHessian() const override { return true; }
  void setHessianKind(HessianKind kind) override { hessian_.setKind(kind); }
  void hessianStructure(std::vector<int>& rows, std::vector<int>& cols) const override;
  void hessianValues(const Eigen::VectorXd& x, double objectiveFactor, const Eigen::VectorXd& multipliers,
                     Eigen::VectorXd& values) override;
  ConstraintRowInfo describeConstraint(int row, const Eigen::VectorXd& x) const override;
  std::string variableName(int i) const override;
  std::string nonFiniteEvaluation() const override {
    return !objective_.firstNonFinite().empty() ? objective_.firstNonFinite() : constraints_.firstNonFinite();
  }

  /// Replaces the initial guess, and drops the initial multipliers (setInitialMultipliers());
  /// `nearSolution`: it is a solution of a nearby problem (startsNearSolution()). Throws Error
  /// when x has another size than numVariables().
  void setInitialGuess(const Eigen::VectorXd& x, bool nearSolution = false);
  bool startsNearSolution() const override { return guessNearSolution_; }
  /// The model's weight M g (the law's rows measure generalized forces; the verifier's backward
  /// error is a share of the same weight); 0 without gravity.
  double forceScale() const override;
  /// The multipliers set by setInitialMultipliers() since the last setInitialGuess(); false if none.
  bool initialMultipliers(Eigen::VectorXd& lambda, Eigen::VectorXd& zL, Eigen::VectorXd& zU) const override;
  /// A solution's multipliers (SolverResult's lambda, zL, zU) sampled without this problem's mesh
  /// (MultiplierTransfer.h), for a problem over the same components on another mesh. Throws
  /// Error when a size differs from numConstraints() or numVariables().
  MultiplierSamples multiplierSamples(const Eigen::VectorXd& lambda, const Eigen::VectorXd& zL,
                                      const Eigen::VectorXd& zU) const;
  /// Starts the solver's multipliers, with the initial guess (set it first: setInitialGuess()
  /// drops them), from another mesh's samples: each row's and bound's carried by time
  /// (carryMultipliers(); the linear rows' at zero). Throws nothing.
  void setInitialMultipliers(const MultiplierSamples& previous);
  /// The gradient of the Lagrangian f + lambda^T g - zL^T x + zU^T x at x (SolverResult's
  /// convention); its largest entry is the dual infeasibility of (x, lambda, zL, zU). Throws
  /// Error when a size differs.
  Eigen::VectorXd lagrangianGradient(const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                                     const Eigen::VectorXd& zL, const Eigen::VectorXd& zU);
  /// The guess the tool makes by itself (InitialGuess.h): each coordinate interpolated linearly
  /// in time between the values the constraints' guess hints give it (its default value where
  /// none do), reshaped by the constraints' guess hooks (a contact schedule's flight arcs), then
  /// fitted; the constraints' own variables at their own guess.
  Eigen::VectorXd generateInitialGuess() const;
  /// A guess fitted to a trajectory with columns `<coordinate path>/value` (missing ones keep
  /// zero), and the constraints' own variables by their fitOwnVariables() hook (a previous
  /// solution's force columns: warm starts, mesh continuation). Throws Error when no coordinate
  /// column matches.
  Eigen::VectorXd guessFromTrajectory(const Trajectory& trajectory) const;
  /// A guess fitted to a motion with its derivatives and a trajectory's force columns
  /// (guessFromMotion in InitialGuess.h): a previous solution on a refined mesh.
  Eigen::VectorXd guessFromMotion(const TimedMotion& motion, const Trajectory& trajectory) const;

  /// The final time at x.
  double finalTime(const Eigen::VectorXd& x) const { return transcription_.finalTime(x); }
  /// The motion at the parameterization's output times (SolutionOutput.h): per coordinate
  /// `<path>/value`, `/speed`, `/accel`, `/generalized_force`, `/forceset/<actuator>` (the
  /// actuator's control, tau / optimal_force), and the constraints' marker forces
  /// (SolutionColumns.h, zero where a constraint applies none), each row from motionAt()'s
  /// kinematics.
  Trajectory solution(const Eigen::VectorXd& x);
  /// The same table at the given normalized times (sorted, in [0, 1]), e.g. another mesh's points.
  Trajectory solutionAt(const Eigen::VectorXd& x, const std::vector<double>& normalizedTimes);
  /// The motion at any time t in [t0, tf(x)] (clamped), on `side` of a phase boundary: q, q',
  /// q'' from the parameterization's maps at s = (t - t0) / (tf - t0), the constraints' marker
  /// forces and tau by inverse dynamics with them; the same computation as solution()'s rows
  /// (the ForwardDynamicsVerifier replays it between the output times).
  void motionAt(const Eigen::VectorXd& x, double t, Side side, Eigen::VectorXd& q, Eigen::VectorXd& qd,
                Eigen::VectorXd& qdd, Eigen::VectorXd& tau, std::vector<MarkerForce>& forces);
  /// The forces every constraint applies at markers at `time` seconds on `side`, at x.
  std::vector<AppliedMarkerForce> markerForcesAt(const Eigen::VectorXd& x, double time, Side side) const;

  /// Each objective's weighted value at x, by component name.
  std::vector<std::pair<std::string, double>> objectiveBreakdown(const Eigen::VectorXd& x);

  /// Every row of a bound on the controls at x (ControlBoundRow), in row order; a row is at its
  /// bound within `tolerance` of it, relative to the bound's size (at least 1).
  std::vector<ControlBoundRow> controlBoundRows(const Eigen::VectorXd& x, double tolerance);

  int numEvaluationPoints() const { return transcription_.points.numEvaluation; }
  /// Every constraint the problem binds, companions included, in binding order.
  const std::vector<Constraint*>& boundConstraints() const { return transcription_.constraints; }
  /// What the user should know about this problem before solving it, one sentence each (e.g. a
  /// contact's boundary inside a mesh interval); also logged as warnings when it is built.
  const std::vector<std::string>& warnings() const { return transcription_.warnings; }
  /// Threads that evaluate inverse dynamics at the points (each with its own ModelData).
  /// 0: one per hardware core. Results are identical for any count: each point is computed
  /// alone and every sum runs in point order on the calling thread.
  void setNumThreads(int numThreads) { evaluator_.setNumThreads(numThreads); }
  int numThreads() const { return evaluator_.numThreads(); }
  /// The evaluation threads (nullptr with one thread), for the solver's linear algebra.
  WorkerPool* threads() override { return evaluator_.threads(); }

 private:
  // The data flow: the transcription's shape (times, layout, points, bindings, linear rows), the
  // points' evaluation at x, and the assemblies that read it.
  Transcription transcription_;
  PointEvaluator evaluator_;
  ObjectiveAssembly objective_;
  ConstraintAssembly constraints_;
  HessianAssembly hessian_;
  Eigen::VectorXd initialGuess_;
  bool guessNearSolution_ = false;
  Eigen::VectorXd initialLambda_, initialZL_, initialZU_;  // empty: no initial multipliers
  // With a free final time: the Jacobian's structure, which its Hessian row differences through.
  std::vector<int> jacobianRows_, jacobianCols_;
  MotionInstant motion_;  // motionAt()'s workspace
  /// objectiveFactor grad f + J^T multipliers at x, J's nonzeros at (rows, cols) (jacobianStructure()).
  Eigen::VectorXd weightedLagrangianGradient(const Eigen::VectorXd& x, double objectiveFactor,
                                             const Eigen::VectorXd& multipliers, const std::vector<int>& rows,
                                             const std::vector<int>& cols);
};

}  // namespace spacetime
