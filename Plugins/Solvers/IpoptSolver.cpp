#include "Plugins/Solvers/IpoptSolver.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <optional>

#include "Core/Common/Interruption.h"
#include "Core/Common/Text.h"
#include "Plugins/Solvers/IpoptSparseLdlt.h"

namespace spacetime {

namespace {

using Ipopt::Index;
using Ipopt::Number;

/// Adapts a NonlinearProgram to Ipopt's TNLP, and records the iteration history.
class ProgramAdapter : public Ipopt::TNLP {
 public:
  /// `singularHessianVariable`: append one free variable that enters nothing (IpoptSolver's
  /// inertia_correction from_last).
  ProgramAdapter(NonlinearProgram& program, bool useHessian, bool singularHessianVariable)
      : program_(program), useHessian_(useHessian), extra_(singularHessianVariable ? 1 : 0), start_(Clock::now()) {
    program_.jacobianStructure(jacRows_, jacCols_);
    if (useHessian_) program_.hessianStructure(hesRows_, hesCols_);
    x_.resize(program_.numVariables());
  }
  /// Ipopt's starting multipliers (warm_start_init_point): the program's, sized as its rows and variables.
  void startFromMultipliers(Eigen::VectorXd lambda, Eigen::VectorXd zL, Eigen::VectorXd zU) {
    startLambda_ = std::move(lambda);
    startZL_ = std::move(zL);
    startZU_ = std::move(zU);
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = program_.numVariables() + extra_;
    m = program_.numConstraints();
    nnz_jac_g = static_cast<Index>(jacRows_.size());
    nnz_h_lag = static_cast<Index>(hesRows_.size());
    style = TNLP::C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    Eigen::VectorXd l, u;
    program_.variableBounds(l, u);
    copyBounds(l, u, n - extra_, x_l, x_u);
    if (extra_) {
      x_l[n - 1] = -1e20;
      x_u[n - 1] = 1e20;
    }
    program_.constraintBounds(l, u);
    copyBounds(l, u, m, g_l, g_u);
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                          bool init_lambda, Number* lambda) override {
    if ((init_z || init_lambda) && !hasMultipliers()) return false;
    if (init_x) {
      const Eigen::VectorXd guess = program_.initialGuess();
      std::memcpy(x, guess.data(), sizeof(Number) * (n - extra_));
      if (extra_) x[n - 1] = 0;
    }
    if (init_z) {
      std::memcpy(z_L, startZL_.data(), sizeof(Number) * (n - extra_));
      std::memcpy(z_U, startZU_.data(), sizeof(Number) * (n - extra_));
      if (extra_) z_L[n - 1] = z_U[n - 1] = 0;
    }
    if (init_lambda) std::memcpy(lambda, startLambda_.data(), sizeof(Number) * m);
    return true;
  }
  /// Whether startFromMultipliers() gave multipliers to start from.
  bool hasMultipliers() const { return startLambda_.size() > 0; }
  bool eval_f(Index n, const Number* x, bool, Number& obj_value) override {
    obj_value = program_.objective(view(x, n));
    return std::isfinite(obj_value);
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    Eigen::VectorXd g;
    program_.objectiveGradient(view(x, n), g);
    std::memcpy(grad_f, g.data(), sizeof(Number) * (n - extra_));
    if (extra_) grad_f[n - 1] = 0;
    return g.allFinite();
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    Eigen::VectorXd c;
    program_.constraints(view(x, n), c);
    std::memcpy(g, c.data(), sizeof(Number) * m);
    return c.allFinite();
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nele_jac, Index* iRow, Index* jCol,
                  Number* values) override {
    if (!values) {
      for (Index k = 0; k < nele_jac; ++k) {
        iRow[k] = jacRows_[k];
        jCol[k] = jacCols_[k];
      }
      return true;
    }
    Eigen::VectorXd v;
    program_.jacobianValues(view(x, n), v);
    std::memcpy(values, v.data(), sizeof(Number) * nele_jac);
    return v.allFinite();
  }
  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index m, const Number* lambda, bool,
              Index nele_hess, Index* iRow, Index* jCol, Number* values) override {
    if (!useHessian_) return false;
    if (!values) {
      for (Index k = 0; k < nele_hess; ++k) {
        iRow[k] = hesRows_[k];
        jCol[k] = hesCols_[k];
      }
      return true;
    }
    Eigen::VectorXd h;
    program_.hessianValues(view(x, n), obj_factor, Eigen::Map<const Eigen::VectorXd>(lambda, m), h);
    std::memcpy(values, h.data(), sizeof(Number) * nele_hess);
    return h.allFinite();
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj_value, Number inf_pr, Number inf_du,
                             Number, Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    IterationRecord r;
    r.iteration = iter;
    r.objective = obj_value;
    r.primalInfeasibility = inf_pr;
    r.dualInfeasibility = inf_du;
    r.elapsedSeconds = std::chrono::duration<double>(Clock::now() - start_).count();
    history.push_back(r);
    spdlog::info("iter {:4d}  objective {:14.8e}  infeasibility {:9.2e}  dual {:9.2e}  {:8.3f} s", iter, obj_value,
                 inf_pr, inf_du, r.elapsedSeconds);
    // false stops Ipopt with User_Requested_Stop, its current iterate in finalize_solution.
    return !interruptionRequested() && program_.nonFiniteEvaluation().empty();
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L, const Number* z_U, Index m,
                         const Number*, const Number* lambda, Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x_ = view(x, n);
    zL = view(z_L, n);
    zU = view(z_U, n);
    this->lambda = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    objective = obj_value;
  }

