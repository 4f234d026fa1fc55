#pragma once
/// @file Error control: the mesh refined until the physical law holds between the points.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "Core/Component/Component.h"
#include "Core/Model/Model.h"
#include "Core/Problem/Solver.h"
#include "Core/Verification/SolutionMotion.h"

namespace spacetime {

class SpacetimeProblem;
class TrajectoryParameterization;

/// One solve of a refinement: the mesh it ran on and the error it left.
struct RefinementRound {
  int intervals = 0;
  double maxResidual = 0;  ///< the largest interval error, a share of residualScale(); NaN for a failed solve
  int iterations = 0;
  double seconds = 0;
  std::string status;  ///< the solver's
};

/// A refinement's rounds (the first is the solve on the given mesh) and why it stopped:
/// "converged", "max_rounds", "max_intervals", "solve_failed" (the last round's re-solve; its
/// solution is not the one kept) or "no_unactuated_coordinates".
struct RefinementOutcome {
  std::vector<RefinementRound> rounds;
  std::string status;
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
/// The error of an interval is its backward error: the largest generalized force on an
/// unactuated coordinate (the force nothing supplies, which would make the motion exact) at
/// `kSamplesPerInterval` points inside it, as a share of the model's weight M |g| (of 1 N
/// without gravity). After each solve SpacetimeTool splits every interval above
/// residual_tolerance in two, rebuilds the problem on the refined mesh, starts it from the previous solution (its motion, speeds, accelerations and
/// forces) and solves again, until every interval meets the tolerance, the next mesh would
/// exceed max_intervals, max_rounds re-solves have run, or a re-solve fails (then the last
/// successful solution is kept). A failed first solve is not refined. The phase boundaries stay knots. Needs a parameterization whose
/// mesh can be refined (HermiteSimpsonCollocation, TrapezoidalCollocation). A model without
/// unactuated coordinates has no residual: nothing is refined.
class MeshRefinement : public ComponentOfKind<MeshRefinement> {
 public:
  static constexpr const char* kKind = "MeshRefinement";
  std::string typeName() const override { return "MeshRefinement"; }

  Property<double> residual_tolerance{
      this, "residual_tolerance", 1e-3,
      "Largest unactuated generalized force allowed between the points, as a share of the model's weight M g "
      "(of 1 N without gravity)."};
  Property<int> max_intervals{this, "max_intervals", 1000, "Refinement stops before a mesh with more intervals."};
  Property<int> max_rounds{this, "max_rounds", 6, "Re-solves on refined meshes at most (0: only measure the error)."};

  void validate() const override;

  /// Refines from `problem`, already solved (`solved`, its result), over `parameterization`,
  /// which it splits. Returns the problem of the kept solution and leaves its result in `solved`;
  /// `outcome` gets the rounds. `label` names the setup in the progress lines. Throws Error
  /// when the parameterization cannot be refined or a step throws.
  std::unique_ptr<SpacetimeProblem> refine(const Model& model, TrajectoryParameterization& parameterization,
                                           std::unique_ptr<SpacetimeProblem> problem, SolverResult& solved,
                                           const RefinementSteps& steps, RefinementOutcome& outcome,
                                           const std::string& label) const;

  /// Points inside each interval at which the residual is sampled, at fractions 1/9 .. 8/9.
  static constexpr int kSamplesPerInterval = 8;
};

/// Per interval [knotTimes[k], knotTimes[k + 1]], the largest |generalized force| of `motion` on
/// an unactuated coordinate at MeshRefinement::kSamplesPerInterval points inside it (zero for a
/// model without unactuated coordinates). Throws Error if the motion throws.
std::vector<double> intervalResiduals(const Model& model, const SolutionMotion& motion,
                                      const std::vector<double>& knotTimes);

/// The intervals whose error exceeds the tolerance, in order.
std::vector<int> intervalsAbove(const std::vector<double>& errors, double tolerance);

}  // namespace spacetime
