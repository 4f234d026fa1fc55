#pragma once
/// @file Error control: the mesh refined until the physical law holds between the points.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "Core/Component/Component.h"
#include "Core/Model/Model.h"
#include "Core/Problem/Solver.h"
#include "Core/Problem/SpacetimeProblem.h"
#include "Core/Verification/SolutionMotion.h"

namespace spacetime {

class TrajectoryParameterization;

/// One solve of a refinement: the mesh it ran on and the error it left.
struct RefinementRound {
  int intervals = 0;
  /// The largest interval residual and kinematic defect, shares of the scale (refinementScale());
  /// NaN for a failed solve.
  double maxResidual = 0, maxDefect = 0;
  int iterations = 0;
  double seconds = 0;
  std::string status;  ///< the solver's
  double objective = 0;  ///< the round's optimum (its change between rounds shows convergence)
};

/// A refinement's rounds (the first is the solve on the given mesh) and why it stopped:
/// "converged", "max_rounds", "max_intervals", "solve_failed" or "interrupted" (the last
/// round's re-solve failed or was interrupted by Ctrl-C; its solution is not the one kept).
struct RefinementOutcome {
  std::vector<RefinementRound> rounds;
  std::string status;
  /// The kept solution's mesh (knot times, s) and its errors per interval, shares of the scale.
  std::vector<double> knots, residuals, defects;
};

/// What a refinement needs of the tool: a problem over the parameterization as it is now, a
/// solve, and the parameterization's motion at a solution.
struct RefinementSteps {
  std::function<std::unique_ptr<SpacetimeProblem>()> build;
  std::function<SolverResult(SpacetimeProblem&)> solve;
  std::function<SolutionMotion(SpacetimeProblem&, const Eigen::VectorXd& x, const Trajectory& solution)> motion;
};

/// Refines a collocation mesh until the physical law holds between its points to a tolerance
/// (defect control: Kierzenka and Shampine 2001, "A BVP solver based on residual control and
/// the MATLAB PSE", ACM TOMS 27(3); h-refinement as in Patterson, Hager and Rao 2015, "A ph mesh
/// refinement method for optimal control", Optim. Control Appl. Meth. 36(4), without their
/// p-increase: our schemes have one degree).
///
/// The error of an interval is measured at `kSamplesPerInterval` points inside it, as two
/// generalized forces (intervalErrors()), each a share of the scale (refinementScale(): the
/// model's weight M |g|, or without gravity the solution's largest actuated generalized force):
/// - the residual: the largest force on an unactuated coordinate, which nothing supplies;
/// - the kinematic defect: M(q) (q'' - d q'/dt), the force by which the accelerations the law
///   was evaluated at differ from the speeds' own rate of change (the collocation schemes carry
///   them as separate polynomials, which agree only at the points). It is what a fully actuated
///   problem (the sliding mass, Bryson-Denham) has for an error between the points.
/// After each solve SpacetimeTool splits in two every interval above either tolerance, rebuilds
/// the problem on the refined mesh, starts it from the previous solution (its motion, speeds,
/// accelerations and forces, and with carry_multipliers its multipliers, carried by time:
/// SpacetimeProblem::setInitialMultipliers) and solves again, until every interval meets both tolerances, the
/// next mesh would exceed max_intervals, max_rounds re-solves have run, or a re-solve fails
/// (then the last successful solution is kept). With refine_switches, an interval inside which a
/// bound on the controls turns on or off (switchingIntervals()) is split too, until the objective
/// changes between two rounds by at most objective_tolerance of itself: the switch time of a
/// bang-bang control is then resolved to the mesh's size. A failed first solve is not refined. The phase
/// boundaries stay knots. Needs a parameterization whose mesh can be refined
/// (HermiteSimpsonCollocation, TrapezoidalCollocation).
class MeshRefinement : public ComponentOfKind<MeshRefinement> {
 public:
  static constexpr const char* kKind = "MeshRefinement";
  std::string typeName() const override { return "MeshRefinement"; }

