/// spacetime-benchmark: problem sizes, iterations and solve times per parameterization and mesh
/// size, printed as a table (one row per solve). Not a test: it asserts nothing, and its times
/// depend on the machine. Tests/Benchmarks/RESULTS.md holds a measured table.
///
///     build/bin/spacetime-benchmark                                  # the defaults below
///     build/bin/spacetime-benchmark --setup block_move --setup double_pendulum_swingup \
///         --parameterizations CubicBezier,HermiteSimpsonCollocation --meshes 25,50 --repeat 5
///
/// For every (setup, parameterization, mesh) it reads the setup from Setups/ (a fresh copy per
/// solve), replaces the setup's parameterization by a new one of that type (its other properties
/// at their defaults) with that mesh, and runs the setup with its own objectives, constraints
/// and solver. What "mesh" M means, per parameterization (M intervals of [t0, tf] in each case):
///
///   PiecewiseLinear            num_intervals = M         (M + 1 nodes)
///   CubicBezier                num_segments = M          (M cubic segments)
///   BSpline                    num_control_points = M + degree (M knot spans; degree 3)
///   TrapezoidalCollocation     num_intervals = M
///   HermiteSimpsonCollocation  num_intervals = M         (M intervals, 2 M + 1 points)
///
/// Columns: the setup's name, the parameterization, M, the NLP's variables and constraints, the
/// solver's iterations, status and final objective, the solve time in seconds (the solver's own
/// clock: Solver::solve, which includes every evaluation of the problem but not reading the
/// setup, loading the model or building the problem) and that time per iteration in ms. With
/// --repeat K each row is solved K times and the time is the median of the K solve times (the
/// mean of the two middle ones for even K); the other columns come from the first solve (a solve
/// is deterministic, so they are the same every time).
///
/// Results (solution.sto, ...) go to a temporary folder, removed at the end; nothing is written
/// into Setups/. Exit code: 0 when every solve reported Solve_Succeeded, 1 otherwise (including
/// Solved_To_Acceptable_Level and rows with status "error", whose message goes to stderr), 2 for
/// bad arguments.
#include <sched.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"
#include "Core/Component/Registry.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Plugins/Parameterizations/BSpline.h"
#include "Plugins/Parameterizations/CubicBezier.h"
#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"
#include "Plugins/Parameterizations/PiecewiseLinear.h"
#include "Plugins/Parameterizations/TrapezoidalCollocation.h"
#include "Plugins/Solvers/IpoptSolver.h"

namespace {

using namespace spacetime;

const std::vector<std::string> kAllParameterizations = {"PiecewiseLinear", "CubicBezier", "BSpline",
                                                        "TrapezoidalCollocation", "HermiteSimpsonCollocation"};

/// A new parameterization of that type whose mesh is M intervals (see the file's notes).
/// Throws Error for an unknown type or a mesh the type rejects.
std::unique_ptr<TrajectoryParameterization> makeParameterization(const std::string& type, int mesh) {
  std::unique_ptr<TrajectoryParameterization> result;
  if (type == "PiecewiseLinear") {
    auto p = std::make_unique<PiecewiseLinear>();
    p->num_intervals = mesh;
    result = std::move(p);
  } else if (type == "CubicBezier") {
    auto p = std::make_unique<CubicBezier>();
    p->num_segments = mesh;
    result = std::move(p);
  } else if (type == "BSpline") {
    auto p = std::make_unique<BSpline>();
    p->num_control_points = mesh + p->degree;  // M knot spans
    result = std::move(p);
  } else if (type == "TrapezoidalCollocation") {
    auto p = std::make_unique<TrapezoidalCollocation>();
    p->num_intervals = mesh;
    result = std::move(p);
  } else if (type == "HermiteSimpsonCollocation") {
    auto p = std::make_unique<HermiteSimpsonCollocation>();
    p->num_intervals = mesh;
    result = std::move(p);
  } else {
    throw Error("unknown parameterization '" + type + "'; expected one of " + joinNames(kAllParameterizations) +
                didYouMean(type, kAllParameterizations));
  }
  result->validate();
  return result;
}

/// A setup argument: an existing file as given, otherwise Setups/NAME.xml of the source tree.
std::string setupPath(const std::string& nameOrPath) {
  if (std::filesystem::is_regular_file(nameOrPath)) return nameOrPath;
  return std::string(SPACETIME_SOURCE_DIR) + "/Setups/" + nameOrPath + ".xml";
}

/// CPUs this process may run on (what `nproc` prints).
int processorCount() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) != 0) return static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
  return CPU_COUNT(&set);
}

/// The first "model name" line of /proc/cpuinfo, or "unknown CPU".
std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos)
      return trim(line.substr(line.find(':') + 1));
  return "unknown CPU";
}