  const Eigen::VectorXd& solution() const { return x_; }
  std::vector<IterationRecord> history;
  double objective = 0;
  Eigen::VectorXd lambda, zL, zU;  // finalize_solution's multipliers, the program's variables only

 private:
  using Clock = std::chrono::steady_clock;
  /// The program's variables: x without the extra variable.
  Eigen::Map<const Eigen::VectorXd> view(const Number* x, Index n) const {
    return Eigen::Map<const Eigen::VectorXd>(x, n - extra_);
  }
  static void copyBounds(const Eigen::VectorXd& l, const Eigen::VectorXd& u, Index count, Number* lo, Number* hi) {
    // Ipopt reads +-1e19 as "no bound"; infinity is not portable across versions.
    for (Index i = 0; i < count; ++i) {
      lo[i] = std::isinf(l[i]) ? -1e20 : l[i];
      hi[i] = std::isinf(u[i]) ? 1e20 : u[i];
    }
  }
  NonlinearProgram& program_;
  bool useHessian_;
  int extra_;  // 1 with the singular-Hessian variable (always the last one), else 0
  std::vector<int> jacRows_, jacCols_, hesRows_, hesCols_;
  Eigen::VectorXd x_;
  Eigen::VectorXd startLambda_, startZL_, startZU_;  // the program's initial multipliers; empty: none
  Clock::time_point start_;
};

const char* statusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown_Ipopt_Status";
}

/// The Ipopt options the typed properties set, with the property that sets each.
const std::vector<std::pair<std::string, std::string>> kTypedOptions{
    {"max_iter", "max_iterations"},
    {"tol", "tolerance"},
    {"constr_viol_tol", "constraint_tolerance"},
    {"hessian_approximation", "hessian_approximation"},
    {"linear_solver", "linear_solver"},
    {"print_level", "print_level"},
    {"derivative_test", "derivative_test"},
    {"output_file", "output_file"},
    {"file_print_level", "file_print_level"}};

}  // namespace

