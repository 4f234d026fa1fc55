#include "Core/Tool/SpacetimeTool.h"

#include <spdlog/spdlog.h>
#include <tinyxml2.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>

#include "Core/Verification/PhysicalSoundness.h"
#include <sstream>

#include "Core/Common/Text.h"
#include "Core/Common/XmlError.h"
#include "Core/Component/Registry.h"
#include "Core/Component/XmlIO.h"
#include "Core/Constraints/CoordinateBounds.h"
#include "Core/Constraints/UnactuatedDynamics.h"
#include "Core/Model/Model.h"
#include "Core/Problem/CoordinateNames.h"
#include "Core/Problem/SpacetimeProblem.h"
#include "Core/Common/AtomicFile.h"
#include "Core/Tool/FailureCauses.h"
#include "Core/Tool/ResultsFiles.h"
#include "Core/Trajectory/StoFile.h"

namespace spacetime {

SpacetimeTool::SpacetimeTool() = default;
SpacetimeTool::~SpacetimeTool() = default;

namespace {

/// The first listed UnactuatedDynamics, or nullptr.
const Constraint* listedLaw(const ComponentListProperty<Constraint>& constraints) {
  for (const auto& c : constraints.items())
    if (dynamic_cast<const UnactuatedDynamics*>(c.get())) return c.get();
  return nullptr;
}

}  // namespace

void SpacetimeTool::validate() const {
  if (!unactuated_dynamics && listedLaw(constraints))
    throw unactuated_dynamics.error("false, but constraint '" + listedLaw(constraints)->name() +
                                    "' (UnactuatedDynamics) imposes the law: remove one of them");
  if (!final_time_bounds.get().empty() && final_time_bounds.get().size() != 2)
    throw final_time_bounds.error("expected 2 numbers (lower upper) or nothing, got " +
                                  std::to_string(final_time_bounds.get().size()));
  for (double t : time_range.get())
    if (!std::isfinite(t)) throw time_range.error("expected finite times, got " + formatDouble(t));
  if (num_threads < 0) throw num_threads.error("expected 0 (one per core) or a positive count");
  const std::vector<int>& meshes = mesh_continuation.get();
  for (size_t k = 0; k < meshes.size(); ++k) {
    if (meshes[k] < 1) throw mesh_continuation.error("expected mesh sizes of at least 1, got " + std::to_string(meshes[k]));
    if (k > 0 && meshes[k] <= meshes[k - 1])
      throw mesh_continuation.error("expected increasing mesh sizes (coarse to fine), got " +
                                    std::to_string(meshes[k - 1]) + " then " + std::to_string(meshes[k]));
  }
  if (!meshes.empty() && parameterization.has() && meshes.back() >= parameterization->meshSize())
    throw mesh_continuation.error("expected mesh sizes below the parameterization's own (" +
                                  std::to_string(parameterization->meshSize()) + "), got " +
                                  std::to_string(meshes.back()));
  if (coarse_mesh < 0) throw coarse_mesh.error("expected 0 (one solve) or a mesh size of at least 1");
  if (time_range.get()[1] <= time_range.get()[0])
    throw time_range.error("the final time must exceed the initial time");
  if (final_time_bounds.get().size() == 2 &&
      !(final_time_bounds.get()[0] > time_range.get()[0] && final_time_bounds.get()[1] >= final_time_bounds.get()[0]))
    throw final_time_bounds.error("expected initial time < lower <= upper");
  if (mesh_refinement.has() && parameterization.has() && !parameterization->supportsMeshRefinement())
    throw mesh_refinement.error(parameterization->typeName() + " '" + parameterization->name() +
                                "' keeps a uniform mesh; mesh refinement needs HermiteSimpsonCollocation or "
                                "TrapezoidalCollocation");
  if (verifier.has()) {
    const double t0 = time_range.get()[0];
    const double tf = final_time_bounds.get().size() == 2 ? final_time_bounds.get()[1] : time_range.get()[1];
    for (double t : verifier->restart_times.get())
      if (!(t > t0 && t < tf))
        throw verifier->restart_times.error("restart time " + formatDouble(t) + " s is outside the motion's time range (" +
                                            formatDouble(t0) + ", " + formatDouble(tf) + ") s");
    const double step = verifier->output_step;
    if (step > 0 && (tf - t0) / step > 2e6)
      throw verifier->output_step.error("the output step " + formatDouble(step) + " s makes more than 2e6 grid points over " +
                                        formatDouble(tf - t0) + " s; expected at least " + formatDouble((tf - t0) / 2e6));
  }
}

const ForwardDynamicsVerifier& SpacetimeTool::activeVerifier() const {
  static const ForwardDynamicsVerifier defaults;
  return verifier.has() ? verifier.get() : defaults;
}

namespace {
/// The folder the setup's own relative paths (its default results folder, its <plugins>) resolve
/// against: its file's, else the working directory.
std::string setupFolder(const SpacetimeTool& tool) {
  return tool.source().file.empty() ? std::filesystem::current_path().string()
                                    : std::filesystem::absolute(tool.source().file).parent_path().string();
}
}  // namespace

std::string SpacetimeTool::setupFile() const {
  return source().file.empty() ? "" : std::filesystem::absolute(source().file).string();
}

std::string SpacetimeTool::resolvedResultsDirectory() const {
  if (!results_directory.text().empty()) return results_directory.resolved();
  return (std::filesystem::path(setupFolder(*this)) / "results" / name()).lexically_normal().string();
}

namespace {

/// Loads the setup's model; errors about the file as a whole are located at <model_file>.
std::unique_ptr<Model> loadModelOf(const PathProperty& model_file) {
  try {
    return Model::load(model_file.resolved());
  } catch (const InputError& e) {
    // An error at a line of the model is the model's; one about the file as a whole (its kind,
    // an empty file) is located at the <model_file> that names it.
    if (e.line() > 0) throw;
    throw model_file.error(e.file() + ": " + e.message());
  } catch (const Error& e) {
    throw model_file.error(e.what());
  }
}

/// The setup's constraints and their companions (a contact phase's touchdown rows), for `verify`,
/// which builds no problem (after a solve, the problem's boundConstraints()); a constraint not
/// yet initialized may have none.
std::vector<const Constraint*> constraintsAndCompanions(const ComponentListProperty<Constraint>& constraints) {
  std::vector<const Constraint*> out;
  for (const auto& c : constraints.items()) out.push_back(c.get());
  for (const auto& c : constraints.items())
    for (const Constraint* companion : c->companions())
      if (companion) out.push_back(companion);
  return out;
}

/// The times at which the constraints' accelerations or forces may jump (a contact phase's
/// start and end): the replay never steps across one, and restarts there when asked to.
std::vector<double> discontinuityTimes(const std::vector<const Constraint*>& constraints) {
  std::vector<double> out;
  for (const Constraint* c : constraints) {
    const std::vector<double> times = c->discontinuityTimes();
    out.insert(out.end(), times.begin(), times.end());
  }
  return out;
}

/// The markers whose height the constraints govern (contacts, non-penetration, height bounds):
/// the markers whose penetration the soundness check watches.
std::vector<int> groundMarkers(const std::vector<const Constraint*>& constraints) {
  std::vector<int> out;
  for (const Constraint* c : constraints) {
    const std::vector<int> markers = c->groundMarkers();
    out.insert(out.end(), markers.begin(), markers.end());
  }
  return out;
}

/// Per marker, the friction coefficient of the cone its contact forces stay in (the largest, where
/// several constraints push on one marker: the check never fails a force one of them allows).
std::map<int, double> frictionCoefficients(const std::vector<const Constraint*>& constraints) {
  std::map<int, double> out;
  for (const Constraint* c : constraints) {
    const ForceVariables* forces = c->forceVariables();
    if (!forces || !std::isfinite(forces->frictionCoefficient())) continue;
    for (int m : c->groundMarkers()) {
      auto [it, inserted] = out.emplace(m, forces->frictionCoefficient());
      if (!inserted) it->second = std::max(it->second, forces->frictionCoefficient());
    }
  }
  return out;
}

/// The solution as the parameterization represents it, exact at any time.
SolutionMotion parameterizedMotion(SpacetimeProblem& problem, const Eigen::VectorXd& x, const Trajectory& solution) {
  SolutionMotion motion;
  motion.initialTime = solution.times().front();
  motion.finalTime = solution.times().back();
  motion.breakpoints = solution.times();  // the output times: nodes (and midpoints, knots)
  motion.source = "parameterization";
  motion.evaluate = [&problem, &x](double t, Side side, MotionSample& out) {
    problem.motionAt(x, t, side, out.q, out.qd, out.qdd, out.tau, out.markerForces);
  };
  return motion;
}

/// A .sto of this model's motion: columns under a rotational coordinate's path are in degrees
/// when the file says inDegrees=yes.
Trajectory readMotionSto(const std::string& path, const Model& model) {
  return readSto(path, [&](const std::string& label) {
    for (const auto& c : model.coordinates())
      if (label.rfind(c.path + "/", 0) == 0) return c.rotational;
    return false;
  });
}

}  // namespace

Eigen::VectorXd SpacetimeTool::guessFromFile(SpacetimeProblem& problem, const Model& model, const std::string& file,
                                             const PropertyBase* owner) const {
  try {
    const Trajectory motion = readMotionSto(file, model);
    if (coordinate_ranges) checkTrajectoryWithinRanges(model, motion, file);
    return problem.guessFromTrajectory(motion);
  } catch (const InputError&) {
    throw;  // located in the .sto file
  } catch (const Error& e) {
    if (owner) throw owner->error(e.what());
    throw Error(file + ": error: " + e.what());
  }
}

namespace {

/// Without the law, throws `lawProperty`'s error for an unactuated coordinate that no bound
/// constraint's rows depend on (sparsity()): nothing but the objective would decide its motion.
void refuseAFreeUnactuatedCoordinate(const Model& model, const std::vector<Constraint*>& bound,
                                     const Property<bool>& lawProperty) {
  const int n = model.numCoordinates();
  for (int i = 0; i < n; ++i) {
    if (model.coordinates()[i].actuated) continue;
    bool constrained = false;
    for (const Constraint* c : bound) {
      PointSparsity s;
      c->sparsity(n, s);
      constrained = constrained || s.q.col(i).any() || s.qd.col(i).any() || s.qdd.col(i).any() || s.tau.col(i).any();
    }
    if (!constrained)
      throw lawProperty.error("false, and coordinate '" + model.coordinates()[i].name +
                              "' is unactuated with no constraint on it: nothing physical would decide its motion; "
                              "remove <unactuated_dynamics>false</unactuated_dynamics> (the law is on by default) or "
                              "constrain the coordinate");
  }
}

}  // namespace

std::unique_ptr<SpacetimeProblem> SpacetimeTool::buildProblem(const Model& model) {
  SpacetimeProblem::TimeSettings times;
  times.initialTime = time_range.get()[0];
  times.finalTime = time_range.get()[1];
  if (final_time_bounds.get().size() == 2) {
    times.freeFinalTime = true;
    times.finalTimeLower = final_time_bounds.get()[0];
    times.finalTimeUpper = final_time_bounds.get()[1];
  }
  std::vector<Objective*> objectiveList;
  for (const auto& o : objectives.items()) objectiveList.push_back(o.get());
  auto problem =
      std::make_unique<SpacetimeProblem>(model, parameterization.get(), objectiveList, boundConstraints(model), times,
                                         TranscriptionOptions{actuator_force_variables});
  problem->setNumThreads(num_threads);
  if (!unactuated_dynamics) refuseAFreeUnactuatedCoordinate(model, problem->boundConstraints(), unactuated_dynamics);
  if (!initial_guess.text().empty())
    problem->setInitialGuess(guessFromFile(*problem, model, initial_guess.resolved(), &initial_guess),
                             guessNearSolution_);
  return problem;
}

std::vector<Constraint*> SpacetimeTool::boundConstraints(const Model& model) {
  std::vector<Constraint*> out;
  bool unactuated = false;
  for (const CoordinateInfo& c : model.coordinates()) unactuated = unactuated || !c.actuated;
  if (unactuated_dynamics && unactuated && !listedLaw(constraints)) {
    if (!law_) {
      law_ = std::make_unique<UnactuatedDynamics>();
      law_->setName("unactuated_dynamics");
    }
    out.push_back(law_.get());
  }
  if (!unactuated_dynamics && unactuated)
    spdlog::warn("{}: unactuated_dynamics is false: nothing holds the unactuated coordinates to the physical law",
                 name());
  std::vector<std::string> clamped;
  for (const CoordinateInfo& c : model.coordinates())
    if (c.clamped && (std::isfinite(c.rangeMin) || std::isfinite(c.rangeMax))) clamped.push_back(c.name);
  if (coordinate_ranges && !clamped.empty()) {
    if (!ranges_) {
      ranges_ = std::make_unique<CoordinateBounds>();
      ranges_->setName("coordinate_ranges");
    }
    ranges_->coordinates = clamped;  // at their ranges: CoordinateBounds' default
    out.push_back(ranges_.get());
  }
  if (const Constraint* listed = listedLaw(constraints))
    spdlog::info("{}: constraint '{}' (UnactuatedDynamics) states the law that every setup has by default", name(),
                 listed->name());
  for (const auto& c : constraints.items()) out.push_back(c.get());
  return out;
}

std::vector<int> SpacetimeTool::continuationMeshes() const {
  if (!mesh_continuation.get().empty()) return mesh_continuation.get();
  // A given guess is the user's start; a fine mesh's solve from the generated guess ends at
  // another optimum, or does not converge, where a coarse mesh's solution leads it to the one
  // the coarse mesh finds (Tests/Benchmarks/RESULTS.md). Each stage is 4 times finer: fewer
  // total iterations than doubling, with every stage's guess still near its optimum.
  std::vector<int> meshes;
  if (coarse_mesh == 0 || !initial_guess.text().empty() || !parameterization.has()) return meshes;
  const int ownMesh = parameterization->meshSize();
  for (long mesh = coarse_mesh; 4 * static_cast<long>(coarse_mesh) <= ownMesh && mesh < ownMesh; mesh *= 4)
    meshes.push_back(static_cast<int>(mesh));
  return meshes;
}

std::unique_ptr<SpacetimeProblem> SpacetimeTool::solveMeshContinuation(const Model& model, Result& result) {
  // Each coarse solve starts from the previous one's motion and forces, the final problem from
  // the last of them.
  Trajectory previous;
  const int ownMesh = parameterization->meshSize();
  for (int mesh : continuationMeshes()) {
    parameterization->setMeshSize(mesh);
    const std::unique_ptr<SpacetimeProblem> coarse = buildProblem(model);
    if (previous.numRows() > 0) coarse->setInitialGuess(coarse->guessFromTrajectory(previous));
    spdlog::info("{}: mesh continuation, {} intervals: {} variables, {} constraints", name(), mesh,
                 coarse->numVariables(), coarse->numConstraints());
    result.continuation.push_back({mesh, solver->solve(*coarse)});
    const SolverResult& solved = result.continuation.back().solver;
    if (!solved.evaluationError.empty()) throw Error(setupFile() + ": error: " + solved.evaluationError);
    previous = coarse->solution(solved.x);
    if (solved.interrupted) {
      result.interruptedDuring = "mesh continuation on " + std::to_string(mesh) + " intervals";
      result.interruptedAtIteration = solved.iterations;
      break;
    }
    // Stages the user did not ask for must not make the run worse than one solve: after a coarse
    // solve that fails, the setup's mesh starts from its own guess, as it would without them.
    if (!solved.success && mesh_continuation.get().empty()) {
      spdlog::info("{}: mesh continuation on {} intervals ended {}; the setup's mesh starts from its own guess",
                   name(), mesh, solved.status);
      previous = Trajectory();
      break;
    }
  }
  parameterization->setMeshSize(ownMesh);
  std::unique_ptr<SpacetimeProblem> problem = buildProblem(model);
  if (previous.numRows() > 0) problem->setInitialGuess(problem->guessFromTrajectory(previous));
  return problem;
}

void SpacetimeTool::explainFailure(SpacetimeProblem& problem, Result& result) const {
  const Eigen::VectorXd& x = result.solver.x;
  const double tolerance = result.solver.constraintTolerance;
  result.likelyCauses = physicalCauses(problem, x, tolerance);
  for (std::string& cause : numericalCauses(problem, x, tolerance)) result.likelyCauses.push_back(std::move(cause));
  // Ipopt declares a problem infeasible when its restoration phase converges to a point that
  // minimizes the constraints' violation locally: the violations there are the smallest
  // relaxation it found, which is worth saying in those words.
  if (result.solver.status == "Infeasible_Problem_Detected")
    result.likelyCauses.push_back("Ipopt's restoration phase found no feasible point near its path: it ended where the "
                                  "constraints' violation is locally smallest, so the violations listed are the "
                                  "smallest relaxation it found (locally: another start may find a feasible one)");
  result.whatToTry = result.solver.whatToTry;
  const int mesh = parameterization->meshSize();
  result.whatToTry.push_back("a finer mesh: " + parameterization->typeName() + " '" + parameterization->name() +
                             "' has " + std::to_string(mesh) + " intervals; try <num_intervals>" +
                             std::to_string(2 * mesh) + "</num_intervals>");
  if (continuationMeshes().empty() && mesh >= 8)
    result.whatToTry.push_back("coarse meshes first: <mesh_continuation>" + std::to_string(mesh / 4) + " " +
                               std::to_string(mesh / 2) + "</mesh_continuation> starts from their solutions");
  if (final_time_bounds.get().empty())
    result.whatToTry.push_back("more time: a longer <time_range>, or a free final time with <final_time_bounds>");
  else
    result.whatToTry.push_back("a wider <final_time_bounds>, or a guess of the final time (the end of "
                               "<time_range>) nearer the answer");
  if (initial_guess.text().empty())
    result.whatToTry.push_back("another start: <initial_guess> with a motion file (a solution.sto of a related setup)");
}

SpacetimeTool::Result SpacetimeTool::run(const std::string& resultsDirectory, bool overwriteOtherSetups) {
  const std::string folder = resultsDirectory.empty() ? resolvedResultsDirectory() : resultsDirectory;
  if (!overwriteOtherSetups)
    refuseAnotherSetupsResults(folder, setupFile());
  checkWritableFolder(folder);  // before the solve, not after it
  const std::string modelPath = model_file.resolved();
  std::unique_ptr<Model> model = loadModelOf(model_file);
  Result result;
  std::unique_ptr<SpacetimeProblem> built = solveMeshContinuation(*model, result);
  spdlog::info("{}: {} variables, {} constraints, {} evaluation points", name(), built->numVariables(),
               built->numConstraints(), built->numEvaluationPoints());

  if (result.interrupted()) {
    // The coarse solve's point, on the final mesh: what the next solve would have started from.
    result.solver.status = "Interrupted";
    result.solver.interrupted = true;
    result.solver.x = built->initialGuess();
    result.solver.objective = built->objective(result.solver.x);
    result.solver.history = result.continuation.back().solver.history;
    result.solver.iterations = result.continuation.back().solver.iterations;
  } else {
    result.solver = solver->solve(*built);
    if (!result.solver.evaluationError.empty()) throw Error(setupFile() + ": error: " + result.solver.evaluationError);
    if (result.solver.interrupted) {
      result.interruptedDuring = "the solve";
      result.interruptedAtIteration = result.solver.iterations;
    }
  }
  if (mesh_refinement.has() && result.solver.success) {  // refining a failed solve refines nothing sound
    const auto solve = [&](SpacetimeProblem& p) {
      SolverResult solved = solver->solve(p);
      if (!solved.evaluationError.empty()) throw Error(setupFile() + ": error: " + solved.evaluationError);
      return solved;
    };
    RefinementSteps steps{[&] { return buildProblem(*model); }, solve, parameterizedMotion};
    built = mesh_refinement->refine(*model, parameterization.get(), std::move(built), result.solver, steps,
                                    result.refinement, name());
    if (result.refinement.status == "interrupted") {
      result.interruptedDuring = "mesh refinement on " + std::to_string(result.refinement.rounds.back().intervals) +
                                 " intervals";
      result.interruptedAtIteration = result.refinement.rounds.back().iterations;
    }
  }
  SpacetimeProblem& problem = *built;
  result.numVariables = problem.numVariables();
  result.numConstraints = problem.numConstraints();
  result.finalTime = problem.finalTime(result.solver.x);
  result.objectiveBreakdown = problem.objectiveBreakdown(result.solver.x);
  result.worstViolations = worstConstraintViolations(problem, result.solver.x, 10, result.solver.constraintTolerance);
  if (!result.solver.success && !result.interrupted()) explainFailure(problem, result);
  result.solution = problem.solution(result.solver.x);
  result.solution.metadata["kinematics"] = parameterization->fileKinematics();
  result.warnings = problem.warnings();
  result.resultsDirectory = folder;

  const auto dir = std::filesystem::path(result.resultsDirectory);
  std::vector<std::pair<std::string, std::string>> files{
      {(dir / "solution.sto").string(), stoText(result.solution, (dir / "solution.sto").string())},
      {(dir / "history.csv").string(), historyCsv(result.solver.history)}};
  // The forward-dynamics replay of the solution, with the parameterization's exact forces; after
  // an interruption only when asked for (spacetime-tool verify), since the point is not a solution.
  const std::vector<const Constraint*> bound(problem.boundConstraints().begin(), problem.boundConstraints().end());
  const ForwardDynamicsVerifier& check = activeVerifier();
  if (check.enabled && !result.interrupted()) {
    spdlog::info("{}: verification: the forward-dynamics replay of the solution (Ctrl-C stops it, keeping the solve)",
                 name());
    result.verification = check.verify(*model, parameterizedMotion(problem, result.solver.x, result.solution),
                                       discontinuityTimes(bound));
    result.verified = !result.verification.interrupted;
    if (result.verified) {
      const std::string path = (dir / "verification.sto").string();
      files.emplace_back(path, stoText(verificationTrajectory(result.verification), path));
    } else {  // a replay cut short says nothing of the rest; `spacetime-tool verify` runs it whole
      result.interruptedDuring = "the verifier's replay (at t = " + formatDouble(result.verification.integratorFailureTime) +
                                 " s) of the solve that finished";
      result.interruptedAtIteration = result.solver.iterations;
    }
  }

  // The law and the contact conditions between the evaluation points, where the transcription
  // does not hold them.
  result.soundness = assessPhysicalSoundness(*model, parameterizedMotion(problem, result.solver.x, result.solution),
                                             groundMarkers(bound), frictionCoefficients(bound));
  if (result.verified) check.checkContactConditions(result.soundness, result.verification);
  files.emplace_back((dir / "summary.json").string(), summaryJson(*this, result, modelPath));
  try {
    std::filesystem::create_directories(dir);
    writeFilesAtomically(files);
    // A replay of an earlier run's solution would sit beside this one's as if it were its own.
    if (!result.verified) std::filesystem::remove(dir / "verification.sto");
  } catch (const std::exception& e) {
    result.writeError = e.what();
  }
  return result;
}

VerificationReport SpacetimeTool::verifySolution(const std::string& solutionFile, const std::string& outputDirectory) {
  std::unique_ptr<Model> model = loadModelOf(model_file);
  const std::string path = solutionFile.empty()
                               ? (std::filesystem::path(resolvedResultsDirectory()) / "solution.sto").string()
                               : std::filesystem::absolute(solutionFile).string();
  if (!std::filesystem::is_regular_file(path))
    throw Error("the solution file '" + path + "' does not exist" +
                (solutionFile.empty() ? " (run the setup first, or give --solution FILE)" : ""));
  const Trajectory trajectory = readMotionSto(path, *model);
  SolutionMotion motion;
  try {
    motion = interpolateSolution(trajectory, *model);
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw Error(path + ": error: " + e.what());
  }
  VerificationReport report = activeVerifier().verify(*model, motion, discontinuityTimes(constraintsAndCompanions(constraints)));

  // The file's time range must be the setup's (a shifted time column fails here even when the
  // shift is a pure translation, which the time-invariant physics cannot see).
  const double t0 = time_range.get()[0], tf = time_range.get()[1];
  const double first = trajectory.times().front(), last = trajectory.times().back();
  const double eps = 1e-9 * std::max({1.0, std::abs(t0), std::abs(tf)});
  if (std::abs(first - t0) > eps)
    report.problems.push_back("the solution's time column starts at t = " + formatDouble(first) +
                              " s, not at the setup's initial time " + formatDouble(t0) + " s");
  if (final_time_bounds.get().size() == 2) {
    if (last < final_time_bounds.get()[0] - eps || last > final_time_bounds.get()[1] + eps)
      report.problems.push_back("the solution's time column ends at t = " + formatDouble(last) +
                                " s, outside the setup's final_time_bounds [" + formatDouble(final_time_bounds.get()[0]) +
                                ", " + formatDouble(final_time_bounds.get()[1]) + "] s");
  } else if (std::abs(last - tf) > eps) {
    report.problems.push_back("the solution's time column ends at t = " + formatDouble(last) +
                              " s, not at the setup's final time " + formatDouble(tf) + " s");
  }
  if (!report.problems.empty()) report.passed = false;

  const std::filesystem::path dir =
      outputDirectory.empty() ? std::filesystem::path(path).parent_path() : std::filesystem::path(outputDirectory);
  std::filesystem::create_directories(dir);
  writeSto(verificationTrajectory(report), (dir / "verification.sto").string());
  nlohmann::ordered_json out;
  out["setup"] = setupFile();
  out["solution"] = path;
  out["model"] = model_file.resolved();
  out["verification"] = nlohmann::ordered_json::parse(verificationJson(report));
  writeFileAtomically((dir / "verification.json").string(), out.dump(2) + "\n");
  return report;
}

DerivativeCheckReport SpacetimeTool::checkDerivatives(const std::string& solutionFile,
                                                     const DerivativeCheckOptions& options) {
  std::unique_ptr<Model> model = loadModelOf(model_file);
  const std::unique_ptr<SpacetimeProblem> problem = buildProblem(*model);
  Eigen::VectorXd x = problem->initialGuess();
  if (!solutionFile.empty()) {
    if (!std::filesystem::is_regular_file(solutionFile))
      throw Error("the solution file '" + solutionFile + "' does not exist");
    x = guessFromFile(*problem, *model, std::filesystem::absolute(solutionFile).string(), nullptr);
  }
  return spacetime::checkDerivatives(*problem, x, options);
}

Trajectory SpacetimeTool::initialGuessMotion() {
  std::unique_ptr<Model> model = loadModelOf(model_file);
  const std::unique_ptr<SpacetimeProblem> problem = buildProblem(*model);
  return problem->solution(problem->initialGuess());
}

std::unique_ptr<SpacetimeTool> readSetup(const std::string& path, Registry& registry) {
  // Plugins first: the rest of the file may use their components.
  tinyxml2::XMLDocument document;
  const tinyxml2::XMLElement* root = &loadRootElement(document, path, "setup file");
  if (std::string(root->Name()) != "SpacetimeTool")
    throw InputError(path, root->GetLineNum(), root->Name(),
                     "the root element of a setup must be <SpacetimeTool>, found <" + std::string(root->Name()) + ">" +
                         didYouMean(root->Name(), {"SpacetimeTool"}));
  if (const auto* plugins = root->FirstChildElement("plugins")) {
    const auto folder = std::filesystem::absolute(path).parent_path();
    for (const std::string& library : splitWhitespace(plugins->GetText() ? plugins->GetText() : "")) {
      std::filesystem::path p(library);
      if (p.is_relative()) p = folder / p;
      try {
        registry.loadLibrary(p.string());
      } catch (const Error& e) {
        throw InputError(path, plugins->GetLineNum(), "SpacetimeTool/plugins", e.what());
      }
    }
  }
  XmlContext context(path, registry);
  auto component = readComponent(*root, context, SpacetimeTool::kKind);
  return std::unique_ptr<SpacetimeTool>(static_cast<SpacetimeTool*>(component.release()));
}

void writeSetup(const SpacetimeTool& tool, const std::string& path) {
  const std::string folder = std::filesystem::absolute(path).parent_path().lexically_normal().string();
  tinyxml2::XMLDocument document;
  writeComponentDocument(tool, document, folder);
  // <plugins> is a list of strings, not of PathProperty, because readSetup loads them before
  // reading the rest: rewritten here as writeComponentDocument rewrites the file paths.
  if (!tool.plugins.get().empty()) {
    std::vector<std::string> plugins;
    for (const std::string& library : tool.plugins.get())
      plugins.push_back(rebasePath(library, setupFolder(tool), folder));
    document.RootElement()->FirstChildElement("plugins")->SetText(joinNames(plugins, " ").c_str());
  }
  writeFileAtomically(path, printDocument(document));
}

}  // namespace spacetime
