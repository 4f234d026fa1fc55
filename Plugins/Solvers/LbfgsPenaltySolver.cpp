#include "Plugins/Solvers/LbfgsPenaltySolver.h"

#include <LBFGSB.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "Core/Common/Interruption.h"

namespace spacetime {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Ipopt's convention, which programs follow: |bound| >= 1e19 is no bound.
double asBound(double b) { return b <= -1e19 ? -kInf : (b >= 1e19 ? kInf : b); }

/// L-BFGS-B runs one line search per iteration; counting them counts iterations even when a
/// round ends by an exception from inside a line search (LBFGSpp reports the count only on a
/// normal return).
thread_local int tLineSearches = 0;

template <class Scalar>
struct CountingLineSearch {
  template <class Function, class Vector>
  static void LineSearch(Function& f, Scalar& fx, Vector& x, Vector& grad, Scalar& step, const Scalar& stepMax,
                         const Vector& direction, const Vector& xp, const LBFGSpp::LBFGSBParam<Scalar>& param) {
    ++tLineSearches;
    LBFGSpp::LineSearchMoreThuente<Scalar>::LineSearch(f, fx, x, grad, step, stepMax, direction, xp, param);
  }
};

/// P(x; rho) = f + rho/2 |v|^2 and its gradient, remembering the best point it was evaluated at
/// (a line search that throws leaves x at a trial point; the round continues from the best).
class PenaltyFunction {
 public:
  explicit PenaltyFunction(NonlinearProgram& program) : program_(program) {
    program_.jacobianStructure(rows_, cols_);
    program_.constraintBounds(lower_, upper_);
    for (int i = 0; i < lower_.size(); ++i) {
      lower_[i] = asBound(lower_[i]);
      upper_[i] = asBound(upper_[i]);
    }
  }

  double rho = 1;

  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) {
    // LBFGSpp has no callback to stop it: an exception ends its minimize, and the round with it.
    if (interruptionRequested()) throw std::runtime_error("interrupted");
    const double f = program_.objective(x);
    program_.objectiveGradient(x, gradient);
    program_.constraints(x, g_);
    violations(g_, v_);
    program_.jacobianValues(x, jacobian_);
    for (size_t k = 0; k < rows_.size(); ++k) gradient[cols_[k]] += rho * v_[rows_[k]] * jacobian_[k];
    const double value = f + 0.5 * rho * v_.squaredNorm();
    if (!std::isfinite(value) || !gradient.allFinite()) {
      // Not a point to go to: an infinite value makes the line search step back.
      gradient.setZero();
      return kInf;
    }
    if (value < bestValue) {
      bestValue = value;
      best = x;
    }
    return value;
  }

  /// v: each row's distance outside its bounds, signed (0 inside).
  void violations(const Eigen::VectorXd& g, Eigen::VectorXd& v) const {
    v.resize(g.size());
    for (int i = 0; i < g.size(); ++i) v[i] = g[i] < lower_[i] ? g[i] - lower_[i] : (g[i] > upper_[i] ? g[i] - upper_[i] : 0.0);
  }
  double maxViolation(const Eigen::VectorXd& x) {
    Eigen::VectorXd g, v;
    program_.constraints(x, g);
    violations(g, v);
    return v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
  }
  void resetBest() { bestValue = kInf; }

  double bestValue = kInf;
  Eigen::VectorXd best;

 private:
  NonlinearProgram& program_;
  std::vector<int> rows_, cols_;
  Eigen::VectorXd lower_, upper_, g_, v_, jacobian_;
};

/// LBFGSpp's convergence measure: the infinity norm of the projected gradient step.
double projectedGradientNorm(const Eigen::VectorXd& x, const Eigen::VectorXd& g, const Eigen::VectorXd& lb,
                             const Eigen::VectorXd& ub) {
  return ((x - g).cwiseMax(lb).cwiseMin(ub) - x).cwiseAbs().maxCoeff();
}

/// The L-BFGS-B solver the rounds share; it reads `param` (its max_iterations) by reference.
using Lbfgsb = LBFGSpp::LBFGSBSolver<double, CountingLineSearch>;