std::string today() {
  const std::time_t now = std::time(nullptr);
  char text[64];
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M %Z", std::localtime(&now));
  return text;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// One row of the table.
struct Row {
  std::string problem, parameterization, hessian;
  int mesh = 0;
  int variables = 0, constraints = 0, iterations = 0;
  std::string status;
  double objective = 0;
  double seconds = 0;  ///< median solve time
};

// Column layout, shared by the header and the rows.
const char* const kHeaderFormat = "%-24s %-26s %5s %-14s %9s %11s %10s %-26s %16s %9s %8s\n";
const char* const kRowFormat = "%-24s %-26s %5d %-14s %9d %11d %10d %-26s %16.9g %9.3f %8.2f\n";

void printRow(const Row& r) {
  if (r.status == "error") {  // nothing was measured
    std::printf(kHeaderFormat, r.problem.c_str(), r.parameterization.c_str(), std::to_string(r.mesh).c_str(),
                r.hessian.c_str(), "-", "-", "-", "error", "-", "-", "-");
    std::fflush(stdout);
    return;
  }
  const double msPerIteration = r.iterations > 0 ? 1000 * r.seconds / r.iterations : 0;
  std::printf(kRowFormat, r.problem.c_str(), r.parameterization.c_str(), r.mesh, r.hessian.c_str(), r.variables,
              r.constraints,
              r.iterations, r.status.c_str(), r.objective, r.seconds, msPerIteration);
  std::fflush(stdout);
}

/// Solves one (setup, parameterization, mesh) `repeat` times. A setup that cannot be read or
/// solved (an InputError, say) is a row with status "error" and the message on stderr.
Row benchmark(Registry& registry, const std::string& setup, const std::string& type, int mesh,
              const std::string& hessian, int repeat, int threads, const std::string& resultsDir) {
  Row row;
  row.hessian = hessian.empty() ? "(setup's)" : hessian;
  row.problem = setup;
  row.parameterization = type;
  row.mesh = mesh;
  std::vector<double> seconds;
  try {
    for (int k = 0; k < repeat; ++k) {
      auto tool = readSetup(setupPath(setup), registry);
      if (type != "setup") tool->parameterization.set(makeParameterization(type, mesh));
      if (!hessian.empty()) {
        auto* ipopt = dynamic_cast<IpoptSolver*>(&tool->solver.get());
        if (!ipopt) throw Error("--hessians needs the setup's solver to be an IpoptSolver");
        ipopt->hessian_approximation = hessian;
      }
      if (threads >= 0) tool->num_threads = threads;
      const SpacetimeTool::Result result = tool->run(resultsDir);
      seconds.push_back(result.solver.seconds);
      if (k == 0) {
        row.problem = tool->name();
        row.variables = result.numVariables;
        row.constraints = result.numConstraints;
        row.iterations = result.solver.iterations;
        row.status = result.solver.status;
        row.objective = result.solver.objective;
      }
    }
    row.seconds = median(seconds);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s, %s, mesh %d: %s\n", setup.c_str(), type.c_str(), mesh, e.what());
    row.status = "error";
  }
  return row;
}

int run(int argc, char** argv) {
  CLI::App app{"spacetime-benchmark: solves setups per parameterization and mesh size and prints a table of "
               "sizes, iterations, objectives and solve times."};
  std::vector<std::string> setups;
  std::vector<std::string> parameterizations = kAllParameterizations;
  std::vector<int> meshes = {25, 50, 100, 200};
  int repeat = 3;
  int threads = -1;
  std::vector<std::string> hessians;
  app.add_option("--setup", setups,
                 "Setup to run, by name in Setups/ (without .xml) or as a path (repeatable; default "
                 "double_pendulum_swingup)");
  app.add_option("--parameterizations", parameterizations, "Comma-separated parameterization types, or setup (keep the setup's own; mesh is then ignored); default all five")
      ->delimiter(',')
      ->check([](const std::string& type) {
        if (type == "setup") return std::string();
        for (const auto& known : kAllParameterizations)
          if (type == known) return std::string();
        return "unknown parameterization '" + type + "' (expected one of the five, or 'setup')";
      });
  app.add_option("--meshes", meshes, "Comma-separated mesh sizes: intervals of [t0, tf] (default 25,50,100,200)")
      ->delimiter(',')
      ->check(CLI::Range(1, 1000000));
  app.add_option("--repeat", repeat, "Solves per row; the row reports the median solve time (default 3)")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--hessians", hessians,
                 "Comma-separated IpoptSolver hessian_approximation values to compare (default: the setup's own)")
      ->delimiter(',')
      ->check(CLI::IsMember({"exact", "gauss-newton", "limited-memory"}));
  app.add_option("--threads", threads, "num_threads for every setup (0: one per core; default: the setup's own)")
      ->check(CLI::Range(0, 1024));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help: 0; bad arguments: the message and 2
  }
  if (setups.empty()) setups = {"double_pendulum_swingup"};

  // The table is the output: the solver's per-iteration progress lines would bury it.
  spdlog::set_level(spdlog::level::warn);
  Registry registry;
  registerCoreComponents(registry);
  registry.loadBuiltins();

  const auto resultsDir =
      std::filesystem::temp_directory_path() / ("spacetime-benchmark-" + std::to_string(::getpid()));

  std::printf("# spacetime-benchmark, %s, %s, nproc %d, threads %s, median of %d solve%s\n", today().c_str(),
              cpuModel().c_str(), processorCount(),
              threads >= 0 ? std::to_string(threads).c_str() : "as in each setup", repeat, repeat == 1 ? "" : "s");
  if (hessians.empty()) hessians = {""};
  std::printf(kHeaderFormat, "problem", "parameterization", "mesh", "hessian", "variables", "constraints", "iterations",
              "status", "objective", "solve s", "ms/iter");
  bool allSucceeded = true;
  for (const std::string& setup : setups)
    for (const std::string& type : parameterizations)
      for (int mesh : meshes)
        for (const std::string& hessian : hessians) {
          const Row row = benchmark(registry, setup, type, mesh, hessian, repeat, threads, resultsDir.string());
          printRow(row);
          allSucceeded = allSucceeded && row.status == "Solve_Succeeded";
        }
  std::filesystem::remove_all(resultsDir);
  return allSucceeded ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spacetime-benchmark: %s\n", e.what());
    return 2;
  }
}
