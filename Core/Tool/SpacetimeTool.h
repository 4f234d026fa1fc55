#pragma once
/// @file The root element of a setup file, and what `spacetime-tool SETUP.xml` runs.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "Core/Component/Component.h"
#include "Core/Problem/Constraint.h"
#include "Core/Problem/Objective.h"
#include "Core/Problem/Solver.h"
#include "Core/Problem/TrajectoryParameterization.h"
#include "Core/Tool/Diagnostics.h"
#include "Core/Tool/MeshRefinement.h"
#include "Core/Trajectory/Trajectory.h"
#include "Core/Verification/ForwardDynamicsVerifier.h"
#include "Core/Verification/PhysicalSoundness.h"

namespace spacetime {

class Model;
class Registry;
class SpacetimeProblem;
class UnactuatedDynamics;
class CoordinateBounds;

/// A spacetime study: a model, a time range, a trajectory parameterization, objectives,
/// constraints and a solver. run() builds the SpacetimeProblem, solves it, verifies the solution
/// by forward dynamics (`verifier`) and writes into results_directory: `solution.sto`,
/// `summary.json`, `history.csv` and `verification.sto`.
class SpacetimeTool : public ComponentOfKind<SpacetimeTool> {
 public:
  static constexpr const char* kKind = "Tool";
  std::string typeName() const override { return "SpacetimeTool"; }

  PathProperty model_file{this, "model_file", "", "The model (.osim, or .urdf), relative to this setup file.",
                          Required::Yes};
  Property<std::vector<std::string>> plugins{
      this, "plugins", {}, "Plugin libraries to load before reading the rest, relative to this file."};
  PathProperty results_directory{this, "results_directory", "",
                                 "Folder for the results, relative to this file (default results/<name>)."};
  Property<std::vector<double>> time_range{this, "time_range", {0, 1},
                                           "Initial and final time (s); with final_time_bounds the final "
                                           "time is the guess.",
                                           Required::Yes, 2};
  Property<std::vector<double>> final_time_bounds{
      this, "final_time_bounds", {}, "Lower and upper bound of a free final time (s); empty: fixed."};
  PathProperty initial_guess{this, "initial_guess", "",
                             "A .sto trajectory to start from; empty: generated from the pose constraints."};
  ComponentProperty<TrajectoryParameterization> parameterization{
      this, "parameterization", "How the motion q(t) is represented."};
  Property<std::vector<int>> mesh_continuation{
      this, "mesh_continuation", {},
      "Coarser mesh sizes (intervals) solved first, in order, each from the previous solution; the "
      "parameterization's own mesh last, from the last of them. Empty: the stages coarse_mesh chooses."};
  Property<int> coarse_mesh{
      this, "coarse_mesh", 25,
      "Coarse to fine by default: when mesh_continuation and initial_guess are empty and the parameterization has "
      "at least 4 times this many intervals, it is solved first on this many, then on 4 times as many, and so on "
      "below its own, each from the previous solution (mesh_continuation's stages); after one that fails, its own "
      "mesh starts from its own guess. 0: one solve."};
  ComponentProperty<MeshRefinement> mesh_refinement{
      this, "mesh_refinement",
      "Error control: after the solve, the mesh is refined where the law's residual between the points exceeds a "
      "tolerance, and the problem solved again, until it holds (absent: one mesh).",
      Required::No};
  ComponentListProperty<Objective> objectives{this, "objectives", "Terms of the performance metric.",
                                              Required::Yes};
  ComponentListProperty<Constraint> constraints{this, "constraints",
                                                "Physical laws, poses and tasks the motion must satisfy."};
  Property<bool> unactuated_dynamics{
      this, "unactuated_dynamics", true,
      "The physical law: no generalized force on a coordinate that no actuator drives (a floating base, a "
      "passive joint), at every evaluation point, before the listed constraints. On by default; false "
      "drops it, and nothing then makes the motion physically possible (an error when an unactuated coordinate then "
      "has no constraint on it)."};
  Property<bool> coordinate_ranges{
      this, "coordinate_ranges", true,
      "The model's joint limits bound the motion: every clamped coordinate (an .osim Coordinate with <clamped>true) "
      "stays within its range at every evaluation point, as a "
      "CoordinateBounds named coordinate_ranges; false lets the motion leave them."};
  Property<bool> actuator_force_variables{
      this, "actuator_force_variables", false,
      "How the problem is stated: each actuated coordinate's generalized force a variable at every evaluation "
      "point, held to inverse dynamics there by rows of its own, so that a least-effort objective is a convex "
      "quadratic in them and the dynamics' nonlinearity sits in rows the solver linearizes (the same optima; "
      "fewer iterations on long chains). False: inverse dynamics inside the objective and the force bounds."};
  ComponentProperty<Solver> solver{this, "solver", "The NLP solver."};
  Property<int> num_threads{this, "num_threads", 1,
                            "Threads evaluating the points (0: one per core); results do not depend on it."};
  ComponentProperty<ForwardDynamicsVerifier> verifier{
      this, "verifier",
      "The forward-dynamics check run after each solve (absent: a default ForwardDynamicsVerifier, enabled).",
      Required::No};

