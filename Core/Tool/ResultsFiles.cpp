#include "Core/Tool/ResultsFiles.h"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "Core/Common/Error.h"

namespace spacetime {

std::string summaryJson(const SpacetimeTool& tool, const SpacetimeTool::Result& result, const std::string& modelPath) {
  using Result = SpacetimeTool::Result;
  nlohmann::ordered_json summary;
  summary["setup"] = tool.setupFile();
  summary["name"] = tool.name();
  summary["status"] = result.interrupted() ? std::string("Interrupted") : result.solver.status;
  summary["success"] = result.solver.success && !result.interrupted();
  if (result.interrupted())
    summary["interrupted"] = {{"during", result.interruptedDuring},
                              {"iteration", result.interruptedAtIteration},
                              {"kept", result.solver.interrupted ? "that iteration's point" : "the last solve that finished"}};
  summary["objective"] = result.solver.objective;
  nlohmann::ordered_json breakdown = nlohmann::ordered_json::object();
  for (const auto& [component, value] : result.objectiveBreakdown) breakdown[component] = value;
  summary["objective_breakdown"] = breakdown;
  summary["iterations"] = result.solver.iterations;
  if (!result.continuation.empty()) {
    nlohmann::ordered_json stages = nlohmann::ordered_json::array();
    for (const Result::Stage& stage : result.continuation)
      stages.push_back({{"mesh", stage.meshSize},
                        {"status", stage.solver.status},
                        {"objective", stage.solver.objective},
                        {"iterations", stage.solver.iterations},
                        {"solve_seconds", stage.solver.seconds}});
    summary["mesh_continuation"] = stages;
  }
  if (!result.refinement.rounds.empty()) {
    nlohmann::ordered_json rounds = nlohmann::ordered_json::array();
    for (const RefinementRound& r : result.refinement.rounds)
      rounds.push_back({{"intervals", r.intervals},
                        {"max_residual_share", r.maxResidual},
                        {"max_kinematic_defect_share", r.maxDefect},
                        {"status", r.status},
                        {"objective", r.objective},
                        {"iterations", r.iterations},
                        {"solve_seconds", r.seconds}});
    summary["mesh_refinement"] = rounds;
    summary["mesh_refinement_status"] = result.refinement.status;
    summary["mesh_refinement_tolerances"] = {{"residual", tool.mesh_refinement->residual_tolerance.get()},
                                             {"kinematic_defect", tool.mesh_refinement->defect_tolerance.get()}};
    summary["mesh_refinement_final_mesh"] = {{"knots", result.refinement.knots},
                                             {"max_residual_share", result.refinement.residuals},
                                             {"max_kinematic_defect_share", result.refinement.defects}};
  }
  summary["solve_seconds"] = result.solver.seconds;
  if (!result.solver.notes.empty()) summary["solver_notes"] = result.solver.notes;
  summary["primal_infeasibility"] = result.solver.primalInfeasibility;
  nlohmann::ordered_json violations = nlohmann::ordered_json::array();
  for (const auto& v : result.worstViolations)
    violations.push_back({{"constraint", v.name}, {"row", v.row}, {"violation", v.violation}, {"value", v.value}});
  summary["worst_violations"] = violations;
  if (!result.solver.success) {
    summary["likely_causes"] = result.likelyCauses;
    summary["what_to_try"] = result.whatToTry;
  }
  summary["num_variables"] = result.numVariables;
  summary["num_constraints"] = result.numConstraints;
  summary["final_time"] = result.finalTime;
  summary["warnings"] = result.warnings;
  summary["model"] = modelPath;
  summary["files"] = {{"solution", "solution.sto"}, {"history", "history.csv"}};
  if (result.verified) summary["files"]["verification"] = "verification.sto";
  summary["physical_soundness"] = nlohmann::ordered_json::parse(physicalSoundnessJson(result.soundness));
  summary["verification"] = result.verified ? nlohmann::ordered_json::parse(verificationJson(result.verification))
                                            : nlohmann::ordered_json{{"enabled", false}};
  return summary.dump(2) + "\n";
}

std::string historyCsv(const std::vector<IterationRecord>& history) {
  std::ostringstream out;
  out << "iteration,objective,primal_infeasibility,dual_infeasibility,elapsed_seconds\n";
  out << std::setprecision(17);
  for (const auto& h : history)
    out << h.iteration << ',' << h.objective << ',' << h.primalInfeasibility << ','
        << h.dualInfeasibility << ',' << h.elapsedSeconds << '\n';
  return out.str();
}

void refuseAnotherSetupsResults(const std::string& folder, const std::string& setup) {
  const auto summaryFile = std::filesystem::path(folder) / "summary.json";
  if (setup.empty() || !std::filesystem::is_regular_file(summaryFile)) return;
  std::ifstream in(summaryFile);
  const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  if (summary.is_discarded() || !summary.contains("setup") || !summary["setup"].is_string()) return;
  const std::string other = summary["setup"].get<std::string>();
  if (other.empty() || other == setup) return;
  throw Error("the results folder " + folder + " holds the results of another setup, " + other +
              "; give this one another name or <results_directory>, or --results-dir DIR, or --overwrite to "
              "replace them");
}

}  // namespace spacetime