void IpoptSolver::validate() const {
  if (max_iterations < 0) throw max_iterations.error("expected a non-negative integer");
  if (!(tolerance > 0)) throw tolerance.error("expected a positive number");
  if (!(constraint_tolerance > 0)) throw constraint_tolerance.error("expected a positive number");
  const std::vector<std::string> hessians{"exact", "gauss-newton", "limited-memory"};
  if (std::find(hessians.begin(), hessians.end(), hessian_approximation.get()) == hessians.end())
    throw hessian_approximation.error("'" + hessian_approximation.get() +
                                      "' is not available; expected exact, gauss-newton or limited-memory" +
                                      didYouMean(hessian_approximation.get(), hessians));
  if (linear_solver.get() != "mumps" && linear_solver.get() != "ldlt")
    throw linear_solver.error("'" + linear_solver.get() +
                              "' is not available (Debian's Ipopt has MUMPS only); expected mumps or ldlt" +
                              didYouMean(linear_solver.get(), {"mumps", "ldlt"}));
  if (inertia_correction.get() != "from_last" && inertia_correction.get() != "unregularized")
    throw inertia_correction.error("expected from_last or unregularized" +
                                   didYouMean(inertia_correction.get(), {"from_last", "unregularized"}));
  if (print_level < 0 || print_level > 12) throw print_level.error("expected 0 to 12");
  if (derivative_test.get() != "none" && derivative_test.get() != "first-order")
    throw derivative_test.error("expected none or first-order" + didYouMean(derivative_test.get(), {"none", "first-order"}));
  if (file_print_level < 0 || file_print_level > 12) throw file_print_level.error("expected 0 to 12");
  if (!output_file.text().empty() && std::filesystem::is_directory(output_file.resolved()))
    throw output_file.error("'" + output_file.resolved() + "' is a folder; expected a file name");
  options.validateAgainstIpopt(kTypedOptions);
}

std::vector<std::string> IpoptSolver::optionsWorthTrying(int status, const std::string& linearSolver) const {
  std::vector<std::string> options;
  const std::string self = "IpoptSolver '" + name() + "'";
  if (hessian_approximation.get() != "exact")
    options.push_back("the exact Hessian: " + self + " uses " + hessian_approximation.get() +
                      "; try <hessian_approximation>exact</hessian_approximation>");
  if (linearSolver == "ldlt")
    options.push_back("a pivoting linear solver: " + self +
                      " uses ldlt, which does not pivot; try <linear_solver>mumps</linear_solver>");
  if (status == Ipopt::Maximum_Iterations_Exceeded)
    options.push_back("more iterations: " + self + " stopped at <max_iterations>" +
                      std::to_string(max_iterations.get()) + "</max_iterations>");
  return options;
}

namespace {

/// Whether an Ipopt failure may be the linear solver's: a stall, a step it could not compute, an
/// infeasibility or restoration failure that inaccurate steps can cause. Not a bad problem
/// definition, a NaN from the model, too few degrees of freedom or a time limit.
bool mayBeTheLinearSolvers(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Infeasible_Problem_Detected:
    case Ipopt::Search_Direction_Becomes_Too_Small:
    case Ipopt::Diverging_Iterates:
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Restoration_Failed:
    case Ipopt::Error_In_Step_Computation: return true;
    default: return false;
  }
}

/// Ipopt's own default acceptable_tol.
constexpr double kIpoptAcceptableTolerance = 1e-6;

/// The factor that brings the objective at the program's initial guess up to its force scale
/// when it is more than 100 times smaller (the class notes), at most 1e4; otherwise 1.
double objectiveScaleAt(NonlinearProgram& program) {
  const double scale = program.forceScale();
  const double f = program.objective(program.initialGuess());
  if (!(scale > 0) || !(f > 0) || !std::isfinite(f) || scale < 100 * f) return 1;
  return std::min(1e4, scale / f);
}

}  // namespace

SolverResult IpoptSolver::solve(NonlinearProgram& program) {
  validate();
  const bool ldlt = linear_solver.get() == "ldlt" && !(ldltFailedBefore_ && retry_with_mumps);
  int status = 0;
  SolverResult result = solveWith(program, ldlt ? "ldlt" : "mumps", status);
  if (linear_solver.get() == "ldlt" && !ldlt)
    result.notes.push_back("solved with mumps: ldlt did not succeed on an earlier solve of this setup");
  if (!ldlt || result.success || !retry_with_mumps ||
      !mayBeTheLinearSolvers(static_cast<Ipopt::ApplicationReturnStatus>(status)))
    return result;
  // ldlt does not pivot: on an ill-conditioned KKT system its steps lose accuracy and Ipopt
  // stalls, where MUMPS's pivoting solves the same problem (Tests/Benchmarks/RESULTS.md).
  const std::string note = "ldlt ended " + result.status + " after " + std::to_string(result.iterations) +
                           " iterations; solved again from the same start with mumps, which pivots (and so "
                           "are this solver's later solves)";
  spdlog::warn("IpoptSolver '{}': {}", name(), note);
  ldltFailedBefore_ = true;
  SolverResult again = solveWith(program, "mumps", status);
  again.seconds += result.seconds;
  again.notes.insert(again.notes.begin(), note);
  return again;
}

