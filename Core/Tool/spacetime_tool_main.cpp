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

#include "Core/Common/AtomicFile.h"
#include "Core/Common/Error.h"
#include "Core/Common/InputLimits.h"
#include "Core/Common/Interruption.h"
#include "Core/Common/Text.h"
#include "Core/Component/Registry.h"
#include "Core/Component/XmlIO.h"
#include "Core/Model/OsimWriter.h"
#include "Core/Study/SpacetimeStudy.h"
#include "Core/Tool/CoreComponents.h"
#include "Core/Tool/SetupTemplate.h"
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

/// Becomes `python3 -m spacetime.MODULE ARGUMENTS...`, with the interpreter and the package the
/// Python bindings were built for (the definitions come from Bindings/python/CMakeLists.txt; the
/// installed package next to this tool wins over the build's). `what` names the command in errors.
int execPythonModule(const std::string& module, const std::vector<std::string>& arguments, const std::string& what) {
#ifdef SPACETIME_PYTHON_EXECUTABLE
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path installed = fs::read_symlink("/proc/self/exe", ec).parent_path().parent_path() / SPACETIME_PYTHON_INSTALL_PATH;
  const std::string package = fs::exists(installed / "spacetime" / "report.py") ? installed.string() : SPACETIME_PYTHON_BUILD_PATH;
  const char* previous = std::getenv("PYTHONPATH");
  setenv("PYTHONPATH", (package + (previous && *previous ? std::string(":") + previous : "")).c_str(), 1);
  const char* python = SPACETIME_PYTHON_EXECUTABLE;
  const std::string moduleName = "spacetime." + module;
  std::vector<char*> argv{const_cast<char*>(python), const_cast<char*>("-m"), const_cast<char*>(moduleName.c_str())};
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(python, argv.data());
  std::cerr << "error: cannot run " << python << ": " << std::strerror(errno) << "\n";
#else
  (void)module;
  (void)arguments;
  std::cerr << "error: " << what << " needs the Python bindings: configure with -DSPACETIME_PYTHON=ON (Debian: "
            << "pybind11-dev python3-dev python3-matplotlib)\n";
#endif
  return 2;
}

/// `spacetime-tool report RESULTS_DIR [--gait-reference FILE]`: `python3 -m spacetime.report` with the same.
int runReport(const std::string& resultsDir, const std::string& gaitReference) {
  std::vector<std::string> arguments{resultsDir};
  if (!gaitReference.empty()) arguments.insert(arguments.end(), {"--gait-reference", gaitReference});
  return execPythonModule("report", arguments, "report " + resultsDir);
}

/// What the command line asked for: the options of the main command and of each subcommand, and
/// the subcommands themselves (each true once parsed).
struct CommandLine {
  std::vector<std::string> libraries;
  std::vector<std::string> limits;
  std::string logLevel = "info";
  std::string resultsDir;
  std::string setup;
  bool diagnostics = false;
  CLI::App* listCommand = nullptr;
  std::string printType;
  CLI::App* printCommand = nullptr;
  std::string convertIn, convertOut;
  CLI::App* convertCommand = nullptr;
  std::string verifySetup, verifySolution;
  CLI::App* verifyCommand = nullptr;
  std::string checkSetup, checkSolution;
  spacetime::DerivativeCheckOptions checkOptions;
  CLI::App* checkCommand = nullptr;
  std::string reportDir, gaitReference;
  CLI::App* reportCommand = nullptr;
  std::string studyFile, studyScheduler;
  int studyWorkers = 0;
  bool studyResume = false, studyList = false;
  CLI::App* studyCommand = nullptr;
  bool overwrite = false;
  std::string newSetup, newModel;
  bool newForce = false;
  CLI::App* newCommand = nullptr;
};

