#pragma once
#include "Core/Problem/Solver.h"
#include "Plugins/Solvers/IpoptOptions.h"

namespace spacetime {

/// Interior-point NLP solver (Waechter and Biegler 2006, "On the implementation of an
/// interior-point filter line-search algorithm for large-scale nonlinear programming", Math.
/// Prog. 106) through Ipopt, with the problem's exact sparse constraint Jacobian and gradient.
///
/// Options are checked before the solve (validate(), called right after reading): Debian's Ipopt
/// has MUMPS only, and asking it for another of its linear solvers fails or aborts the process
/// (stack.md), so that is an InputError here. Any other Ipopt option goes in `options`, checked
/// against Ipopt's own registry (name, type, bounds, listed values).
///
/// Linear solver: `mumps` (the default), Ipopt's MUMPS, or `ldlt`, spacetime's SparseLdlt (AMD
/// ordering, LDL^T without pivoting on the quasi-definite regularized KKT matrix, iterative
/// refinement; see SparseLdlt.h), which Ipopt calls through its MA27 entry points
/// (IpoptSparseLdlt.h). Measured over the shipped setups, mumps with the exact Hessian is the one
/// combination that succeeds on all of them; ldlt is two to three times faster where it succeeds,
/// but on the contact setups its steps lose accuracy without pivoting and Ipopt stalls at an
/// acceptable level (Tests/Benchmarks/RESULTS.md). So ldlt is opt-in, and `retry_with_mumps`
/// solves again with mumps after such a stall. With ldlt,
/// Ipopt's fast_step_computation is on: SparseLdlt refines every solve against the matrix it was
/// given (to 1e-14 relative), so Ipopt's own residual of each step and its forced refinement step
/// would repeat that work; `<options>` may turn it off.
///
/// Inertia correction (Waechter and Biegler 2006, section 3.1, Algorithm IC): when the KKT
/// matrix has the wrong inertia, Ipopt adds delta_w I to the Hessian and factorizes again. By
/// default it starts every iteration with delta_w = 0, so each iteration that needs a
/// regularization pays for at least two factorizations; on a spacetime problem that is most of
/// the iterations before the end game. Only for a Hessian it has found structurally singular
/// does Ipopt start from the last delta_w times perturb_dec_fact (1/3) instead.
/// `inertia_correction` from_last (the default) asks for that mode the one way Ipopt 3.11
/// offers: the program Ipopt sees has one extra free variable that enters neither objective nor
/// constraints, so its Hessian row is structurally zero; Ipopt finds the KKT matrix singular in
/// its first three iterations (a few extra factorizations, once) and from then on regularizes
/// from the start, which saves factorizations at the same optima (Tests/Benchmarks/RESULTS.md). The extra variable keeps the value 0, its step is always 0, and
/// it is dropped from the solution. Not with the limited-memory Hessian (never singular) nor
/// under Ipopt's derivative checker (which sees the program's variables).
///
/// Warm starts: when the program startsNearSolution() (a mesh refinement's re-solve from the
/// previous solution), Ipopt starts its barrier at mu_init 1e-4 with bound_push and bound_frac
/// 1e-6, since the guess is already near the end of the barrier's path; `options` may override
/// each. When the program also gives multipliers to start from (initialMultipliers(): the
/// previous solution's, carried to the refined mesh), Ipopt starts from them
/// (warm_start_init_point yes; its bound multipliers at least warm_start_mult_bound_push, Ipopt's
/// 1e-3, which measured better than 1e-6) instead of estimating them by least squares; the
/// result carries the final multipliers (SolverResult::lambda, zL, zU).
///
/// Objective scaling: Ipopt's barrier parameter (mu_init 0.1), its Hessian regularization and its
/// tolerances are absolute, sized for an objective of order one or more against constraints of
/// order one. The law's rows measure forces in newtons, of the order of the weight M g; an
/// objective far below that (a torque-normalized effort of a walk: 0.5 at the guess, 0.14 at the
/// optimum, against 736 N) leaves the line search's filter weighing feasibility alone, the
/// barrier and the regularization large against the objective's curvature, and the solve
/// creeping toward its optimum for hundreds of iterations. So by default the objective Ipopt sees
/// is scaled up to the weight at the first solve's start (by M g / f(x0) when that is at least
/// 100, at most 1e4), once per solver, so that a run's later solves see the same problem. Ipopt's
/// tol and acceptable_tol are scaled by the same factor, so that `tolerance` keeps its meaning for
/// the problem as stated (without that, the refined walk's re-solves stalled at the optimum with
/// a dual infeasibility of 1e-8 to 5e-8 against the factor's 1488 times stricter stop). Within
/// a factor 100 of the weight (the range Ipopt's own gradient-based scaling also leaves alone, its
/// nlp_scaling_max_gradient), or above it, the objective is left to Ipopt: there a factor does not
/// speed the solve, but it does move the path, and on the Luxo setups, which have several local
/// optima, a factor of 1.2 led a variant to another optimum (Tests/Benchmarks/RESULTS.md).
///
/// Output: by default (print_level 0) one compact progress line per iteration (iteration,
/// objective, largest constraint violation, dual infeasibility, elapsed seconds) at log level
/// info, from Ipopt's intermediate callback; print_level > 0 brings Ipopt's own output back.
///
/// Throws InputError from validate() for a bad property or option (located at its element);
/// solve() never throws for a solve that fails (the result says success = false).
class IpoptSolver : public Solver {
 public:
  std::string typeName() const override { return "IpoptSolver"; }
  Property<int> max_iterations{this, "max_iterations", 1000, "Ipopt's max_iter."};
  Property<double> tolerance{this, "tolerance", 1e-8, "Ipopt's tol: relative convergence tolerance."};
  Property<double> constraint_tolerance{this, "constraint_tolerance", 1e-8,
                                        "Ipopt's constr_viol_tol: largest constraint violation accepted."};
  Property<std::string> hessian_approximation{
      this, "hessian_approximation", "exact",
      "exact (the problem's Hessian of the Lagrangian, with inverse dynamics' curvature), gauss-newton "
      "(without it) or limited-memory (Ipopt's L-BFGS)."};
  Property<std::string> linear_solver{
      this, "linear_solver", "mumps",
      "The KKT systems' solver: mumps (Ipopt's MUMPS, with pivoting: succeeds on every shipped setup) or "
      "ldlt (SparseLdlt: AMD-ordered LDL^T without pivoting, two to three times faster where it succeeds; "
      "see retry_with_mumps and the class notes)."};
  Property<bool> retry_with_mumps{
      this, "retry_with_mumps", true,
      "With ldlt: after a solve that stalls or fails in a way inaccurate steps can cause, solve again from "
      "the same start with mumps, and use mumps for this solver's later solves (mesh continuation, "
      "refinement rounds); the result's notes say so."};
  Property<std::string> inertia_correction{
      this, "inertia_correction", "from_last",
      "How each iteration's first factorization is regularized: from_last (the last iteration's Hessian "
      "regularization times perturb_dec_fact, Ipopt's mode for a structurally degenerate Hessian) or "
      "unregularized (Ipopt's default: first without, then again with regularization when the "
      "inertia is wrong). See the class notes."};
  Property<bool> scale_objective{
      this, "scale_objective", true,
      "An objective more than 100 times smaller at the start of this solver's first solve than the program's force "
      "scale (the model's weight M g) is multiplied, as Ipopt sees it, by their ratio (at most 1e4; Ipopt's "
      "obj_scaling_factor, with tol and acceptable_tol scaled alike), in that "
      "solve and in this solver's later ones (mesh continuation, refinement rounds); reported values stay unscaled. "
      "See the class notes. false, or an obj_scaling_factor in `options`: Ipopt's own scaling only (and that factor)."};
  Property<int> print_level{this, "print_level", 0,
                            "Ipopt's own output, 0-12 (0: only spacetime's progress lines)."};
  Property<std::string> derivative_test{this, "derivative_test", "none",
                                        "Ipopt's derivative_test: none or first-order."};
  PathProperty output_file{this, "output_file", "",
                           "Ipopt's output_file: Ipopt's own output, at file_print_level, to this file "
                           "(relative to the setup file; its folder is created); empty: none."};
  Property<int> file_print_level{this, "file_print_level", 5,
                                 "Ipopt's file_print_level, 0-12: how much of Ipopt's output goes to output_file "
                                 "(5: iterations and the derivative checker's report)."};