bool IpoptSolver::setObjectiveScaling(NonlinearProgram& program, Ipopt::OptionsList& ipoptOptions) {
  if (objectiveScale_ == 0) {
    // A user's own obj_scaling_factor (in `options`) is the scaling; tol stays as given then.
    const bool userScaled = std::any_of(options.entries().begin(), options.entries().end(),
                                        [](const auto& e) { return e.name == "obj_scaling_factor"; });
    objectiveScale_ = scale_objective && !userScaled ? objectiveScaleAt(program) : 1;
    if (objectiveScale_ != 1)
      objectiveScaleNote_ = fmt::format(
          "Ipopt saw the objective multiplied by {:.4g} (scale_objective: {:.4g} at the first solve's start, against "
          "the model's weight {:.4g} N)",
          objectiveScale_, program.objective(program.initialGuess()), program.forceScale());
  }
  if (objectiveScale_ == 1) return true;
  // Ipopt's tol and acceptable_tol apply to the scaled problem, whose dual infeasibility is the
  // factor times the user's: scaled with it, they keep their meaning for the problem as stated
  // (unscaled, the stop would demand a factor's more accuracy than Ipopt's rounding can give).
  return ipoptOptions.SetNumericValue("obj_scaling_factor", objectiveScale_) &&
         ipoptOptions.SetNumericValue("tol", tolerance * objectiveScale_) &&
         ipoptOptions.SetNumericValue("acceptable_tol", kIpoptAcceptableTolerance * objectiveScale_);
}

