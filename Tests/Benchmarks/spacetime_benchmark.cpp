/// spacetime-benchmark: problem sizes, iterations, solve times and where the time goes, per
/// problem, mesh and solver, printed as a table (one row per solve). Not a test: it asserts
/// nothing, and its times depend on the machine. Tests/Benchmarks/RESULTS.md holds measured tables.
///
///     build/bin/spacetime-benchmark                       # the scaling suite (below)
///     build/bin/spacetime-benchmark --setup block_move --setup double_pendulum_swingup \
///         --parameterizations CubicBezier,HermiteSimpsonCollocation --meshes 25,50 --repeat 5
///
/// The scaling suite (no --setup): the double pendulum swing-up as Setups/double_pendulum_swingup.xml
/// states it (its own parameterization, objectives, constraints and Ipopt options) with the mesh
/// changed to each of --meshes (default 25 to 800 intervals), then planar chains of 2 to 12 links
/// (--links) that this program generates (chainModel: uniform 0.5 m, 1 kg rods on pin joints, each
/// driven) swung from hanging to horizontal at rest in 1 s, on each of --chain-parameterizations
/// (default: the pendulum setup's B-spline, and Hermite-Simpson) at --chain-mesh intervals. Each with --solvers (default: the setup's Ipopt and the penalty
/// solver, the latter only up to --penalty-max-mesh intervals and --penalty-max-links links: beyond
/// them it runs for minutes). After the table: the fitted exponent b of time per iteration ~ mesh^b
/// (least squares in log-log over the pendulum rows) and ~ links^b over the chain rows, per solver.
///
/// --actuator-force-variables true or false states every setup with or without the actuated
/// coordinates' forces as variables (SpacetimeTool::actuator_force_variables; default: each
/// setup's own).
///
/// With --setup: per (setup, parameterization, mesh, hessian) as before: the setup's
/// parameterization replaced by a new one of that type (its other properties at their defaults)
/// with that mesh, or kept (`setup`) with only its mesh changed. What "mesh" M means (M intervals
/// of [t0, tf] in each case):
///
///   PiecewiseLinear            num_intervals = M         (M + 1 nodes)
///   CubicBezier                num_segments = M          (M cubic segments)
///   BSpline                    num_control_points = M + degree (M knot spans)
///   TrapezoidalCollocation     num_intervals = M
///   HermiteSimpsonCollocation  num_intervals = M         (M intervals, 2 M + 1 points)
///
/// Columns: the problem, the parameterization, M, the solver (and Hessian), the NLP's variables and
/// constraints, iterations (Ipopt's on the row's mesh; for the penalty solver the total L-BFGS
/// iterations), the coarse meshes solved first ("stages": the tool's coarse-to-fine default or the
/// setup's mesh_continuation, "-" for none) and their iterations ("stage it"), status,
/// final objective, total solve seconds (the stages' and the row's solves, on the solver's own clock: Solver::solve, which includes every
/// evaluation of the problem but not reading the setup, loading the model or building the problem),
/// the largest constraint violation at the end ("max viol"), ms per iteration (all iterations, the stages' too; the fitted exponents use the row's mesh alone), and the share of the solve spent evaluating the problem ("eval %": objective,
/// gradient, constraints, Jacobian and Hessian, i.e. inverse dynamics, terms and chain rule,
/// measured by wrapping the NonlinearProgram the solver sees); the rest is the solver itself
/// (Ipopt's iterations and MUMPS, or L-BFGS's two-loop recursion and line search). With --repeat K
/// each row is solved K times (penalty-solver rows --penalty-repeat times, default once: they run
/// for seconds to minutes, capped by --penalty-max-iterations) and the times are the median (of the solve time; the share is from
/// the same solve); the other columns come from the first solve (a solve is deterministic).
///
/// The forward-dynamics verification after each solve is switched off (it is not what is measured),
/// except with --perturb-guess.
///
/// --perturb-guess EPS measures robustness instead of one path: solve k (of --repeat) starts from
/// the problem's initial guess with every entry x_i moved by EPS max(1, |x_i|) u, u uniform in
/// [-1/2, 1/2] from a generator seeded with k + 1, and is replayed by the setup's own verifier.
/// Under the row, one line per solve (the guess's largest move, status, iterations, objective, time,
/// replay), then how many succeeded and replayed and the range and median of iterations and of
/// seconds (the spread's median is the fairer speed figure than one path's). Why: a change in the
/// last bits of any arithmetic (another CPU's libm, a reordered sum) moves Ipopt's path as much as
/// such a perturbation does, and the Luxo setups' iterations and optima vary that much (RESULTS.md).
/// Results go to a temporary folder, removed at the end; nothing is written into Setups/. Exit
/// code: 0 when every solve succeeded, 1 otherwise (including rows with status "error", whose
/// message goes to stderr), 2 for bad arguments.
#include <sched.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"
#include "Core/Component/Registry.h"
#include "Core/Component/XmlIO.h"
#include "Core/Tool/CoreComponents.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Plugins/Parameterizations/BSpline.h"
#include "Plugins/Parameterizations/CubicBezier.h"
#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"
#include "Plugins/Parameterizations/PiecewiseLinear.h"
#include "Plugins/Parameterizations/TrapezoidalCollocation.h"
#include "Plugins/Solvers/IpoptSolver.h"
#include "Plugins/Solvers/LbfgsPenaltySolver.h"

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

