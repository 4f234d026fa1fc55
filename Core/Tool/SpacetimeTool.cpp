#include "Core/Tool/SpacetimeTool.h"

#include <spdlog/spdlog.h>
#include <tinyxml2.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "Core/Common/Text.h"
#include "Core/Common/XmlError.h"
#include "Core/Component/Registry.h"
#include "Core/Component/XmlIO.h"
#include "Core/Model/Model.h"
#include "Core/Problem/SpacetimeProblem.h"
#include "Core/Trajectory/AtomicFile.h"
#include "Core/Trajectory/StoFile.h"

namespace spacetime {

void SpacetimeTool::validate() const {
  if (!final_time_bounds.get().empty() && final_time_bounds.get().size() != 2)
    throw final_time_bounds.error("expected 2 numbers (lower upper) or nothing, got " +
                                  std::to_string(final_time_bounds.get().size()));
  for (double t : time_range.get())
    if (!std::isfinite(t)) throw time_range.error("expected finite times, got " + formatDouble(t));
  if (num_threads < 0) throw num_threads.error("expected 0 (one per core) or a positive count");
  if (time_range.get()[1] <= time_range.get()[0])
    throw time_range.error("the final time must exceed the initial time");
  if (final_time_bounds.get().size() == 2 &&
      !(final_time_bounds.get()[0] > time_range.get()[0] && final_time_bounds.get()[1] >= final_time_bounds.get()[0]))
    throw final_time_bounds.error("expected initial time < lower <= upper");
}

std::string SpacetimeTool::resolvedResultsDirectory() const {
  if (!results_directory.text().empty()) return results_directory.resolved();
  const std::string base = source().file.empty()
                               ? std::filesystem::current_path().string()
                               : std::filesystem::absolute(source().file).parent_path().string();
  return (std::filesystem::path(base) / "results" / name()).lexically_normal().string();
}

namespace {

std::string historyCsv(const std::vector<IterationRecord>& history) {
  std::ostringstream out;
  out << "iteration,objective,primal_infeasibility,dual_infeasibility,elapsed_seconds\n";
  out << std::setprecision(17);
  for (const auto& h : history)
    out << h.iteration << ',' << h.objective << ',' << h.primalInfeasibility << ','
        << h.dualInfeasibility << ',' << h.elapsedSeconds << '\n';
  return out.str();
}

}  // namespace

SpacetimeTool::Result SpacetimeTool::run(const std::string& resultsDirectory) {
  const std::string modelPath = model_file.resolved();
  std::unique_ptr<Model> model;
  try {
    model = Model::load(modelPath);
  } catch (const InputError& e) {
    // An error at a line of the model is the model's; one about the file as a whole (its kind,
    // an empty file) is located at the <model_file> that names it.
    if (e.line() > 0) throw;
    throw model_file.error(e.file() + ": " + e.message());
  } catch (const Error& e) {
    throw model_file.error(e.what());
  }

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
  std::vector<Constraint*> constraintList;
  for (const auto& c : constraints.items()) constraintList.push_back(c.get());
  SpacetimeProblem problem(*model, parameterization.get(), objectiveList, constraintList, times);
  problem.setNumThreads(num_threads);
  if (!initial_guess.text().empty()) {
    try {
      const Trajectory guess = readSto(initial_guess.resolved(), [&](const std::string& label) {
        for (const auto& c : model->coordinates())
          if (label.rfind(c.path + "/", 0) == 0) return c.rotational;
        return false;
      });
      problem.setInitialGuess(problem.guessFromTrajectory(guess));
    } catch (const InputError&) {
      throw;  // located in the .sto file
    } catch (const Error& e) {
      throw initial_guess.error(e.what());
    }
  }
  spdlog::info("{}: {} variables, {} constraints, {} evaluation points", name(), problem.numVariables(),
               problem.numConstraints(), problem.numEvaluationPoints());

  Result result;
  result.solver = solver->solve(problem);
  result.numVariables = problem.numVariables();
  result.numConstraints = problem.numConstraints();
  result.finalTime = problem.finalTime(result.solver.x);
  result.objectiveBreakdown = problem.objectiveBreakdown(result.solver.x);
  result.solution = problem.solution(result.solver.x);
  result.resultsDirectory = resultsDirectory.empty() ? resolvedResultsDirectory() : resultsDirectory;

  std::filesystem::create_directories(result.resultsDirectory);
  const auto dir = std::filesystem::path(result.resultsDirectory);
  writeSto(result.solution, (dir / "solution.sto").string());
  writeFileAtomically((dir / "history.csv").string(), historyCsv(result.solver.history));

  nlohmann::ordered_json summary;
  summary["setup"] = source().file.empty() ? "" : std::filesystem::absolute(source().file).string();
  summary["name"] = name();
  summary["status"] = result.solver.status;
  summary["success"] = result.solver.success;
  summary["objective"] = result.solver.objective;
  nlohmann::ordered_json breakdown = nlohmann::ordered_json::object();
  for (const auto& [component, value] : result.objectiveBreakdown) breakdown[component] = value;
  summary["objective_breakdown"] = breakdown;
  summary["iterations"] = result.solver.iterations;
  summary["solve_seconds"] = result.solver.seconds;
  summary["primal_infeasibility"] = result.solver.primalInfeasibility;
  summary["num_variables"] = result.numVariables;
  summary["num_constraints"] = result.numConstraints;
  summary["final_time"] = result.finalTime;
  summary["model"] = modelPath;
  summary["files"] = {{"solution", "solution.sto"}, {"history", "history.csv"}};
  writeFileAtomically((dir / "summary.json").string(), summary.dump(2) + "\n");
  return result;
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

void registerCoreComponents(Registry& registry) {
  registry.add<SpacetimeTool>("A spacetime study: model, time range, parameterization, objectives, constraints, solver.");
}

}  // namespace spacetime
