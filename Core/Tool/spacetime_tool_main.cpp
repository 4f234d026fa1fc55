/// spacetime-tool: runs setup files, lists component types, prints XML templates.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"
#include "Core/Component/Registry.h"
#include "Core/Component/XmlIO.h"
#include "Core/Model/OsimWriter.h"
#include "Core/Tool/CoreComponents.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Core/Version.h"

namespace {

void listTypes(const spacetime::Registry& registry) {
  for (const std::string& kind : registry.kinds()) {
    std::cout << kind << ":\n";
    for (const std::string& tag : registry.typeNames(kind)) {
      const auto* entry = registry.find(tag);
      std::cout << "  " << tag << " - " << entry->doc << "\n";
      for (const auto* p : entry->prototype->properties())
        std::cout << "      " << p->name() << " (" << p->typeDescription() << (p->required() ? ", required" : "")
                  << "): " << p->doc() << "\n";
    }
  }
}

/// `spacetime-tool report RESULTS_DIR`: becomes `python3 -m spacetime.report RESULTS_DIR`, with the
/// interpreter and the package the Python bindings were built for (the definitions come from
/// Bindings/python/CMakeLists.txt; the installed package next to this tool wins over the build's).
int runReport(const std::string& resultsDir) {
#ifdef SPACETIME_PYTHON_EXECUTABLE
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path installed = fs::read_symlink("/proc/self/exe", ec).parent_path().parent_path() / SPACETIME_PYTHON_INSTALL_PATH;
  const std::string package = fs::exists(installed / "spacetime" / "report.py") ? installed.string() : SPACETIME_PYTHON_BUILD_PATH;
  const char* previous = std::getenv("PYTHONPATH");
  setenv("PYTHONPATH", (package + (previous && *previous ? std::string(":") + previous : "")).c_str(), 1);
  const char* python = SPACETIME_PYTHON_EXECUTABLE;
  execl(python, python, "-m", "spacetime.report", resultsDir.c_str(), static_cast<char*>(nullptr));
  std::cerr << "error: cannot run " << python << ": " << std::strerror(errno) << "\n";
#else
  std::cerr << "error: report needs the Python bindings (" << resultsDir
            << "): configure with -DSPACETIME_PYTHON=ON (Debian: pybind11-dev python3-dev python3-matplotlib)\n";
#endif
  return 2;
}

int run(int argc, char** argv) {
  CLI::App app{"spacetime: predictive simulation of motion by spacetime trajectory optimization.\n"
               "Runs SETUP.xml and writes its results (solution.sto, summary.json, history.csv, verification.sto).\n"
               "Exit code: 0 success, 1 the solver did not succeed, 2 bad input, 4 the forward-dynamics\n"
               "verification failed, 5 check-derivatives found derivatives that disagree."};
  app.set_version_flag("--version", std::string("spacetime ") + SPACETIME_VERSION_STRING);
  std::vector<std::string> libraries;
  std::string logLevel = "info";
  std::string resultsDir;
  std::string setup;
  app.add_option("--library", libraries, "Plugin library to load (repeatable)");
  app.add_option("--log-level", logLevel, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  app.add_option("--results-dir", resultsDir, "Write results here instead of the setup's results_directory");
  app.add_option("setup", setup, "Setup file to run");
  bool diagnostics = false;
  app.add_flag("--diagnostics", diagnostics,
               "After the solve, print the 10 worst constraint violations even when the solver succeeded "
               "(they are printed after every failed solve)");
  auto* listCommand = app.add_subcommand("list-types", "List every registered component type with its properties");
  std::string printType;
  auto* printCommand = app.add_subcommand("print-xml", "Print a template element of TYPE with defaults and docs");
  printCommand->add_option("type", printType, "Component type (XML tag)")->required();
  std::string convertIn, convertOut;
  auto* convertCommand = app.add_subcommand("convert", "Convert a model file (.urdf or .osim) to an OpenSim .osim file");
  convertCommand->add_option("in", convertIn, "Model file to read (.urdf, .osim)")->required();
  convertCommand->add_option("out", convertOut, "OpenSim model file to write (.osim; written atomically)")->required();
  std::string verifySetup, verifySolution;
  auto* verifyCommand = app.add_subcommand(
      "verify", "Check a solution already written by forward dynamics, without solving (exit 4 when it fails)");
  verifyCommand->add_option("setup", verifySetup, "Setup file (its model, time range and verifier)")->required();
  verifyCommand->add_option("--solution", verifySolution,
                            "Solution .sto to check (default: the setup's results_directory/solution.sto); "
                            "verification.sto and verification.json go next to it, or to --results-dir");
  verifyCommand->fallthrough();  // --results-dir, --library after the subcommand too
  std::string checkSetup, checkSolution;
  spacetime::DerivativeCheckOptions checkOptions;
  auto* checkCommand = app.add_subcommand(
      "check-derivatives",
      "Compare the problem's objective gradient and constraint Jacobian with central differences of the whole "
      "problem at the initial guess (or a solution) and name the worst entries (exit 5 above the tolerance)");
  checkCommand->add_option("setup", checkSetup, "Setup file (its problem is built, not solved)")->required();
  checkCommand->add_option("--solution", checkSolution, "Check at this solution .sto instead of the initial guess");
  checkCommand->add_option("--tolerance", checkOptions.tolerance,
                           "Largest relative error |analytic - differenced| / max(1, |differenced|) accepted "
                           "(default 1e-5)")
      ->check(CLI::PositiveNumber);
  checkCommand->add_option("--step", checkOptions.relativeStep,
                           "Central-difference step relative to max(1, |x_j|) (default 1e-6)")
      ->check(CLI::PositiveNumber);
  checkCommand->add_option("--worst", checkOptions.worstCount, "How many of the worst entries to list (default 10)")
      ->check(CLI::NonNegativeNumber);
  checkCommand->fallthrough();
  std::string reportDir;
  auto* reportCommand = app.add_subcommand(
      "report", "Write RESULTS_DIR/report.html: plots and an animation of a results folder (python3 -m spacetime.report)");
  reportCommand->add_option("results_dir", reportDir, "A results folder (solution.sto, summary.json, ...)")->required();
  app.require_subcommand(0, 1);
  CLI11_PARSE(app, argc, argv);

  spdlog::set_default_logger(spdlog::stderr_color_mt("spacetime"));
  spdlog::set_pattern("[%l] %v");
  spdlog::set_level(spdlog::level::from_str(logLevel));

  if (*reportCommand) return runReport(reportDir);
  spacetime::Registry& registry = spacetime::Registry::global();
  spacetime::registerCoreComponents(registry);
  registry.loadBuiltins();
  for (const auto& library : libraries) registry.loadLibrary(library);

  if (*listCommand) {
    listTypes(registry);
    return 0;
  }
  if (*printCommand) {
    const auto component = registry.create(printType);
    std::cout << spacetime::toXmlString(*component, true);
    return 0;
  }
  if (*convertCommand) {
    const auto r = spacetime::convertToOsim(convertIn, convertOut);
    std::cout << "wrote " << convertOut << ": model '" << r.modelName << "', " << r.numBodies << " bodies, " << r.numJoints
              << " joints, " << r.numCoordinates << " coordinates, " << r.numActuators << " actuators, " << r.numMarkers
              << " markers; read back with the same dynamics at " << r.statesCompared
              << " random states (worst relative difference " << r.worstRelativeDifference << ")\n";
    for (const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";
    return 0;
  }
  if (*verifyCommand) {
    auto tool = spacetime::readSetup(verifySetup, registry);
    const auto report = tool->verifySolution(verifySolution, resultsDir);
    std::cout << tool->name() << ": verification " << spacetime::verificationSummaryLine(report) << "\n";
    if (!report.passed) {
      std::cerr << "error: verification failed: " << spacetime::verificationSummaryLine(report).substr(8) << "\n";
      return 4;
    }
    return 0;
  }
  if (*checkCommand) {
    auto tool = spacetime::readSetup(checkSetup, registry);
    const auto report = tool->checkDerivatives(checkSolution, checkOptions);
    std::cout << tool->name() << ": derivative check at the "
              << (checkSolution.empty() ? "initial guess" : "solution " + checkSolution) << " "
              << spacetime::formatDerivativeCheck(report, checkOptions.tolerance);
    if (!report.passed) {
      std::cerr << "error: the derivative check failed: " << report.entriesAboveTolerance
                << " entries differ from central differences by more than " << checkOptions.tolerance
                << (report.worst.empty() ? "" : " (worst: " + (report.worst.front().row < 0 ? std::string("objective gradient")
                                                                                          : report.worst.front().rowName) +
                                                    " / " + report.worst.front().variableName + ")")
                << "\n";
      return 5;
    }
    return 0;
  }
  if (setup.empty()) {
    std::cerr << app.help();
    std::cerr << "error: no setup file given\n";
    return 2;
  }
  auto tool = spacetime::readSetup(setup, registry);
  const auto result = tool->run(resultsDir);
  std::cout << tool->name() << ": " << result.solver.status << ", objective " << spacetime::formatDouble(result.solver.objective)
            << ", " << result.solver.iterations << " iterations, " << result.solver.seconds << " s\n";
  for (const auto& [component, value] : result.objectiveBreakdown)
    std::cout << "  " << component << ": " << spacetime::formatDouble(value) << "\n";
  if (result.verified)
    std::cout << "verification: " << spacetime::verificationSummaryLine(result.verification) << "\n";
  {
    const auto& s = result.soundness;
    std::cout << "physics between points (" << s.samples << " samples): max unactuated residual "
              << spacetime::formatDouble(s.maxUnactuatedResidual);
    if (s.hasContact)
      std::cout << ", min normal force " << spacetime::formatDouble(s.minNormalForce) << " N, max friction cone ratio "
                << spacetime::formatDouble(s.maxFrictionConeRatio) << ", max penetration "
                << spacetime::formatDouble(s.maxPenetration) << " m";
    std::cout << "\n";
  }
  if (diagnostics || !result.solver.success) {
    std::cout << "worst constraint violations (of " << result.numConstraints << " rows):\n";
    std::cout << (result.worstViolations.empty() ? std::string("  none: every row is within its bounds\n")
                                                 : spacetime::formatViolations(result.worstViolations));
  }
  std::cout << "results: " << result.resultsDirectory << "\n";
  if (!result.solver.success) {
    std::cerr << "error: the solver did not succeed (" << result.solver.status << "); results written to "
              << result.resultsDirectory << "\n";
    return 1;
  }
  if (result.verified && !result.verification.passed) {
    // "failed: ..." without its first word.
    std::cerr << "error: verification failed: " << spacetime::verificationSummaryLine(result.verification).substr(8)
              << " (see verification.sto in " << result.resultsDirectory << ")\n";
    return 4;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const spacetime::Error& e) {
    // Input errors read "FILE:LINE: error: ..."; other errors say "error:" too.
    const std::string message = e.what();
    std::cerr << (message.find("error: ") == std::string::npos ? "error: " : "") << message << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  }
}