SolverResult IpoptSolver::solveWith(NonlinearProgram& program, const std::string& linearSolver, int& statusOut) {
  const bool useHessian = hessian_approximation.get() != "limited-memory" && program.hasHessian();
  program.setHessianKind(hessian_approximation.get() == "exact" ? NonlinearProgram::HessianKind::Exact
                                                                : NonlinearProgram::HessianKind::GaussNewton);
  // Before the application: Ipopt's linear solver objects may call it until they are destroyed.
  std::optional<IpoptSparseLdltScope> ldlt;
  if (linearSolver == "ldlt") ldlt.emplace(program.numConstraints(), program.threads());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto& o = *app->Options();
  bool ok = o.SetIntegerValue("max_iter", max_iterations) && o.SetNumericValue("tol", tolerance) &&
            o.SetNumericValue("constr_viol_tol", constraint_tolerance) &&
            o.SetStringValue("hessian_approximation", useHessian ? "exact" : "limited-memory") &&
            // ldlt: Ipopt's MA27 entry points, which the scope has pointed at SparseLdlt; no MC19
            // scaling (HSL's, not installed; SparseLdlt needs none).
            o.SetStringValue("linear_solver", ldlt ? "ma27" : linearSolver) &&
            (!ldlt || o.SetStringValue("linear_system_scaling", "none")) &&
            // ldlt: SparseLdlt refines every solve against the matrix Ipopt gave it (to 1e-14
            // relative), so Ipopt's own check of each step's residual and its forced refinement
            // step would repeat that work. `<options>` may set it back to no.
            (!ldlt || o.SetStringValue("fast_step_computation", "yes")) &&
            o.SetIntegerValue("print_level", print_level) &&
            o.SetStringValue("derivative_test", derivative_test.get()) &&
            o.SetStringValue("sb", "yes");  // no banner
  // A guess that solves a nearby program (the previous solution on a refined mesh) is near the
  // end of the barrier's path already: started at mu 1e-4 with the variables 1e-6 off their
  // bounds (Ipopt's defaults 0.1 and 1e-2), the Luxo setups' re-solves reach the same optima in
  // about two thirds of the iterations; 1e-6 saves more where the previous mesh was close and
  // costs more where it was not (Tests/Benchmarks/RESULTS.md). `<options>` may set these otherwise.
  if (program.startsNearSolution())
    ok = ok && o.SetNumericValue("mu_init", 1e-4) && o.SetNumericValue("bound_push", 1e-6) &&
         o.SetNumericValue("bound_frac", 1e-6);
  // Multipliers carried from a nearby program's solution: started from them the Luxo setups'
  // re-solves take about a quarter fewer iterations than from Ipopt's least-squares estimate;
  // its warm_start_mult_bound_push 1e-3 measured better than 1e-6 (Tests/Benchmarks/RESULTS.md).
  Eigen::VectorXd lambda, zL, zU;
  const bool carried = program.initialMultipliers(lambda, zL, zU) && lambda.size() == program.numConstraints() &&
                       zL.size() == program.numVariables() && zU.size() == program.numVariables();
  if (carried) ok = ok && o.SetStringValue("warm_start_init_point", "yes");
  if (derivative_test.get() != "none") {
    // Ipopt's checker compares with forward differences, whose error is about
    // 2 eps |f| / h + h |f''| / 2 (h = perturbation * max(1, |x_i|)). At its default point (the
    // guess plus up to +-10 in every variable: wild motions, |f| up to 1e7 on the particle) and
    // default perturbation 1e-8, rounding alone gives relative errors of 1e-5 to 6e-5 on correct
    // gradients, and no perturbation gets both terms under 1e-5 on the double pendulum. Within
    // +-1 of the guess (still a generic point: every term of inverse dynamics nonzero), every
    // setup checks clean for perturbations from 1e-8 to 2e-7; 3e-8 sits in the middle of that
    // window (Tests/Setups/DerivativeCheckTest.cpp, which also compares with central
    // differences at a +-10 point).
    ok = ok && o.SetNumericValue("derivative_test_tol", 1e-5) &&
         o.SetNumericValue("derivative_test_perturbation", 3e-8) &&
         o.SetNumericValue("point_perturbation_radius", 1);
  }
  const std::string outputFile = output_file.resolved();
  if (!outputFile.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(outputFile).parent_path(), ec);
    if (ec) throw output_file.error("cannot create the folder of '" + outputFile + "': " + ec.message());
    ok = ok && o.SetStringValue("output_file", outputFile) && o.SetIntegerValue("file_print_level", file_print_level);
  }
  ok = ok && setObjectiveScaling(program, o);
  if (!ok) throw error("Ipopt rejected an option");
  options.applyTo(o);
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    if (!outputFile.empty()) throw output_file.error("Ipopt failed to initialize (can it write '" + outputFile + "'?)");
    throw error("Ipopt failed to initialize");
  }

  // The extra variable only where it does something: with a Hessian of the problem's (Ipopt's
  // limited-memory one is never singular), and not under the derivative checker, which should see
  // the program's variables only.
  const bool singularHessianVariable =
      inertia_correction.get() == "from_last" && useHessian && derivative_test.get() == "none";
  Ipopt::SmartPtr<ProgramAdapter> adapter = new ProgramAdapter(program, useHessian, singularHessianVariable);
  if (carried) adapter->startFromMultipliers(std::move(lambda), std::move(zL), std::move(zU));
  const auto start = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(adapter));
  SolverResult result;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.status = statusName(status);
  result.success = status == Ipopt::Solve_Succeeded;
  result.evaluationError = program.nonFiniteEvaluation();
  if (!result.evaluationError.empty()) {
    result.status = "Invalid_Number_Detected";
    result.success = false;
  } else if (status == Ipopt::User_Requested_Stop && interruptionRequested()) {
    result.status = "Interrupted";
    result.interrupted = true;
  }
  if (objectiveScale_ != 1) result.notes.push_back(objectiveScaleNote_);
  result.x = adapter->solution().size() == program.numVariables() ? adapter->solution() : program.initialGuess();
  result.history = adapter->history;
  if (adapter->lambda.size() == program.numConstraints()) {
    result.lambda = adapter->lambda;
    result.zL = adapter->zL;
    result.zU = adapter->zU;
  }
  result.iterations = result.history.empty() ? 0 : result.history.back().iteration;
  result.objective = program.objective(result.x);
  Eigen::VectorXd g, gl, gu;
  program.constraints(result.x, g);
  program.constraintBounds(gl, gu);
  for (int i = 0; i < g.size(); ++i)
    result.primalInfeasibility = std::max({result.primalInfeasibility, gl[i] - g[i], g[i] - gu[i]});
  result.constraintTolerance = constraint_tolerance;
  if (!result.success && !result.interrupted) result.whatToTry = optionsWorthTrying(status, linearSolver);
  statusOut = status;
  return result;
}

}  // namespace spacetime