  Property<double> residual_tolerance{
      this, "residual_tolerance", 1e-3,
      "Largest unactuated generalized force allowed between the points, as a share of the model's weight M g "
      "(without gravity: of the solution's largest actuated generalized force)."};
  /// Looser than the residual's by default: the defect is 2/3 of the accelerations' departure
  /// from linear inside an interval, and its integral over the interval is zero (the defects hold
  /// Simpson's rule), so it moves the motion by O(h) of itself without accumulating; 1% is what
  /// the verifier's backward error allows.
  Property<double> defect_tolerance{
      this, "defect_tolerance", 1e-2,
      "Largest kinematic defect allowed between the points, the generalized force M(q) (q'' - d q'/dt), as a share "
      "of the same scale as residual_tolerance."};
  /// A bang-bang control switches inside an interval with no error between the points (a linear
  /// ramp between the bounds is a consistent motion), so its interval is found by the bounds'
  /// activity instead, and split until the optimum stops moving.
  Property<bool> refine_switches{
      this, "refine_switches", true,
      "Also split each interval inside which a bound on the generalized forces (GeneralizedForceBounds) changes "
      "between active and inactive (a bang-bang switch), until the objective changes by at most objective_tolerance "
      "between two rounds."};
  Property<double> objective_tolerance{
      this, "objective_tolerance", 1e-6,
      "Relative change of the objective between two rounds below which switch intervals are no longer split."};
  Property<int> max_intervals{this, "max_intervals", 1000, "Refinement stops before a mesh with more intervals."};
  Property<int> max_rounds{this, "max_rounds", 6, "Re-solves on refined meshes at most (0: only measure the error)."};
  /// The multipliers are what the previous solution knows beyond its motion: started from them,
  /// the Luxo setups' re-solves take about a quarter fewer iterations (Tests/Benchmarks/RESULTS.md).
  Property<bool> carry_multipliers{
      this, "carry_multipliers", true,
      "Start each re-solve from the previous solution's multipliers too, carried to the refined mesh by time, "
      "where the solver takes them (IpoptSolver: warm_start_init_point); false: the solver estimates its own."};

  void validate() const override;

  /// Refines from `problem`, already solved (`solved`, its result), over `parameterization`,
  /// which it splits. Returns the problem of the kept solution and leaves its result in `solved`;
  /// `outcome` gets the rounds. `label` names the setup in the progress lines. Throws Error
  /// when the parameterization cannot be refined or a step throws.
  std::unique_ptr<SpacetimeProblem> refine(const Model& model, TrajectoryParameterization& parameterization,
                                           std::unique_ptr<SpacetimeProblem> problem, SolverResult& solved,
                                           const RefinementSteps& steps, RefinementOutcome& outcome,
                                           const std::string& label) const;

  /// Points inside each interval at which the errors are sampled, at fractions 1/9 .. 8/9.
  static constexpr int kSamplesPerInterval = 8;
};

/// The errors of a motion per mesh interval, in N or N m.
struct IntervalErrors {
  std::vector<double> residual;  ///< the largest |generalized force| on an unactuated coordinate
  std::vector<double> defect;    ///< the largest |M(q) (q'' - d q'/dt)| entry
  double largestActuatedForce = 0;  ///< the largest |generalized force| on an actuated coordinate
};

/// Per interval [knotTimes[k], knotTimes[k + 1]], the errors of `motion` at
/// MeshRefinement::kSamplesPerInterval points inside it (at fractions 1/9 .. 8/9). d q'/dt is
/// the central difference of the speeds over a ninth of a step on either side, exact for the
/// schemes' speeds (at most quadratic inside an interval). Throws Error if the motion throws.
IntervalErrors intervalErrors(const Model& model, const SolutionMotion& motion, const std::vector<double>& knotTimes);

/// The force the errors are shares of: the model's weight M |g| (residualScale()), or without
/// gravity the largest actuated generalized force (1 N if that is zero too).
double refinementScale(const Model& model, const IntervalErrors& errors);

/// The intervals [knotTimes[k], knotTimes[k + 1]] (s) inside which some bound on the controls
/// changes its activity: its rows there (ControlBoundRow, the knots included) are not all at the
/// same bound, or not all off it. In order.
std::vector<int> switchingIntervals(const std::vector<ControlBoundRow>& rows, const std::vector<double>& knotTimes);

/// The intervals whose residual or defect exceeds its tolerance, in order.
std::vector<int> intervalsAbove(const std::vector<double>& residuals, double residualTolerance,
                                const std::vector<double>& defects, double defectTolerance);

}  // namespace spacetime