/// The main command's options: the setup to run and what applies to every subcommand.
void addMainOptions(CLI::App& app, CommandLine& cl) {
  app.set_version_flag("--version", std::string("spacetime ") + SPACETIME_VERSION_STRING);
  // One library per --library, so that the setup after it is not read as a second library.
  app.add_option("--library", cl.libraries, "Plugin library to load (repeatable)")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  const spacetime::InputLimits defaults;
  app.add_option("--limit", cl.limits,
                 "Raise a size limit that refuses hostile input before allocating for it (repeatable): intervals=N "
                 "(a mesh; default " + std::to_string(defaults.intervals) + "), list-length=N (a list property's values; " +
                     std::to_string(defaults.listLength) + "), bodies=N (a model's; " + std::to_string(defaults.bodies) + ")")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--log-level", cl.logLevel, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  app.add_option("--results-dir", cl.resultsDir, "Write results here instead of the setup's results_directory");
  app.add_flag("--overwrite", cl.overwrite,
               "Replace results that another setup file (of the same name) wrote in the results folder");
  app.add_option("setup", cl.setup, "Setup file to run");
  app.add_flag("--diagnostics", cl.diagnostics,
               "After the solve, print the 10 worst constraint violations even when the solver succeeded "
               "(they are printed after every failed solve)");
}

/// The subcommands list-types, print-xml, convert, verify, check-derivatives, report and study.
void addSubcommands(CLI::App& app, CommandLine& cl) {
  cl.listCommand = app.add_subcommand("list-types", "List every registered component type with its properties");
  cl.printCommand = app.add_subcommand("print-xml", "Print a template element of TYPE with defaults and docs");
  cl.printCommand->add_option("type", cl.printType, "Component type (XML tag)")->required();
  cl.newCommand = app.add_subcommand("new", "Write a commented, runnable setup for a model: its coordinates, "
                                             "actuators and markers, a task from its default pose, a solver");
  cl.newCommand->add_option("setup", cl.newSetup, "Setup file to write (.xml)")->required();
  cl.newCommand->add_option("--model", cl.newModel, "The model (.osim or .urdf)")->required();
  cl.newCommand->add_flag("--force", cl.newForce, "Overwrite SETUP if it exists");
  cl.convertCommand = app.add_subcommand("convert", "Convert a model file (.urdf or .osim) to an OpenSim .osim file");
  cl.convertCommand->add_option("in", cl.convertIn, "Model file to read (.urdf, .osim)")->required();
  cl.convertCommand->add_option("out", cl.convertOut, "OpenSim model file to write (.osim; written atomically)")
      ->required();
  cl.verifyCommand = app.add_subcommand(
      "verify", "Check a solution already written by forward dynamics, without solving (exit 4 when it fails)");
  cl.verifyCommand->add_option("setup", cl.verifySetup, "Setup file (its model, time range and verifier)")->required();
  cl.verifyCommand->add_option("--solution", cl.verifySolution,
                               "Solution .sto to check (default: the setup's results_directory/solution.sto); "
                               "verification.sto and verification.json go next to it, or to --results-dir");
  cl.verifyCommand->fallthrough();  // --results-dir, --library after the subcommand too
  auto* check = cl.checkCommand = app.add_subcommand(
      "check-derivatives",
      "Compare the problem's objective gradient and constraint Jacobian with central differences of the whole "
      "problem at the initial guess (or a solution) and name the worst entries (exit 5 above the tolerance)");
  check->add_option("setup", cl.checkSetup, "Setup file (its problem is built, not solved)")->required();
  check->add_option("--solution", cl.checkSolution, "Check at this solution .sto instead of the initial guess");
  check->add_option("--tolerance", cl.checkOptions.tolerance,
                    "Largest relative error |analytic - differenced| / max(1, |differenced|) accepted "
                    "(default 1e-5)")
      ->check(CLI::PositiveNumber);
  check->add_option("--step", cl.checkOptions.relativeStep,
                    "Central-difference step relative to max(1, |x_j|) (default 1e-6)")
      ->check(CLI::PositiveNumber);
  check->add_option("--worst", cl.checkOptions.worstCount, "How many of the worst entries to list (default 10)")
      ->check(CLI::NonNegativeNumber);
  check->fallthrough();
  cl.reportCommand = app.add_subcommand(
      "report", "Write RESULTS_DIR/report.html: plots and an animation of a results folder (python3 -m spacetime.report)");
  cl.reportCommand->add_option("results_dir", cl.reportDir, "A results folder (solution.sto, summary.json, ...)")
      ->required();
  cl.reportCommand->add_option("--gait-reference", cl.gaitReference,
                               "A reference stride (as Tests/data/winter2009_walking_stride.csv) drawn beside a walk's "
                               "gait plots");
  auto* study = cl.studyCommand = app.add_subcommand(
      "study", "Run a study file (<SpacetimeStudy>): every variant as a task on Dask, each into its own results folder, "
               "then study.csv and study.html (python3 -m spacetime.study)");
  study->add_option("study_file", cl.studyFile, "The study file")->required();
  study->add_option("--scheduler", cl.studyScheduler,
                    "A running Dask scheduler's address (tcp://host:8786); default: a LocalCluster of processes here");
  study->add_option("--workers", cl.studyWorkers, "The LocalCluster's worker processes (default: one per core)")
      ->check(CLI::PositiveNumber);
  study->add_flag("--resume", cl.studyResume, "Skip the variants whose results are complete");
  study->add_flag("--list", cl.studyList, "Print the variants (after checking every one) and run none");
  study->fallthrough();  // --library, --log-level after the subcommand too
  app.require_subcommand(0, 1);
}

