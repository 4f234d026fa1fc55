#pragma once
#include "Core/Problem/Solver.h"

namespace spacetime {

/// The seed's method, kept as the baseline the benchmark compares Ipopt with: the quadratic
/// penalty method (Nocedal & Wright 2006, "Numerical Optimization", 2nd ed., ch. 17.1,
/// Framework 17.1) with L-BFGS-B (Byrd, Lu, Nocedal & Zhu 1995; LBFGSpp's implementation) as
/// the inner solver. Witkin & Kass 1988 ("Spacetime Constraints") posed the same problem; the
/// seed solved it by this penalty route rather than their SQP.
///
/// Each round minimizes, subject to the variable bounds only (L-BFGS-B keeps them exactly),
///
///     P(x; rho) = f(x) + rho / 2 * sum_i v_i(x)^2,   v_i = g_i - clamp(g_i, gl_i, gu_i)
///
/// (v_i is an equality row's residual or how far an inequality row is outside its bounds), with
/// the analytic gradient grad f + rho * J^T v from the program's objective gradient and sparse
/// Jacobian. Then rho *= penalty_growth until the largest |v_i| is below constraint_tolerance.
/// The minimizer of P is off the constraints by about lambda / rho (lambda: the multipliers), so
/// tight tolerances need large rho and make P ill-conditioned: that is why the method takes many
/// iterations, and why Ipopt is the default.
///
/// Properties:
/// - `initial_penalty` (rho of the first round, > 0), `penalty_growth` (> 1), `max_penalty`:
///   the schedule; exceeding max_penalty before feasibility ends with Maximum_Penalty_Exceeded.
/// - `constraint_tolerance` (> 0): largest constraint violation accepted.
/// - `tolerance` (> 0): a round ends when L-BFGS-B's projected gradient norm of P is at most
///   tolerance * max(1, |x|), or when P changed relatively by less than tolerance over 10
///   iterations.
/// - `max_iterations` (>= 1): L-BFGS iterations over all rounds (Maximum_Iterations_Exceeded).
/// - `memory` (>= 1): correction pairs L-BFGS keeps.
///
/// Result: iterations = total L-BFGS iterations; history = one record per round (iteration: the
/// running total; objective f; primal infeasibility: largest violation; dual infeasibility: the
/// projected gradient norm of P); status Solve_Succeeded (feasible within constraint_tolerance),
/// Maximum_Iterations_Exceeded, Maximum_Penalty_Exceeded, or Invalid_Number_Detected (f or g not
/// finite at the start). validate() throws InputError for a bad property; solve() never throws
/// for a solve that fails.
class LbfgsPenaltySolver : public Solver {
 public:
  std::string typeName() const override { return "LbfgsPenaltySolver"; }
  Property<double> initial_penalty{this, "initial_penalty", 10,
                                   "Penalty weight rho of the first round (> 0)."};
  Property<double> penalty_growth{this, "penalty_growth", 10,
                                  "Factor rho grows by after each round that ends infeasible (> 1)."};
  Property<double> max_penalty{this, "max_penalty", 1e12,
                               "Largest rho tried; beyond it the solve ends Maximum_Penalty_Exceeded."};
  Property<double> constraint_tolerance{this, "constraint_tolerance", 1e-6,
                                        "Largest constraint violation accepted (> 0)."};
  Property<double> tolerance{this, "tolerance", 1e-8,
                             "A round ends at projected gradient norm <= tolerance * max(1, |x|), or a relative "
                             "change of the penalized function below it over 10 iterations (> 0)."};
  Property<int> max_iterations{this, "max_iterations", 100000, "L-BFGS iterations over all rounds (>= 1)."};
  Property<int> memory{this, "memory", 10, "Correction pairs the L-BFGS approximation keeps (>= 1)."};

  void validate() const override;
  SolverResult solve(NonlinearProgram& program) override;
};

}  // namespace spacetime