  IpoptOptionList options{this, "options",
                           "Any other Ipopt option, as <option name=\"mu_strategy\" value=\"adaptive\"/> "
                           "children; names, types and values are checked against Ipopt's registered options "
                           "before the solve (options the properties above set are refused here)."};

  void validate() const override;
  SolverResult solve(NonlinearProgram& program) override;

 private:
  /// One Ipopt solve with `linearSolver` (ldlt or mumps); `status` gets Ipopt's
  /// ApplicationReturnStatus.
  SolverResult solveWith(NonlinearProgram& program, const std::string& linearSolver, int& status);
  /// scale_objective's factor, fixed at the first solve, and Ipopt's options for it; false when
  /// Ipopt rejects one.
  bool setObjectiveScaling(NonlinearProgram& program, Ipopt::OptionsList& ipoptOptions);
  /// After a solve with `linearSolver` that ended with ApplicationReturnStatus `status`: this
  /// solver's options worth changing, one sentence each.
  std::vector<std::string> optionsWorthTrying(int status, const std::string& linearSolver) const;
  bool ldltFailedBefore_ = false;  // ldlt did not succeed on an earlier solve: use mumps
  /// The objective's factor (scale_objective), fixed by the first solve; 0 before it.
  double objectiveScale_ = 0;
  std::string objectiveScaleNote_;  // the result's note when objectiveScale_ != 1
};

}  // namespace spacetime