/// `spacetime-tool study STUDY`: reads the study and checks every variant here, so that bad input
/// fails with its file and line before a Dask cluster starts, then runs `python3 -m spacetime.study`.
int runStudy(const CLI::App& app, const CommandLine& cl, spacetime::Registry& registry) {
  const std::unique_ptr<spacetime::SpacetimeStudy> study = spacetime::readStudy(cl.studyFile, registry);
  if (cl.studyList) {
    const std::vector<spacetime::StudyVariant> variants = study->variants();
    std::cout << study->name() << ": " << variants.size() << " variants of " << study->setup_file.resolved()
              << ", into " << study->resolvedResultsDirectory() << "\n";
    for (const spacetime::StudyVariant& v : variants) {
      std::cout << "  " << v.name;
      for (const spacetime::StudyAssignment& a : v.assignments) std::cout << "  " << a.sweep->path.get() << " = " << a.text;
      if (v.start >= 0) std::cout << "  start " << v.start;
      if (v.previous >= 0) std::cout << "  from " << variants[static_cast<size_t>(v.previous)].name;
      std::cout << "\n";
    }
    return 0;
  }
  std::vector<std::string> arguments{cl.studyFile};
  // The variants' solver logs interleave: warnings only unless asked.
  if (app.count("--log-level") > 0) arguments.insert(arguments.end(), {"--log-level", cl.logLevel});
  if (!cl.studyScheduler.empty()) arguments.insert(arguments.end(), {"--scheduler", cl.studyScheduler});
  if (cl.studyWorkers > 0) arguments.insert(arguments.end(), {"--workers", std::to_string(cl.studyWorkers)});
  if (cl.studyResume) arguments.push_back("--resume");
  for (const std::string& library : cl.libraries) arguments.insert(arguments.end(), {"--library", library});
  std::cout.flush();
  return execPythonModule("study", arguments, "study " + cl.studyFile);
}