  SpacetimeTool();
  ~SpacetimeTool() override;

  /// Also throws InputError when `unactuated_dynamics` is false while a listed UnactuatedDynamics
  /// imposes the law (and, when the problem is built, when it is false while an unactuated
  /// coordinate has no constraint on it).
  void validate() const override;

  /// What a run produced.
  struct Result {
    SolverResult solver;
    std::string resultsDirectory;
    std::vector<std::pair<std::string, double>> objectiveBreakdown;
    int numVariables = 0;
    int numConstraints = 0;
    double finalTime = 0;
    Trajectory solution;
    std::vector<std::string> warnings;  ///< the final problem's (SpacetimeProblem::warnings)
    bool verified = false;  ///< the verifier ran (it is enabled)
    VerificationReport verification;
    /// The law and the contact conditions on a 1 ms grid (summary.json's `physical_soundness`).
    PhysicalSoundness soundness;
    /// With mesh_continuation: one per coarse solve, in order (the final solve is `solver`).
    struct Stage {
      int meshSize = 0;
      SolverResult solver;
    };
    std::vector<Stage> continuation;
    /// With mesh_refinement: its rounds (the first the solve on the setup's mesh) and why it stopped.
    RefinementOutcome refinement;
    /// The 10 constraint rows furthest outside their bounds at the solution (worst first; empty
    /// when every row holds), by component, time and row (also in summary.json).
    std::vector<ConstraintViolation> worstViolations;
    /// After a failed solve: its likely causes, physical first (FailureCauses.h), and what to try,
    /// the solver's options first (both also in summary.json); empty after a success.
    std::vector<std::string> likelyCauses, whatToTry;
    /// After Ctrl-C (interruptionRequested()): the solve it stopped ("the solve", "mesh
    /// continuation on 20 intervals", "mesh refinement on 84 intervals", or "the verifier's
    /// replay (at t = 0.4 s) of the solve that finished") and the iteration it reached; empty
    /// when the run went to its end. The results are then `solver`'s point: that
    /// iteration's, or, in a refinement round, the last round's that finished.
    std::string interruptedDuring;
    int interruptedAtIteration = 0;
    bool interrupted() const { return !interruptedDuring.empty(); }
    /// Why the results could not be written (a full disk, a folder made read-only during the
    /// solve), naming the file; empty when they were. The Result itself is complete.
    std::string writeError;
  };
  /// Loads the model, solves, writes the results (all files as one, writeFilesAtomically: an
  /// interruption leaves the old set or the new). `resultsDirectory` overrides the property when
  /// not empty. Throws Error/InputError on bad input; a failed solve is a Result with
  /// solver.success == false (results are still written). Before solving, throws Error when the
  /// folder cannot be created or written, or holds another setup file's results (its
  /// summary.json names another setup: two setups of the same name), unless
  /// `overwriteOtherSetups`; and after it, when an objective or a constraint returned NaN or infinity from a
  /// finite motion (naming it and the time; nothing is written). An interruption
  /// (interruptionRequested(), the caller's InterruptionHandler) ends the solve at the end of its
  /// iteration, skips the verifier (`spacetime-tool verify` runs it on the files), and writes
  /// the results with status Interrupted; one during the verifier's replay stops the replay at
  /// its next step and writes the finished solve the same way, without a verification.sto. A failure to write them after the solve is
  /// Result::writeError, not an exception.
  Result run(const std::string& resultsDirectory = "", bool overwriteOtherSetups = false);
  /// The folder results go to.
  std::string resolvedResultsDirectory() const;
  /// The absolute path of the setup file this tool was read from ("" when built in memory).
  std::string setupFile() const;
  /// `spacetime-tool verify`: checks a solution file already written, without solving: loads the
  /// model, interpolates the file's samples (interpolateSolution) and runs the verifier (even when
  /// it is not enabled), and checks the file's time range against time_range / final_time_bounds
  /// (a mismatch is a failure, in VerificationReport::problems). `solutionFile` empty: the results
  /// directory's solution.sto. Writes verification.sto and verification.json into
  /// `outputDirectory` (empty: the solution file's folder). Throws Error/InputError on bad input
  /// (a missing file or column); a failed check is a report with passed == false.
  VerificationReport verifySolution(const std::string& solutionFile = "", const std::string& outputDirectory = "");
  /// The verifier in use: `verifier`'s, or the default one when the setup has none.
  const ForwardDynamicsVerifier& activeVerifier() const;
  /// `spacetime-tool check-derivatives`: builds the problem without solving and compares its
  /// objective gradient and constraint Jacobian with central differences of the whole program
  /// (checkDerivatives in Diagnostics.h) at the initial guess (initial_guess, or the generated
  /// one), or at the motion of `solutionFile` (a .sto fitted like initial_guess) when given.
  /// Throws Error/InputError on bad input.
  DerivativeCheckReport checkDerivatives(const std::string& solutionFile = "",
                                         const DerivativeCheckOptions& options = {});
  /// Says that initial_guess is the solution of a nearby problem (a study's continuation along a
  /// sweep), so the solver starts near the end of its path (NonlinearProgram::startsNearSolution):
  /// from Ipopt's default barrier, a start at an optimum would first be pushed away from it.
  void setInitialGuessNearSolution(bool nearSolution) { guessNearSolution_ = nearSolution; }
  /// The motion the solve would start from (initial_guess fitted, or the generated guess) on the
  /// parameterization's own mesh, as solution.sto's columns; a multi-start perturbs it. Throws
  /// Error/InputError on bad input.
  Trajectory initialGuessMotion();
  /// The coarse meshes run() solves before the parameterization's own, in order:
  /// mesh_continuation's, or those coarse_mesh chooses (empty: one solve).
  std::vector<int> continuationMeshes() const;