/// One penalty round: L-BFGS-B on P(x; penalty.rho) from x, within [lb, ub], restarted with fresh
/// memory from the best point while a failed line search still lowered P. Adds the iterations
/// to `total` (at most maxIterations in all); returns why the last attempt stopped (empty: it
/// converged). Never throws for a failed line search.
std::string minimizeRound(Lbfgsb& lbfgs, LBFGSpp::LBFGSBParam<double>& param, PenaltyFunction& penalty,
                          const Eigen::VectorXd& lb, const Eigen::VectorXd& ub, int maxIterations, Eigen::VectorXd& x,
                          int& total) {
  std::string stop;
  for (;;) {
    param.max_iterations = maxIterations - total;
    tLineSearches = 0;
    const double before = penalty.bestValue;
    double value = 0;
    try {
      lbfgs.minimize(penalty, x, value, lb, ub);
      stop.clear();
    } catch (const std::exception& e) {
      // A line search that cannot progress (LBFGSpp throws), typically when the quasi-Newton
      // model is stale after rho grew. While that attempt still lowered P, restart L-BFGS
      // (fresh memory) from the best point with the same rho; once it does not, the round is
      // as converged as P's conditioning allows.
      stop = e.what();
    }
    total += tLineSearches;
    spdlog::debug("rho {:9.2e}: L-BFGS-B attempt ended after {} iterations at P = {:.10e}{}", penalty.rho,
                  tLineSearches, penalty.bestValue, stop.empty() ? "" : " (" + stop + ")");
    const bool progressed = std::isinf(before) ? std::isfinite(penalty.bestValue)
                                               : penalty.bestValue < before - 1e-12 * std::abs(before);
    if (stop.empty() || !progressed || total >= maxIterations || !std::isfinite(penalty.bestValue) ||
        interruptionRequested())
      return stop;
    x = penalty.best;
  }
}

}  // namespace

void LbfgsPenaltySolver::validate() const {
  if (!(initial_penalty > 0) || !std::isfinite(initial_penalty))
    throw initial_penalty.error("expected a positive finite number");
  if (!(penalty_growth > 1) || !std::isfinite(penalty_growth)) throw penalty_growth.error("expected a number > 1");
  if (!(max_penalty >= initial_penalty) || !std::isfinite(max_penalty))
    throw max_penalty.error("expected a finite number >= initial_penalty");
  if (!(constraint_tolerance > 0)) throw constraint_tolerance.error("expected a positive number");
  if (!(tolerance > 0)) throw tolerance.error("expected a positive number");
  if (max_iterations < 1) throw max_iterations.error("expected a positive integer");
  if (memory < 1) throw memory.error("expected a positive integer");
}

SolverResult LbfgsPenaltySolver::solve(NonlinearProgram& program) {
  validate();
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

  Eigen::VectorXd lb, ub;
  program.variableBounds(lb, ub);
  for (int i = 0; i < lb.size(); ++i) {
    lb[i] = asBound(lb[i]);
    ub[i] = asBound(ub[i]);
  }
  Eigen::VectorXd x = program.initialGuess().cwiseMax(lb).cwiseMin(ub);

  LBFGSpp::LBFGSBParam<double> param;
  param.m = memory;
  param.epsilon = tolerance;
  param.epsilon_rel = tolerance;
  param.past = 10;
  param.delta = tolerance;
  Lbfgsb lbfgs(param);

  PenaltyFunction penalty(program);
  SolverResult result;
  double rho = initial_penalty;
  int total = 0;
  Eigen::VectorXd gradient(x.size());
  for (;;) {
    penalty.rho = rho;
    penalty.resetBest();
    const std::string stop = minimizeRound(lbfgs, param, penalty, lb, ub, max_iterations, x, total);
    if (interruptionRequested()) {
      result.status = "Interrupted";
      result.interrupted = true;
      if (std::isfinite(penalty.bestValue)) x = penalty.best;
      break;
    }
    if (!std::isfinite(penalty.bestValue)) {
      result.status = "Invalid_Number_Detected";
      break;
    }
    x = penalty.best;
    penalty(x, gradient);  // P's gradient at the round's point, for the record
    const double violation = penalty.maxViolation(x);
    IterationRecord record;
    record.iteration = total;
    record.objective = program.objective(x);
    record.primalInfeasibility = violation;
    record.dualInfeasibility = projectedGradientNorm(x, gradient, lb, ub);
    record.elapsedSeconds = elapsed();
    result.history.push_back(record);
    spdlog::info("rho {:9.2e}  iter {:6d}  objective {:14.8e}  infeasibility {:9.2e}  |proj grad P| {:9.2e}  {:8.3f} s{}",
                 rho, total, record.objective, violation, record.dualInfeasibility, record.elapsedSeconds,
                 stop.empty() ? "" : "  (line search: " + stop + ")");
    if (violation <= constraint_tolerance) {
      result.status = "Solve_Succeeded";
      result.success = true;
      break;
    }
    if (total >= max_iterations) {
      result.status = "Maximum_Iterations_Exceeded";
      break;
    }
    if (rho * penalty_growth > max_penalty) {
      result.status = "Maximum_Penalty_Exceeded";
      break;
    }
    rho *= penalty_growth;
  }
  result.x = penalty.bestValue < kInf ? x : program.initialGuess();
  result.iterations = total;
  result.seconds = elapsed();
  result.objective = program.objective(result.x);
  result.primalInfeasibility = penalty.maxViolation(result.x);
  result.constraintTolerance = constraint_tolerance;
  if (!result.success)
    result.whatToTry = {"an interior-point solver: <IpoptSolver> holds the constraints as constraints, not as "
                        "penalties"};
  return result;
}

}  // namespace spacetime