/// `spacetime-tool convert IN OUT`.
int runConvert(const CommandLine& cl) {
  const auto r = spacetime::convertToOsim(cl.convertIn, cl.convertOut);
  std::cout << "wrote " << cl.convertOut << ": model '" << r.modelName << "', " << r.numBodies << " bodies, "
            << r.numJoints << " joints, " << r.numCoordinates << " coordinates, " << r.numActuators << " actuators, "
            << r.numMarkers << " markers; read back with the same dynamics at " << r.statesCompared
            << " random states (worst relative difference " << r.worstRelativeDifference << ")\n";
  for (const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";
  return 0;
}

/// `spacetime-tool new SETUP --model M`: exit 2 for an unreadable model or an existing SETUP.
int runNew(const CommandLine& cl) {
  namespace fs = std::filesystem;
  const fs::path setup = fs::absolute(cl.newSetup);
  if (setup.extension() != ".xml") throw spacetime::Error("the setup to write, '" + cl.newSetup + "', is not a .xml file");
  if (fs::exists(setup) && !cl.newForce)
    throw spacetime::Error("'" + cl.newSetup + "' exists; give --force to overwrite it");
  const auto model = spacetime::Model::load(cl.newModel);
  const std::string modelFile = fs::absolute(cl.newModel).lexically_relative(setup.parent_path()).generic_string();
  fs::create_directories(setup.parent_path());
  spacetime::writeFileAtomically(setup.string(), spacetime::newSetupXml(*model, modelFile, setup.stem().string()));
  std::cout << "wrote " << cl.newSetup << " for model '" << model->name() << "' (" << model->numCoordinates()
            << " coordinates, " << model->markers().size() << " markers); run it with: spacetime-tool "
            << cl.newSetup << "\n";
  return 0;
}

/// `spacetime-tool verify SETUP [--solution F]`: exit 4 when the replay fails.
int runVerify(const CommandLine& cl, spacetime::Registry& registry) {
  auto tool = spacetime::readSetup(cl.verifySetup, registry);
  const auto report = tool->verifySolution(cl.verifySolution, cl.resultsDir);
  std::cout << tool->name() << ": verification " << spacetime::verificationSummaryLine(report) << "\n";
  if (!report.passed) {
    std::cerr << "error: verification failed: " << spacetime::verificationSummaryLine(report).substr(8) << "\n";
    return 4;
  }
  return 0;
}

/// `spacetime-tool check-derivatives SETUP [--solution F]`: exit 5 above the tolerance.
int runCheckDerivatives(const CommandLine& cl, spacetime::Registry& registry) {
  const auto& options = cl.checkOptions;
  auto tool = spacetime::readSetup(cl.checkSetup, registry);
  const auto report = tool->checkDerivatives(cl.checkSolution, options);
  std::cout << tool->name() << ": derivative check at the "
            << (cl.checkSolution.empty() ? "initial guess" : "solution " + cl.checkSolution) << " "
            << spacetime::formatDerivativeCheck(report, options.tolerance);
  if (!report.passed) {
    std::cerr << "error: the derivative check failed: " << report.entriesAboveTolerance
              << " entries differ from central differences by more than " << options.tolerance
              << (report.worst.empty() ? "" : " (worst: " + (report.worst.front().row < 0 ? std::string("objective gradient")
                                                                                        : report.worst.front().rowName) +
                                                  " / " + report.worst.front().variableName + ")")
              << "\n";
    return 5;
  }
  return 0;
}

/// The run's summary on standard output: status, objective and its breakdown, the replay, the
/// physics between the points, the worst violations when asked for or when the solve failed.
void printRunSummary(const spacetime::SpacetimeTool& tool, const spacetime::SpacetimeTool::Result& result, bool diagnostics) {
  std::cout << tool.name() << ": " << result.solver.status << ", objective " << spacetime::formatDouble(result.solver.objective)
            << ", " << result.solver.iterations << " iterations, " << result.solver.seconds << " s\n";
  // The coarse stages' work too, so that the run's iterations and seconds add up on screen.
  for (const auto& stage : result.continuation)
    std::cout << "mesh continuation: " << stage.meshSize << " intervals, " << stage.solver.status << ", "
              << stage.solver.iterations << " iterations, " << stage.solver.seconds << " s\n";
  if (const auto& rounds = result.refinement.rounds; !rounds.empty()) {
    int iterations = 0;
    double seconds = 0;
    for (const auto& r : rounds) {
      iterations += r.iterations;
      seconds += r.seconds;
    }
    std::cout << "mesh refinement: " << result.refinement.status << ", " << rounds.front().intervals << " -> "
              << rounds.back().intervals << " intervals in " << rounds.size() << " solves, " << iterations
              << " iterations, " << seconds << " s in all\n";
  }
  for (const std::string& note : result.solver.notes) std::cout << "  note: " << note << "\n";
  for (const auto& [component, value] : result.objectiveBreakdown)
    std::cout << "  " << component << ": " << spacetime::formatDouble(value) << "\n";
  if (result.verified)
    std::cout << "verification: " << spacetime::verificationSummaryLine(result.verification) << "\n";
  const auto& s = result.soundness;
  std::cout << "physics between points (" << s.samples << " samples): max unactuated residual "
            << spacetime::formatDouble(s.maxUnactuatedResidual) << " (" << 100 * s.maxUnactuatedResidual / s.residualScale
            << (s.residualScale == 1 ? "% of 1 N)" : "% of the weight M g)");
  if (s.hasContact)
    std::cout << ", min normal force " << spacetime::formatDouble(s.minNormalForce) << " N, max friction cone ratio "
              << spacetime::formatDouble(s.maxFrictionConeRatio) << ", max penetration "
              << spacetime::formatDouble(s.maxPenetration) << " m";
  std::cout << "\n";
  if (diagnostics || !result.solver.success) {
    std::cout << "worst constraint violations (of " << result.numConstraints << " rows):\n";
    std::cout << (result.worstViolations.empty() ? std::string("  none: every row is within its tolerance\n")
                                                 : spacetime::formatViolations(result.worstViolations));
  }
  if (!result.likelyCauses.empty()) {
    std::cout << "likely causes, physical first:\n";
    for (size_t k = 0; k < result.likelyCauses.size(); ++k)
      std::cout << "  " << k + 1 << ". " << result.likelyCauses[k] << "\n";
  }
  if (!result.whatToTry.empty()) {
    std::cout << "what to try:\n";
    for (const std::string& option : result.whatToTry) std::cout << "  - " << option << "\n";
  }
  std::cout << "results: " << result.resultsDirectory << "\n";
}

/// `spacetime-tool SETUP`: solve, verify, write; exit 1 when the solver failed, 4 when the replay
/// did, 6 when the results could not be written, 130 when Ctrl-C (or SIGTERM) interrupted it.
int runSetup(const CLI::App& app, const CommandLine& cl, spacetime::Registry& registry) {
  if (cl.setup.empty()) {
    std::cerr << app.help();
    std::cerr << "error: no setup file given\n";
    return 2;
  }
  auto tool = spacetime::readSetup(cl.setup, registry);
  const spacetime::InterruptionHandler interruption;
  const auto result = tool->run(cl.resultsDir, cl.overwrite);
  printRunSummary(*tool, result, cl.diagnostics);
  if (!result.writeError.empty()) {
    std::cerr << "error: the results could not be written: " << result.writeError
              << " (an earlier run's files there are as they were)\n";
    return 6;
  }
  if (result.interrupted()) {
    std::cerr << "interrupted during " << result.interruptedDuring << " at iteration " << result.interruptedAtIteration
              << ": results written to " << result.resultsDirectory << " with status Interrupted; check them with: "
              << "spacetime-tool verify " << cl.setup << "\n";
    return 130;
  }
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

int run(int argc, char** argv) {
  CLI::App app{"spacetime: predictive simulation of motion by spacetime trajectory optimization.\n"
               "Runs SETUP.xml and writes its results (solution.sto, summary.json, history.csv, verification.sto).\n"
               "Exit code: 0 success, 1 the solver did not succeed, 2 bad input, 4 the forward-dynamics\n"
               "verification failed, 5 check-derivatives found derivatives that disagree, 6 the results\n"
               "could not be written, 130 interrupted (Ctrl-C or SIGTERM: the solve stops at the end of its\n"
               "iteration and its results are written with status Interrupted; a second Ctrl-C quits at once)."};
  CommandLine cl;
  addMainOptions(app, cl);
  addSubcommands(app, cl);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message; --help and --version exit 0, and every other parse error is bad
    // input, exit 2 as documented (not CLI11's own codes, 106 and up).
    const int code = app.exit(e);
    return code == static_cast<int>(CLI::ExitCodes::Success) ? 0 : 2;
  }

  spdlog::set_default_logger(spdlog::stderr_color_mt("spacetime"));
  spdlog::set_pattern("[%l] %v");
  spdlog::set_level(spdlog::level::from_str(cl.logLevel));

  if (*cl.reportCommand) return runReport(cl.reportDir, cl.gaitReference);
  for (const std::string& limit : cl.limits) spacetime::setInputLimit(limit);
  spacetime::Registry& registry = spacetime::Registry::global();
  spacetime::registerCoreComponents(registry);
  registry.loadBuiltins();
  for (const auto& library : cl.libraries) registry.loadLibrary(library);

  if (*cl.listCommand) {
    listTypes(registry);
    return 0;
  }
  if (*cl.printCommand) {
    // SpacetimeTool's template names every required element, with the usual component for each.
    const std::unique_ptr<spacetime::Component> component =
        cl.printType == "SpacetimeTool" ? spacetime::spacetimeToolTemplate(registry) : registry.create(cl.printType);
    std::cout << spacetime::toXmlString(*component, true);
    return 0;
  }
  if (*cl.convertCommand) return runConvert(cl);
  if (*cl.newCommand) return runNew(cl);
  if (*cl.verifyCommand) return runVerify(cl, registry);
  if (*cl.checkCommand) return runCheckDerivatives(cl, registry);
  if (*cl.studyCommand) return runStudy(app, cl, registry);
  return runSetup(app, cl, registry);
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