 private:
  /// The problem this setup transcribes, over `model`, with its initial guess.
  std::unique_ptr<SpacetimeProblem> buildProblem(const Model& model);
  /// Solves the coarse meshes of continuationMeshes() in order (into result.continuation) and
  /// returns the problem of the parameterization's own mesh, its guess the last coarse solution
  /// (or its own guess without continuation), not yet solved.
  std::unique_ptr<SpacetimeProblem> solveMeshContinuation(const Model& model, Result& result);
  /// Fills result's likelyCauses and whatToTry after a failed solve of `problem`.
  void explainFailure(SpacetimeProblem& problem, Result& result) const;
  /// A guess fitted to a .sto file's coordinate columns; errors located in `owner` (a property) or the file.
  Eigen::VectorXd guessFromFile(SpacetimeProblem& problem, const Model& model, const std::string& file,
                                const PropertyBase* owner) const;
  /// The constraints the problem binds: the law first unless a listed UnactuatedDynamics or
  /// `unactuated_dynamics` false says otherwise (and only where `model` has an unactuated
  /// coordinate), then the model's ranges unless `coordinate_ranges` is false (and only where a
  /// coordinate is clamped), then the listed ones.
  std::vector<Constraint*> boundConstraints(const Model& model);

  bool guessNearSolution_ = false;
  /// The law the tool adds itself (see unactuated_dynamics).
  std::unique_ptr<UnactuatedDynamics> law_;
  /// The model's ranges, which it adds too (see coordinate_ranges).
  std::unique_ptr<CoordinateBounds> ranges_;
};

/// Reads a setup file: loads its <plugins> first (resolved against the file's folder), then
/// reads the whole file strictly. Throws Error/InputError.
std::unique_ptr<SpacetimeTool> readSetup(const std::string& path, Registry& registry);
/// Writes a setup file (atomically) that readSetup reads back as `tool` from wherever it is
/// written: relative file paths, <plugins> among them, rewritten against the file's folder.
void writeSetup(const SpacetimeTool& tool, const std::string& path);

}  // namespace spacetime
