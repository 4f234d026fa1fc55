// Specification of the spacetime-tool command line (Core/Tool/spacetime_tool_main.cpp), run as a
// separate process exactly as a user runs it: --version, --help, list-types, print-xml, running a
// setup into --results-dir, and a setup whose solve fails (exit 1, results still written).
// The malformed-input corpus (Tests/Malformed/) covers how bad input is reported.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "Core/Common/Text.h"
#include "Core/Component/Registry.h"
#include "Core/Component/XmlIO.h"
#include "Core/Tool/CoreComponents.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Core/Version.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Tests/Support/ToolRuns.h"
#include "Tests/Support/Expectations.h"

/// Expects `text` to contain `part`, printing the whole text if not.
namespace spacetime {
namespace {
namespace fs = std::filesystem;

using test::kSource;
using test::lines;
using test::quoted;
using test::readText;
using test::runTool;
using test::ToolRun;

/// A fresh folder for one test (tests may run in parallel processes), e.g. "scratch" or "capture".
fs::path scratchFolder(const std::string& what = "scratch") { return test::freshTestFolder("spacetime_toolcli", what); }

/// particle_A's setup text with its model path made absolute, to write anywhere.
std::string particleASetup() {
  std::string setup = readText(kSource + "/Setups/particle_A.xml");
  const std::string model = "../Models/particle.osim";
  setup.replace(setup.find(model), model.size(), kSource + "/Models/particle.osim");
  return setup;
}

TEST(ToolCli, VersionPrintsTheVersion) {
  const ToolRun run = runTool("--version");
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_CONTAINS(run.out, SPACETIME_VERSION_STRING);
}

TEST(ToolCli, HelpExitsZeroAndNamesTheCommands) {
  const ToolRun run = runTool("--help");
  EXPECT_EQ(run.exitCode, 0) << run.err;
  for (const char* part : {"list-types", "print-xml", "check-derivatives", "--diagnostics", "--results-dir", "--library",
                           "--log-level", "setup"})
    EXPECT_CONTAINS(run.out, part);
}

TEST(ToolCli, NoSetupIsAUsageError) {
  const ToolRun run = runTool("");
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_CONTAINS(run.err, "no setup file given");
}

TEST(ToolCli, ListTypesGroupsEveryBuiltInTypeByKindWithItsProperties) {
  const ToolRun run = runTool("list-types");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  // The output: "Kind:" headers, "  Type - doc" under them, "      property (type): doc" under those.
  std::map<std::string, std::string> kindOf;                     // type -> the kind it is listed under
  std::map<std::string, std::vector<std::string>> propertiesOf;  // type -> property lines
  std::string kind, type;
  for (const std::string& line : lines(run.out)) {
    if (line.empty()) continue;
    if (line[0] != ' ') {
      ASSERT_EQ(line.back(), ':') << "not a kind header: " << line;
      kind = line.substr(0, line.size() - 1);
    } else if (line.rfind("      ", 0) == 0) {
      ASSERT_FALSE(type.empty()) << "a property before any type: " << line;
      propertiesOf[type].push_back(trim(line));
    } else {
      const auto dash = line.find(" - ");
      ASSERT_NE(dash, std::string::npos) << "not a type line: " << line;
      type = trim(line.substr(0, dash));
      ASSERT_FALSE(kind.empty()) << "a type before any kind: " << line;
      kindOf[type] = kind;
    }
  }
  const std::map<std::string, std::string> expected = {
      {"PiecewiseLinear", "TrajectoryParameterization"}, {"Effort", "Objective"},
      {"PoseAtTime", "Constraint"},  {"ForceMagnitudeLimit", "Constraint"},
      {"IpoptSolver", "Solver"},     {"SpacetimeTool", "Tool"}};
  for (const auto& [t, k] : expected) {
    ASSERT_TRUE(kindOf.count(t)) << t << " is not listed:\n" << run.out;
    EXPECT_EQ(kindOf[t], k) << t;
  }
  // Every property of every registered type, with its type and doc, in declaration order.
  for (const std::string& t : test::builtinRegistry().typeNames()) {
    ASSERT_TRUE(kindOf.count(t)) << t << " is not listed";
    EXPECT_EQ(kindOf[t], test::builtinRegistry().find(t)->kind) << t;
    const auto& properties = test::builtinRegistry().find(t)->prototype->properties();
    ASSERT_EQ(propertiesOf[t].size(), properties.size()) << t;
    for (size_t i = 0; i < properties.size(); ++i) {
      const auto* p = properties[i];
      EXPECT_EQ(propertiesOf[t][i], p->name() + " (" + p->typeDescription() + (p->required() ? ", required" : "") +
                                        "): " + p->doc());
    }
  }
  EXPECT_CONTAINS(propertiesOf["SpacetimeTool"][0], "model_file (file path, required)");
}

TEST(ToolCli, PrintXmlOfIpoptSolverReadsBackToTheSameXml) {
  const ToolRun run = runTool("print-xml IpoptSolver");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_CONTAINS(run.out, "<IpoptSolver");
  EXPECT_CONTAINS(run.out, "<linear_solver>mumps</linear_solver>");
  const fs::path file = scratchFolder() / "ipopt.xml";
  std::ofstream(file) << run.out;

  Registry registry;
  registry.loadBuiltins();
  const auto solver = readComponentFile(file.string(), "Solver", registry);
  ASSERT_NE(solver, nullptr);
  EXPECT_EQ(solver->typeName(), "IpoptSolver");
  EXPECT_EQ(toXmlString(*solver, true), run.out);
  EXPECT_EQ(toXmlString(*solver), toXmlString(*registry.create("IpoptSolver")));
}

TEST(ToolCli, PrintXmlOfAnUnknownTypeFails) {
  const ToolRun unknown = runTool("print-xml NoSuchType");
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_TRUE(unknown.out.empty()) << unknown.out;
  EXPECT_EQ(unknown.errorLines().size(), 1u) << unknown.err;
  EXPECT_CONTAINS(unknown.err, "error: unknown component type 'NoSuchType'");
  EXPECT_CONTAINS(unknown.err, "IpoptSolver");  // nothing near: the known types are listed

  const ToolRun nearMiss = runTool("print-xml IpoptSolvr");
  EXPECT_EQ(nearMiss.exitCode, 2);
  EXPECT_CONTAINS(nearMiss.err, "unknown component type 'IpoptSolvr'");
  EXPECT_CONTAINS(nearMiss.err, "did you mean 'IpoptSolver'");

  const ToolRun otherCase = runTool("print-xml poseattime");
  EXPECT_EQ(otherCase.exitCode, 2);
  EXPECT_CONTAINS(otherCase.err, "did you mean 'PoseAtTime'");
}

TEST(ToolCli, AMissingOrExtraArgumentIsBadInputExitTwo) {
  // Exit 2 as the help documents for bad input, not CLI11's own codes (106, 109).
  const ToolRun none = runTool("print-xml");
  EXPECT_EQ(none.exitCode, 2) << none.err;
  EXPECT_CONTAINS(none.err, "type is required");
  const ToolRun two = runTool("print-xml PoseAtTime IpoptSolver");
  EXPECT_EQ(two.exitCode, 2) << two.err;
  EXPECT_CONTAINS(two.err, "IpoptSolver");
  const ToolRun unknownOption = runTool("--no-such-option");
  EXPECT_EQ(unknownOption.exitCode, 2) << unknownOption.err;
}

TEST(ToolCli, ALimitIsRaisedOrLoweredByNameAndAnUnknownOneIsBadInput) {
  const std::string setup = quoted(kSource + "/Setups/pendulum_swingup.xml");
  const ToolRun lowered = runTool("--limit intervals=5 " + setup);
  EXPECT_EQ(lowered.exitCode, 2) << lowered.err;
  EXPECT_EQ(lowered.errorLines().size(), 1u) << lowered.err;
  EXPECT_CONTAINS(lowered.err, "pendulum_swingup.xml:14: error: ");
  EXPECT_CONTAINS(lowered.err, "50 intervals, above the limit of 5 intervals (raise it with --limit intervals=N)");
  const ToolRun unknown = runTool("--limit interval=5 " + setup);
  EXPECT_EQ(unknown.exitCode, 2) << unknown.err;
  EXPECT_CONTAINS(unknown.err, "unknown limit 'interval'; expected intervals, list-length or bodies (did you mean 'intervals'?)");
}

TEST(ToolCli, RunsParticleAIntoTheResultsDir) {
  const fs::path results = scratchFolder() / "results";
  const ToolRun run = runTool("--log-level warn --results-dir " + quoted(results.string()) + " " +
                          quoted(kSource + "/Setups/particle_A.xml"));
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  for (const char* file : {"solution.sto", "summary.json", "history.csv"})
    EXPECT_TRUE(fs::is_regular_file(results / file)) << file;

  const auto summary = nlohmann::json::parse(readText(results / "summary.json"));
  EXPECT_EQ(summary["success"], true);
  EXPECT_EQ(summary["name"], "particle_A");
  EXPECT_EQ(summary["status"], "Solve_Succeeded");
  const double objective = summary["objective"];
  EXPECT_GT(objective, 0);

  // stdout: "particle_A: Solve_Succeeded, objective X, N iterations, S s", the breakdown, the folder.
  const auto out = lines(run.out);
  ASSERT_GE(out.size(), 3u) << run.out;
  EXPECT_EQ(out[0].rfind("particle_A: Solve_Succeeded, objective ", 0), 0u) << out[0];
  const auto at = out[0].find("objective ") + std::string("objective ").size();
  const auto printed = parseDouble(out[0].substr(at, out[0].find(',', at) - at));
  ASSERT_TRUE(printed.has_value()) << out[0];
  EXPECT_DOUBLE_EQ(*printed, objective);
  EXPECT_EQ(out[1], "  fuel: " + formatDouble(summary["objective_breakdown"]["fuel"].get<double>()));
  EXPECT_CONTAINS(run.out, "results: " + results.string());

  const auto history = lines(readText(results / "history.csv"));
  ASSERT_GE(history.size(), 2u);
  EXPECT_EQ(history[0], "iteration,objective,primal_infeasibility,dual_infeasibility,elapsed_seconds");
  EXPECT_CONTAINS(readText(results / "solution.sto"), "endheader");
  // Nothing but the (warn-level) log may reach stderr on success.
  EXPECT_TRUE(run.errorLines().empty()) << run.err;
}

TEST(ToolCli, EachCoarseStagePrintsItsMeshStatusAndIterations) {
  // particle_A solved on 5 intervals first: stdout says so with the stage's own figures, so that a
  // run's iterations add up on screen as they do in summary.json.
  const fs::path dir = scratchFolder("stages");
  std::string setup = particleASetup();
  const std::string range = "<time_range>0 1</time_range>";
  setup.replace(setup.find(range), range.size(), range + "\n    <mesh_continuation>5</mesh_continuation>");
  std::ofstream(dir / "particle_A_staged.xml") << setup;
  const ToolRun run = runTool("--log-level warn --results-dir " + quoted((dir / "results").string()) + " " +
                              quoted((dir / "particle_A_staged.xml").string()));
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  const auto summary = nlohmann::json::parse(readText(dir / "results" / "summary.json"));
  ASSERT_EQ(summary["mesh_continuation"].size(), 1u);
  const auto& stage = summary["mesh_continuation"][0];
  EXPECT_CONTAINS(run.out, "mesh continuation: 5 intervals, " + stage["status"].get<std::string>() + ", " +
                               std::to_string(stage["iterations"].get<int>()) + " iterations, ");
}

TEST(ToolCli, ASolveThatFailsExitsOneAndStillWritesTheSummary) {
  // particle_B with one Ipopt iteration: its thrust limit is not met yet.
  const fs::path dir = scratchFolder();
  std::string setup = readText(kSource + "/Setups/particle_B.xml");
  const std::string model = "<model_file>../Models/particle.osim</model_file>";
  const std::string solver = "<IpoptSolver name=\"ipopt\">";
  ASSERT_NE(setup.find(model), std::string::npos);
  ASSERT_NE(setup.find(solver), std::string::npos);
  setup.replace(setup.find(model), model.size(), "<model_file>" + kSource + "/Models/particle.osim</model_file>");
  setup.replace(setup.find(solver), solver.size(),
                "<IpoptSolver name=\"ipopt\"><max_iterations>1</max_iterations>");
  std::ofstream(dir / "particle_B_one_iteration.xml") << setup;

  // No --results-dir: the default, results/<name> next to the setup.
  const ToolRun run = runTool("--log-level warn " + quoted((dir / "particle_B_one_iteration.xml").string()));
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  EXPECT_CONTAINS(run.err, "error: the solver did not succeed (Maximum_Iterations_Exceeded)");
  const fs::path results = dir / "results" / "particle_B";
  for (const char* file : {"solution.sto", "summary.json", "history.csv"})
    EXPECT_TRUE(fs::is_regular_file(results / file)) << file;
  const auto summary = nlohmann::json::parse(readText(results / "summary.json"));
  EXPECT_EQ(summary["success"], false);
  EXPECT_EQ(summary["status"], "Maximum_Iterations_Exceeded");
  EXPECT_EQ(summary["iterations"], 1);
  EXPECT_GT(summary["primal_infeasibility"].get<double>(), 0);
  EXPECT_CONTAINS(run.out, "particle_B: Maximum_Iterations_Exceeded, objective ");
  // A failed solve says where it is infeasible: the worst rows by component, time and row, on
  // stdout and in the summary.
  EXPECT_CONTAINS(run.out, "worst constraint violations (of ");
  ASSERT_TRUE(summary["worst_violations"].is_array());
  ASSERT_FALSE(summary["worst_violations"].empty());
  const auto& worst = summary["worst_violations"][0];
  EXPECT_GT(worst["violation"].get<double>(), 0);
  const std::string name = worst["constraint"];
  EXPECT_NE(name.find("' at t = "), std::string::npos) << name;
  EXPECT_CONTAINS(run.out, name);
  EXPECT_LE(summary["worst_violations"].size(), 10u);
}

TEST(ToolCli, DiagnosticsFlagPrintsTheViolationsAfterASuccessfulSolveToo) {
  const fs::path results = scratchFolder() / "results";
  const std::string setup = quoted(kSource + "/Setups/particle_A.xml");
  const ToolRun plain = runTool("--log-level warn --results-dir " + quoted(results.string()) + " " + setup);
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  EXPECT_EQ(plain.out.find("worst constraint violations"), std::string::npos) << plain.out;
  const ToolRun asked = runTool("--log-level warn --diagnostics --results-dir " + quoted(results.string()) + " " + setup);
  ASSERT_EQ(asked.exitCode, 0) << asked.err;
  EXPECT_CONTAINS(asked.out, "worst constraint violations (of ");
}

TEST(ToolCli, CheckDerivativesPassesOnAShippedSetup) {
  const ToolRun run = runTool("check-derivatives " + quoted(kSource + "/Setups/double_pendulum_swingup.xml"));
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  EXPECT_CONTAINS(run.out, "double_pendulum_swingup: derivative check at the initial guess passed: 106 gradient entries");
  EXPECT_CONTAINS(run.out, " 0 above the tolerance 1e-05");
  EXPECT_TRUE(run.errorLines().empty()) << run.err;
}

TEST(ToolCli, CheckDerivativesExitsFiveAboveItsToleranceNamingTheWorstEntry) {
  // No derivative matches differences to 1e-300: rounding alone fails it, which exercises the
  // failure path end to end (DiagnosticsTest names a deliberately wrong term).
  const ToolRun run =
      runTool("check-derivatives --tolerance 1e-300 --worst 3 " + quoted(kSource + "/Setups/particle_A.xml"));
  EXPECT_EQ(run.exitCode, 5) << run.out << run.err;
  EXPECT_CONTAINS(run.out, "FAILED");
  EXPECT_CONTAINS(run.out, "worst entries (relative error, analytic vs differenced, where):");
  const auto errors = run.errorLines();
  ASSERT_EQ(errors.size(), 1u) << run.err;
  EXPECT_EQ(errors[0].rfind("error: the derivative check failed: ", 0), 0u) << errors[0];
  EXPECT_CONTAINS(errors[0], "(worst: ");
}

TEST(ToolCli, CheckDerivativesAtASolutionFile) {
  const fs::path results = scratchFolder() / "results";
  const std::string setup = quoted(kSource + "/Setups/particle_A.xml");
  ASSERT_EQ(runTool("--log-level warn --results-dir " + quoted(results.string()) + " " + setup).exitCode, 0);
  const ToolRun run =
      runTool("check-derivatives " + setup + " --solution " + quoted((results / "solution.sto").string()));
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  EXPECT_CONTAINS(run.out, "derivative check at the solution " + (results / "solution.sto").string() + " passed");
  const ToolRun missing = runTool("check-derivatives " + setup + " --solution " + quoted((results / "nope.sto").string()));
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_CONTAINS(missing.err, "nope.sto' does not exist");
}

TEST(ToolCli, AnInputErrorExitsTwoWithOneLineAndNoResults) {
  const fs::path dir = scratchFolder();
  std::string setup = particleASetup();
  const std::string effort = "<Effort name=\"fuel\"/>";
  setup.replace(setup.find(effort), effort.size(), "<Efort name=\"fuel\"/>");
  std::ofstream(dir / "typo.xml") << setup;
  const ToolRun run = runTool(quoted((dir / "typo.xml").string()));
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_EQ(run.errorLines().size(), 1u) << run.err;
  EXPECT_CONTAINS(run.err, "typo.xml:");
  EXPECT_CONTAINS(run.err, "did you mean 'Effort'");
  EXPECT_FALSE(fs::exists(dir / "results"));
}

TEST(ToolCli, AnotherSetupOfTheSameNameDoesNotOverwriteTheResultsUnlessTold) {
  // Two copies of particle_A (the same name) in two folders, both writing to one results folder.
  const fs::path dir = scratchFolder("overwrite");
  const std::string setup = particleASetup();
  for (const char* copy : {"first", "second"}) {
    fs::create_directories(dir / copy);
    std::ofstream(dir / copy / "particle_A.xml") << setup;
  }
  const std::string results = " --results-dir " + quoted((dir / "results").string());
  ASSERT_EQ(runTool(quoted((dir / "first" / "particle_A.xml").string()) + results).exitCode, 0);
  // The same setup again replaces its own results.
  EXPECT_EQ(runTool(quoted((dir / "first" / "particle_A.xml").string()) + results).exitCode, 0);
  const std::string firstSummary = readText(dir / "results" / "summary.json");

  const ToolRun refused = runTool(quoted((dir / "second" / "particle_A.xml").string()) + results);
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_EQ(refused.errorLines().size(), 1u) << refused.err;
  EXPECT_CONTAINS(refused.err, "holds the results of another setup, " + (dir / "first" / "particle_A.xml").string());
  EXPECT_CONTAINS(refused.err, "--overwrite");
  EXPECT_EQ(readText(dir / "results" / "summary.json"), firstSummary);

  EXPECT_EQ(runTool(quoted((dir / "second" / "particle_A.xml").string()) + results + " --overwrite").exitCode, 0);
  EXPECT_CONTAINS(readText(dir / "results" / "summary.json"), (dir / "second" / "particle_A.xml").string());
  fs::remove_all(dir);
}

TEST(ToolCli, LibraryOptionLoadsAPlugin) {
  const ToolRun run = runTool("--library " + quoted(SPACETIME_EXAMPLE_PLUGIN_PATH) + " list-types");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_CONTAINS(run.out, "SquaredAcceleration");
  const ToolRun missing = runTool("--library /no/such/libplugin.so list-types");
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_CONTAINS(missing.err, "error: plugin library '/no/such/libplugin.so' does not exist");
  // One library per --library: the setup written after it is the setup, as the README shows.
  const fs::path dir = scratchFolder("library");
  std::ofstream(dir / "particle_A.xml") << particleASetup();
  const ToolRun solved = runTool("--library " + quoted(SPACETIME_EXAMPLE_PLUGIN_PATH) + " " +
                                 quoted((dir / "particle_A.xml").string()) + " --results-dir " +
                                 quoted((dir / "results").string()));
  EXPECT_EQ(solved.exitCode, 0) << solved.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace spacetime