/// Sets the mesh of a setup's own parameterization to M intervals, keeping its other properties
/// (a B-spline's degree and points per span). Throws Error for a type without a mesh property.
void setMesh(TrajectoryParameterization& p, int mesh) {
  auto intProperty = [&](const char* name) { return dynamic_cast<Property<int>*>(p.findProperty(name)); };
  if (auto* controlPoints = intProperty("num_control_points"); controlPoints && intProperty("degree"))
    controlPoints->set(mesh + intProperty("degree")->get());
  else if (auto* intervals = intProperty("num_intervals"))
    intervals->set(mesh);
  else if (auto* segments = intProperty("num_segments"))
    segments->set(mesh);
  else
    throw Error(p.typeName() + " has no mesh property (num_intervals, num_segments, num_control_points)");
  p.validate();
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

// ---- Where the time goes ------------------------------------------------------------------------

/// The program a solver sees, forwarding every call and adding up the time spent evaluating it.
class TimedProgram : public NonlinearProgram {
 public:
  /// `perturbation` > 0: the initial guess moved as --perturb-guess says, with generator `seed`.
  TimedProgram(NonlinearProgram& inner, double perturbation, unsigned seed)
      : inner_(inner), perturbation_(perturbation), seed_(seed) {}
  double seconds = 0;

  int numVariables() const override { return inner_.numVariables(); }
  int numConstraints() const override { return inner_.numConstraints(); }
  void variableBounds(Eigen::VectorXd& l, Eigen::VectorXd& u) const override { inner_.variableBounds(l, u); }
  void constraintBounds(Eigen::VectorXd& l, Eigen::VectorXd& u) const override { inner_.constraintBounds(l, u); }
  Eigen::VectorXd initialGuess() const override {
    Eigen::VectorXd x = inner_.initialGuess();
    if (perturbation_ > 0) {
      std::mt19937 generator(seed_);
      std::uniform_real_distribution<double> u(-0.5, 0.5);
      for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += perturbation_ * std::max(1.0, std::abs(x[i])) * u(generator);
    }
    return x;
  }
  double objective(const Eigen::VectorXd& x) override {
    return timed([&] { return inner_.objective(x); });
  }
  void objectiveGradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    timed([&] { inner_.objectiveGradient(x, g); });
  }
  void constraints(const Eigen::VectorXd& x, Eigen::VectorXd& c) override {
    timed([&] { inner_.constraints(x, c); });
  }
  void jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const override {
    inner_.jacobianStructure(rows, cols);
  }
  void jacobianValues(const Eigen::VectorXd& x, Eigen::VectorXd& v) override {
    timed([&] { inner_.jacobianValues(x, v); });
  }
  void setHessianKind(HessianKind kind) override { inner_.setHessianKind(kind); }
  WorkerPool* threads() override { return inner_.threads(); }
  bool hasHessian() const override { return inner_.hasHessian(); }
  void hessianStructure(std::vector<int>& rows, std::vector<int>& cols) const override {
    inner_.hessianStructure(rows, cols);
  }
  void hessianValues(const Eigen::VectorXd& x, double factor, const Eigen::VectorXd& multipliers,
                     Eigen::VectorXd& values) override {
    timed([&] { inner_.hessianValues(x, factor, multipliers, values); });
  }
  ConstraintRowInfo describeConstraint(int row, const Eigen::VectorXd& x) const override {
    return inner_.describeConstraint(row, x);
  }
  std::string variableName(int i) const override { return inner_.variableName(i); }

 private:
  template <class F>
  std::invoke_result_t<F> timed(F&& f) {
    const auto start = std::chrono::steady_clock::now();
    struct Add {
      double& total;
      std::chrono::steady_clock::time_point start;
      ~Add() { total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
    } add{seconds, start};
    return f();
  }
  NonlinearProgram& inner_;
  double perturbation_ = 0;
  unsigned seed_ = 0;
};

/// A solver that hands its inner solver a TimedProgram, and keeps the evaluation time.
class TimingSolver : public Solver {
 public:
  TimingSolver(std::unique_ptr<Solver> inner, double perturbation, unsigned seed)
      : inner_(std::move(inner)), perturbation_(perturbation), seed_(seed) {
    setName(inner_->name());
  }
  std::string typeName() const override { return inner_->typeName(); }
  SolverResult solve(NonlinearProgram& program) override {
    TimedProgram timed(program, perturbation_, seed_);
    SolverResult r = inner_->solve(timed);
    evaluationSeconds = timed.seconds;
    largestGuessMove = (timed.initialGuess() - program.initialGuess()).cwiseAbs().maxCoeff();
    return r;
  }
  double evaluationSeconds = 0;
  double largestGuessMove = 0;  ///< the largest |change| the perturbation made to the guess

 private:
  std::unique_ptr<Solver> inner_;
  double perturbation_ = 0;
  unsigned seed_ = 0;
};

// ---- Problems -----------------------------------------------------------------------------------

/// A planar chain of `links` uniform rods (0.5 m, 1 kg, inertia m L^2 / 12 about the mass center)
/// on pin joints about z, each driven by a CoordinateActuator; hanging along -y by default.
std::string chainModel(int links) {
  std::ostringstream bodies, joints, actuators;
  bodies.precision(17);  // the inertia to the last bit, as a setup written by hand would give it
  const double length = 0.5, mass = 1, inertia = mass * length * length / 12;
  for (int i = 1; i <= links; ++i) {
    const std::string body = "link" + std::to_string(i);
    const std::string parent = i == 1 ? "/ground" : "/bodyset/link" + std::to_string(i - 1);
    bodies << "<Body name=\"" << body << "\"><mass>" << mass << "</mass><mass_center>" << -length / 2
           << " 0 0</mass_center><inertia>0 " << inertia << ' ' << inertia << " 0 0 0</inertia></Body>\n";
    joints << "<PinJoint name=\"joint" << i << "\"><socket_parent_frame>parent_offset</socket_parent_frame>"
           << "<socket_child_frame>child_offset</socket_child_frame><coordinates><Coordinate name=\"q" << i
           << "\"><default_value>" << (i == 1 ? "-1.5707963267948966" : "0")
           << "</default_value><range>-6.2831853071795862 6.2831853071795862</range></Coordinate></coordinates>"
           << "<frames><PhysicalOffsetFrame name=\"parent_offset\"><socket_parent>" << parent
           << "</socket_parent><translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>"
           << "<PhysicalOffsetFrame name=\"child_offset\"><socket_parent>/bodyset/" << body
           << "</socket_parent><translation>" << -length
           << " 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame></frames></PinJoint>\n";
    actuators << "<CoordinateActuator name=\"tau" << i << "\"><coordinate>q" << i
              << "</coordinate><optimal_force>1</optimal_force></CoordinateActuator>\n";
  }
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<OpenSimDocument Version=\"40000\"><Model name=\"chain" +
         std::to_string(links) + "\"><gravity>0 -9.81 0</gravity><Ground name=\"ground\"/>\n" +
         "<BodySet name=\"bodyset\"><objects>\n" + bodies.str() + "</objects></BodySet>\n" +
         "<JointSet name=\"jointset\"><objects>\n" + joints.str() + "</objects></JointSet>\n" +
         "<ForceSet name=\"forceset\"><objects>\n" + actuators.str() + "</objects></ForceSet>\n" +
         "</Model></OpenSimDocument>\n";
}

/// The chain's setup: from hanging (q1 = -pi/2, the rest 0) to horizontal (all 0), at rest at both
/// ends, in 1 s, least effort, on `parameterizationXml` (the pendulum setup's, written out).
std::string chainSetup(int links, const std::string& modelFile, const std::string& parameterizationXml) {
  std::string coordinates, start, end, zeros;
  for (int i = 1; i <= links; ++i) {
    coordinates += (i > 1 ? " q" : "q") + std::to_string(i);
    start += i == 1 ? "-1.5707963267948966" : " 0";
    end += i == 1 ? "0" : " 0";
    zeros += i == 1 ? "0" : " 0";
  }
  return "<SpacetimeTool name=\"chain_" + std::to_string(links) + "_links\">\n<model_file>" + modelFile +
         "</model_file>\n<time_range>0 1</time_range>\n<parameterization>" + parameterizationXml +
         "</parameterization>\n<objectives><Effort name=\"effort\"/></objectives>\n<constraints>\n"
         "<PoseAtTime name=\"hanging_at_rest\"><time>start</time><coordinates>" + coordinates +
         "</coordinates><values>" + start + "</values><speeds>" + zeros + "</speeds></PoseAtTime>\n"
         "<PoseAtTime name=\"horizontal_at_rest\"><time>end</time><coordinates>" + coordinates +
         "</coordinates><values>" + end + "</values><speeds>" + zeros + "</speeds></PoseAtTime>\n"
         "</constraints>\n<solver><IpoptSolver name=\"ipopt\"><hessian_approximation>exact</hessian_approximation>"
         "</IpoptSolver></solver>\n</SpacetimeTool>\n";
}

/// An element's XML without the declaration, to paste into another file.
std::string elementXml(const Component& c) {
  std::string xml = toXmlString(c);
  if (xml.rfind("<?xml", 0) == 0) xml = xml.substr(xml.find("?>") + 2);
  return xml;
}

// ---- Solvers ------------------------------------------------------------------------------------

/// What --solvers names: "ipopt" (the setup's IpoptSolver as it is), "ipopt:HESSIAN" (with that
/// hessian_approximation), either with "/LINEAR" (with that linear_solver: mumps or ldlt), and
/// "penalty" (LbfgsPenaltySolver at its defaults but max_iterations).
struct SolverChoice {
  std::string spec;
  int penaltyMaxIterations = 20000;
  bool penalty() const { return spec == "penalty"; }
  std::string hessian() const {
    const std::string ipopt = spec.substr(0, spec.find('/'));
    return ipopt.size() > 6 ? ipopt.substr(6) : "";
  }
  std::string linearSolver() const {
    const size_t slash = spec.find('/');
    return slash == std::string::npos ? "" : spec.substr(slash + 1);
  }
  /// "ipopt HESSIAN LINEAR", the setup's where the spec names none.
  std::string label(const Solver& setupSolver) const {
    if (penalty()) return "lbfgs-penalty";
    const auto* ipopt = dynamic_cast<const IpoptSolver*>(&setupSolver);
    const std::string h = !hessian().empty() ? hessian() : (ipopt ? ipopt->hessian_approximation.get() : "?");
    const std::string l = !linearSolver().empty() ? linearSolver() : (ipopt ? ipopt->linear_solver.get() : "?");
    return "ipopt " + h + " " + l;
  }
};

/// The solver a row runs: a copy of the setup's (through its XML, so every property and option
/// comes along) or a new penalty solver. Throws Error when the setup's solver is not an IpoptSolver
/// and a Hessian or linear solver is asked for.
std::unique_ptr<Solver> makeSolver(const SolverChoice& choice, const Solver& setupSolver, Registry& registry) {
  if (choice.penalty()) {
    auto p = std::make_unique<LbfgsPenaltySolver>();
    p->setName("penalty");
    p->max_iterations = choice.penaltyMaxIterations;
    return p;
  }
  auto copy = readComponentString(toXmlString(setupSolver), "(the setup's solver)", "Solver", registry);
  std::unique_ptr<Solver> solver(static_cast<Solver*>(copy.release()));
  if (choice.spec != "ipopt") {
    auto* ipopt = dynamic_cast<IpoptSolver*>(solver.get());
    if (!ipopt) throw Error("--solvers " + choice.spec + " needs the setup's solver to be an IpoptSolver");
    if (!choice.hessian().empty()) ipopt->hessian_approximation = choice.hessian();
    if (!choice.linearSolver().empty()) ipopt->linear_solver = choice.linearSolver();
    ipopt->validate();
  }
  return solver;
}

// ---- Rows ---------------------------------------------------------------------------------------

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// One row of the table.
struct Row {
  std::string problem, parameterization, solver;
  int mesh = 0, links = 0;
  int variables = 0, constraints = 0, iterations = 0;
  int stageIterations = 0;  ///< of the coarse meshes solved first (mesh continuation), if any
  std::vector<int> stages;  ///< their sizes
  std::string status;
  bool success = false;
  double objective = 0;
  double infeasibility = 0;     ///< largest constraint violation at the end
  double seconds = 0;           ///< median solve time, the coarse meshes' included
  double finalSeconds = 0;      ///< of the same solve, the row's mesh alone
  double evaluationShare = 0;   ///< of the median solve
  /// With --perturb-guess: every solve, in seed order.
  struct PerturbedSolve {
    unsigned seed = 0;
    std::string status;
    bool success = false;
    int iterations = 0;
    double objective = 0, seconds = 0;
    bool replayPassed = false;
    double replayError = 0;
    double firstExceedance = 0;  ///< when the replay left the tolerance (NaN: it did not)
    double largestMove = 0;      ///< of the guess's entries by the perturbation
  };
  double perturbation = 0;
  std::vector<PerturbedSolve> perturbed;
};

// Column layout, shared by the header and the rows.
const char* const kHeaderFormat = "%-24s %-22s %5s %-24s %9s %11s %10s %-12s %8s %-27s %14s %9s %9s %8s %6s\n";
const char* const kRowFormat = "%-24s %-22s %5d %-24s %9d %11d %10d %-12s %8d %-27s %14.8g %9.1e %9.3f %8.2f %6.1f\n";

/// The coarse meshes solved before the row's mesh, as "12+25", or "-".
std::string stagesText(const std::vector<int>& stages) {
  std::string text;
  for (int mesh : stages) text += (text.empty() ? "" : "+") + std::to_string(mesh);
  return text.empty() ? "-" : text;
}

void printHeader() {
  std::printf(kHeaderFormat, "problem", "parameterization", "mesh", "solver", "variables", "constraints", "iterations",
              "stages", "stage it", "status", "objective", "max viol", "total s", "ms/iter", "eval %");
}

void printRow(const Row& r) {
  if (r.status == "error") {  // nothing was measured
    std::printf(kHeaderFormat, r.problem.c_str(), r.parameterization.c_str(), std::to_string(r.mesh).c_str(),
                r.solver.c_str(), "-", "-", "-", "-", "-", "error", "-", "-", "-", "-", "-");
  } else {
    const int allIterations = r.iterations + r.stageIterations;
    const double msPerIteration = allIterations > 0 ? 1000 * r.seconds / allIterations : 0;
    std::printf(kRowFormat, r.problem.c_str(), r.parameterization.c_str(), r.mesh, r.solver.c_str(), r.variables,
                r.constraints, r.iterations, stagesText(r.stages).c_str(), r.stageIterations, r.status.c_str(), r.objective, r.infeasibility, r.seconds, msPerIteration,
                100 * r.evaluationShare);
  }
  if (!r.perturbed.empty()) {
    int good = 0;
    std::vector<double> iterations, seconds;
    for (const Row::PerturbedSolve& p : r.perturbed) {
      std::printf("#   guess perturbed by %.0e (seed %u, largest move %.2e): %s, %d iterations, objective %.8g, %.3f s, "
                  "replay %s (%.3g",
                  r.perturbation, p.seed, p.largestMove, p.status.c_str(), p.iterations, p.objective, p.seconds,
                  p.replayPassed ? "passed" : "failed", p.replayError);
      if (std::isfinite(p.firstExceedance)) std::printf(", first above the tolerance at t = %.3f s", p.firstExceedance);
      std::printf(")\n");
      good += p.success && p.replayPassed;
      iterations.push_back(p.iterations);
      seconds.push_back(p.seconds);
    }
    std::sort(iterations.begin(), iterations.end());
    std::sort(seconds.begin(), seconds.end());
    std::printf("#   %d of %zu succeeded and replayed; iterations %g to %g, median %g; seconds %.3f to %.3f, median %.3f\n",
                good, r.perturbed.size(), iterations.front(), iterations.back(), median(iterations), seconds.front(),
                seconds.back(), median(seconds));
  }
  std::fflush(stdout);
}

/// How a row's setup is prepared before each solve (its parameterization, mesh, threads).
using Prepare = std::function<void(SpacetimeTool&)>;

/// Solves `setupFile` `repeat` times with the chosen solver. A setup that cannot be read or
/// solved (an InputError, say) is a row with status "error" and the message on stderr.
Row benchmark(Registry& registry, const std::string& setupFile, const Prepare& prepare, const SolverChoice& choice,
              Row row, int repeat, const std::string& resultsDir, double perturbation) {
  row.perturbation = perturbation;
  std::vector<std::tuple<double, double, double>> times;  // (solve seconds, evaluation share, final mesh's seconds)
  try {
    for (int k = 0; k < repeat; ++k) {
      auto tool = readSetup(setupFile, registry);
      prepare(*tool);
      row.solver = choice.label(tool->solver.get());
      const unsigned seed = static_cast<unsigned>(k + 1);
      auto timing = std::make_unique<TimingSolver>(makeSolver(choice, tool->solver.get(), registry), perturbation, seed);
      TimingSolver* timer = timing.get();
      tool->solver.set(std::move(timing));
      if (perturbation == 0) {  // else the setup's own verifier replays each perturbed solve
        auto verifier = std::make_unique<ForwardDynamicsVerifier>();
        verifier->enabled = false;
        tool->verifier.set(std::move(verifier));
      }
      // The scratch folder is this program's own: every row overwrites the previous row's results.
      const SpacetimeTool::Result result = tool->run(resultsDir, /*overwriteOtherSetups=*/true);
      double seconds = result.solver.seconds;
      int stageIterations = 0;
      for (const SpacetimeTool::Result::Stage& stage : result.continuation) {
        seconds += stage.solver.seconds;
        stageIterations += stage.solver.iterations;
      }
      times.emplace_back(seconds, timer->evaluationSeconds / std::max(1e-12, seconds), result.solver.seconds);
      if (perturbation > 0)
        row.perturbed.push_back({seed, result.solver.status, result.solver.success, result.solver.iterations,
                                 result.solver.objective, result.solver.seconds,
                                 result.verified && result.verification.passed, result.verification.maxError,
                                 result.verification.firstTime, timer->largestGuessMove});
      if (k == 0) {
        row.problem = tool->name();
        row.variables = result.numVariables;
        row.constraints = result.numConstraints;
        row.iterations = result.solver.iterations;
        row.stageIterations = stageIterations;
        row.stages.clear();
        for (const SpacetimeTool::Result::Stage& stage : result.continuation) row.stages.push_back(stage.meshSize);
        row.status = result.solver.status;
        row.success = result.solver.success;
        row.objective = result.solver.objective;
        row.infeasibility = result.solver.primalInfeasibility;
      }
    }
    std::sort(times.begin(), times.end());
    std::vector<double> seconds;
    for (const auto& t : times) seconds.push_back(std::get<0>(t));
    row.seconds = median(seconds);
    row.evaluationShare = std::get<1>(times[times.size() / 2]);
    row.finalSeconds = std::get<2>(times[times.size() / 2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s, %s, mesh %d: %s\n", row.problem.c_str(), row.parameterization.c_str(), row.mesh, e.what());
    row.status = "error";
    row.success = false;
  }
  return row;
}

/// The exponent b of y ~ x^b, least squares in log-log; NaN with fewer than two usable points.
double fittedExponent(const std::vector<std::pair<double, double>>& points) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const auto& [x, y] : points) {
    if (!(x > 0 && y > 0)) continue;
    const double lx = std::log(x), ly = std::log(y);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
    ++n;
  }
  if (n < 2) return std::nan("");
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

/// Prints, per parameterization and solver, the fitted exponent of ms/iteration (on the row's own
/// mesh, without its coarse stages) against `x` of the rows.
void printExponents(const std::vector<Row>& rows, const std::string& what, int Row::*x) {
  std::map<std::string, std::vector<std::pair<double, double>>> bySolver;
  std::map<std::string, std::pair<int, int>> range;
  for (const Row& r : rows) {
    if (r.status == "error" || r.iterations <= 0) continue;
    const std::string key = r.parameterization + ", " + r.solver;
    bySolver[key].emplace_back(r.*x, r.finalSeconds / r.iterations);
    auto& [lo, hi] = range.try_emplace(key, r.*x, r.*x).first->second;
    lo = std::min(lo, r.*x);
    hi = std::max(hi, r.*x);
  }
  for (const auto& [solver, points] : bySolver)
    std::printf("# fitted exponent of time per iteration vs %s (%d..%d), %s: %.3f\n", what.c_str(), range[solver].first,
                range[solver].second, solver.c_str(), fittedExponent(points));
}

/// An option check that accepts one of the five parameterization types or `keyword`.
std::function<std::string(const std::string&)> parameterizationOr(const std::string& keyword) {
  return [keyword](const std::string& type) {
    if (type == keyword) return std::string();
    for (const auto& known : kAllParameterizations)
      if (type == known) return std::string();
    return "unknown parameterization '" + type + "' (expected one of the five, or '" + keyword + "')";
  };
}

int run(int argc, char** argv) {
  CLI::App app{"spacetime-benchmark: solves problems per mesh, size and solver and prints a table of sizes, "
               "iterations, solve times and the share of time spent evaluating the problem."};
  std::vector<std::string> setups;
  std::vector<std::string> parameterizations = {"setup"};
  std::vector<int> meshes;
  std::vector<int> links = {2, 3, 4, 6, 8, 10, 12};
  int chainMesh = 50;
  std::vector<std::string> chainParameterizations = {"pendulum", "HermiteSimpsonCollocation"};
  int repeat = 3;
  int threads = -1;
  int penaltyMaxMesh = 50, penaltyMaxLinks = 4, penaltyMaxIterations = 20000, penaltyRepeat = 1;
  std::vector<std::string> solverSpecs = {"ipopt", "penalty"};
  app.add_option("--setup", setups,
                 "Setup to run, by name in Setups/ (without .xml) or as a path (repeatable); without it, the "
                 "scaling suite (double pendulum meshes, then chains)");
  app.add_option("--parameterizations", parameterizations,
                 "With --setup: comma-separated parameterization types, or setup (keep the setup's own with "
                 "only its mesh changed; the default)")
      ->delimiter(',')
      ->check(parameterizationOr("setup"));
  app.add_option("--meshes", meshes,
                 "Comma-separated mesh sizes: intervals of [t0, tf] (default: 25,50,100,200,400,800 for the "
                 "suite, 25,50,100,200 with --setup)")
      ->delimiter(',')
      ->check(CLI::Range(1, 1000000));
  app.add_option("--links", links, "Chain lengths of the suite (default 2,3,4,6,8,10,12; empty: no chains)")
      ->delimiter(',')
      ->check(CLI::Range(1, 100));
  app.add_option("--chain-parameterizations", chainParameterizations,
                 "Comma-separated parameterizations of the chains: pendulum (the pendulum setup's own, with the "
                 "chain mesh) or a type (default pendulum,HermiteSimpsonCollocation)")
      ->delimiter(',')
      ->check(parameterizationOr("pendulum"));
  app.add_option("--chain-mesh", chainMesh, "Intervals of the chains' mesh (default 50)")->check(CLI::Range(1, 100000));
  std::vector<std::string> knownSolvers{"penalty"};
  for (const std::string h : {"", ":exact", ":gauss-newton", ":limited-memory"})
    for (const std::string l : {"", "/mumps", "/ldlt"}) knownSolvers.push_back("ipopt" + h + l);
  app.add_option("--solvers", solverSpecs,
                 "Comma-separated: ipopt (the setup's), ipopt:exact, ipopt:gauss-newton, ipopt:limited-memory, each "
                 "optionally with /mumps or /ldlt (that linear solver), and penalty (LbfgsPenaltySolver); default "
                 "ipopt,penalty")
      ->delimiter(',')
      ->check(CLI::IsMember(knownSolvers));
  app.add_option("--penalty-max-mesh", penaltyMaxMesh,
                 "The penalty solver runs only on meshes up to this many intervals (default 50)")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--penalty-max-links", penaltyMaxLinks,
                 "The penalty solver runs only on chains up to this many links (default 4)")
      ->check(CLI::Range(0, 100));
  app.add_option("--penalty-max-iterations", penaltyMaxIterations,
                 "The penalty solver's max_iterations (default 20000; the solver's own default is 100000)")
      ->check(CLI::Range(1, 100000000));
  app.add_option("--penalty-repeat", penaltyRepeat,
                 "Solves per penalty-solver row (default 1: its rows take seconds to minutes)")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--repeat", repeat, "Solves per row; the row reports the median solve time (default 3)")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--threads", threads, "num_threads for every setup (0: one per core; default: the setup's own)")
      ->check(CLI::Range(0, 1024));
  std::string forceVariables = "setup";
  app.add_option("--actuator-force-variables", forceVariables,
                 "actuator_force_variables for every setup: true, false or setup (each setup's own; the default)")
      ->check(CLI::IsMember({"true", "false", "setup"}));
  double perturbGuess = 0;
  app.add_option("--perturb-guess", perturbGuess,
                 "Start solve k of each row from the initial guess moved by this relative amount (uniform, seed k + 1) "
                 "and replay it; prints every solve under its row (default 0: the guess as it is, no replay)")
      ->check(CLI::Range(0.0, 1.0));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help: 0; bad arguments: the message and 2
  }
  const bool suite = setups.empty();
  if (meshes.empty()) meshes = suite ? std::vector<int>{25, 50, 100, 200, 400, 800} : std::vector<int>{25, 50, 100, 200};
  std::vector<SolverChoice> solvers;
  for (const auto& s : solverSpecs) solvers.push_back({s, penaltyMaxIterations});
  auto repeatsOf = [&](const SolverChoice& c) { return c.penalty() ? penaltyRepeat : repeat; };

  // The table is the output: the solvers' per-iteration progress lines would bury it.
  spdlog::set_level(spdlog::level::warn);
  Registry registry;
  registerCoreComponents(registry);
  registry.loadBuiltins();

  const auto scratch = std::filesystem::temp_directory_path() / ("spacetime-benchmark-" + std::to_string(::getpid()));
  std::filesystem::create_directories(scratch);
  const std::string resultsDir = (scratch / "results").string();

  std::printf("# spacetime-benchmark, %s, %s, nproc %d, threads %s, actuator_force_variables %s, median of %d solve%s\n",
              today().c_str(), cpuModel().c_str(), processorCount(),
              threads >= 0 ? std::to_string(threads).c_str() : "as in each setup",
              forceVariables == "setup" ? "as in each setup" : forceVariables.c_str(), repeat, repeat == 1 ? "" : "s");
  printHeader();
  bool allSucceeded = true;
  auto record = [&](const Row& row, std::vector<Row>& into) {
    printRow(row);
    into.push_back(row);
    allSucceeded = allSucceeded && row.success;
  };
  auto applyCommonOptions = [threads, forceVariables](SpacetimeTool& tool) {
    if (threads >= 0) tool.num_threads = threads;
    if (forceVariables != "setup") tool.actuator_force_variables = forceVariables == "true";
  };

  if (!suite) {
    std::vector<Row> rows;
    for (const std::string& setup : setups)
      for (const std::string& type : parameterizations)
        for (int mesh : meshes)
          for (const SolverChoice& solver : solvers) {
            Row row;
            row.problem = setup;
            row.parameterization = type;
            row.mesh = mesh;
            const Prepare prepare = [&](SpacetimeTool& tool) {
              if (type == "setup") setMesh(tool.parameterization.get(), mesh);
              else tool.parameterization.set(makeParameterization(type, mesh));
              applyCommonOptions(tool);
            };
            record(benchmark(registry, setupPath(setup), prepare, solver, row, repeatsOf(solver), resultsDir, perturbGuess), rows);
          }
    std::filesystem::remove_all(scratch);
    return allSucceeded ? 0 : 1;
  }

  // The double pendulum, as its setup states it, on every mesh.
  const std::string pendulum = setupPath("double_pendulum_swingup");
  std::vector<Row> pendulumRows, chainRows;
  for (int mesh : meshes)
    for (const SolverChoice& solver : solvers) {
      if (solver.penalty() && mesh > penaltyMaxMesh) continue;
      Row row;
      row.problem = "double_pendulum_swingup";
      row.mesh = mesh;
      const Prepare prepare = [&](SpacetimeTool& tool) {
        setMesh(tool.parameterization.get(), mesh);
        applyCommonOptions(tool);
      };
      row.parameterization = readSetup(pendulum, registry)->parameterization->typeName() + " (setup's)";
      record(benchmark(registry, pendulum, prepare, solver, row, repeatsOf(solver), resultsDir, perturbGuess), pendulumRows);
    }

  // Chains on each of chainParameterizations at chainMesh intervals.
  auto pendulumTool = readSetup(pendulum, registry);
  setMesh(pendulumTool->parameterization.get(), chainMesh);
  for (const std::string& type : chainParameterizations) {
    const bool pendulums = type == "pendulum";
    const std::string parameterizationXml =
        pendulums ? elementXml(pendulumTool->parameterization.get()) : elementXml(*makeParameterization(type, chainMesh));
    std::vector<Row> rowsOfType;
    for (int n : links) {
      const auto model = scratch / ("chain_" + std::to_string(n) + ".osim");
      std::ofstream(model) << chainModel(n);
      const auto setup = scratch / ("chain_" + std::to_string(n) + ".xml");
      std::ofstream(setup) << chainSetup(n, model.string(), parameterizationXml);
      for (const SolverChoice& solver : solvers) {
        if (solver.penalty() && (n > penaltyMaxLinks || chainMesh > penaltyMaxMesh)) continue;
        Row row;
        row.problem = "chain_" + std::to_string(n) + "_links";
        row.parameterization = pendulums ? pendulumTool->parameterization->typeName() + " (pendulum's)" : type;
        row.mesh = chainMesh;
        row.links = n;
        record(benchmark(registry, setup.string(), applyCommonOptions, solver, row, repeatsOf(solver), resultsDir, perturbGuess),
               rowsOfType);
      }
    }
    chainRows.insert(chainRows.end(), rowsOfType.begin(), rowsOfType.end());
  }
  printExponents(pendulumRows, "intervals", &Row::mesh);
  printExponents(chainRows, "links", &Row::links);
  std::filesystem::remove_all(scratch);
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
