#include "Core/Tool/MeshRefinement.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <spdlog/spdlog.h>

#include "Core/Common/Error.h"
#include "Core/Common/InputLimits.h"
#include "Core/Common/Text.h"
#include "Core/Problem/SpacetimeProblem.h"
#include "Core/Problem/TrajectoryParameterization.h"
#include "Core/Trajectory/SolutionColumns.h"
#include "Core/Verification/PhysicalSoundness.h"

namespace spacetime {

void MeshRefinement::validate() const {
  if (!(residual_tolerance > 0) || !std::isfinite(residual_tolerance.get()))
    throw residual_tolerance.error("expected a positive share of the weight, got " + formatDouble(residual_tolerance));
  if (!(defect_tolerance > 0) || !std::isfinite(defect_tolerance.get()))
    throw defect_tolerance.error("expected a positive share of the weight, got " + formatDouble(defect_tolerance));
  if (max_intervals < 1) throw max_intervals.error("expected at least 1, got " + std::to_string(max_intervals));
  if (max_intervals > inputLimits().intervals)
    throw max_intervals.error(std::to_string(max_intervals) + " intervals, " +
                              limitText(inputLimits().intervals, "intervals", "intervals"));
  if (max_rounds < 0) throw max_rounds.error("expected 0 or more, got " + std::to_string(max_rounds));
  if (!(objective_tolerance > 0) || !std::isfinite(objective_tolerance.get()))
    throw objective_tolerance.error("expected a positive relative change, got " + formatDouble(objective_tolerance));
}

namespace {

/// The interval errors of a solution as shares of the scale, over its mesh `knots` in seconds.
IntervalErrors shareErrors(const Model& model, const TrajectoryParameterization& parameterization,
                           const SolutionMotion& motion, std::vector<double>& knots) {
  knots = parameterization.meshKnots();
  const double t0 = motion.initialTime, D = motion.finalTime - motion.initialTime;
  for (double& s : knots) s = t0 + s * D;
  IntervalErrors errors = intervalErrors(model, motion, knots);
  const double scale = refinementScale(model, errors);
  for (double& e : errors.residual) e /= scale;
  for (double& e : errors.defect) e /= scale;
  return errors;
}

double largest(const std::vector<double>& v) { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); }

/// The motion a table of samples holds at its own rows (q, q', q'' columns; a boundary's
/// Before row found by rowTimeOnSide): exact there, which is all a refined mesh's fit asks.
TimedMotion sampledMotion(const Trajectory& samples, const Model& model) {
  const int n = model.numCoordinates();
  std::vector<int> columns;
  for (const char* what : {"/value", "/speed", "/accel"})
    for (const CoordinateInfo& c : model.coordinates()) columns.push_back(samples.columnIndex(c.path + what));
  return [&samples, columns, n](double t, Side side, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) {
    const double at = rowTimeOnSide(samples, t, side);
    Eigen::VectorXd* out[3] = {&q, &qd, &qdd};
    for (int c = 0; c < 3; ++c) {
      out[c]->resize(n);
      for (int i = 0; i < n; ++i) (*out[c])[i] = samples.interpolate(columns[c * n + i], at);
    }
  };
}

/// The intervals of `knots` (s) inside which a bound on the controls changes its activity at x. A
/// bound counts as active within 0.1% of itself: the barrier keeps the points next to a switch,
/// whose multipliers are small, further from it than the rest of the arc.
std::vector<int> switchesInside(SpacetimeProblem& problem, const Eigen::VectorXd& x, const std::vector<double>& knots) {
  return switchingIntervals(problem.controlBoundRows(x, 1e-3), knots);
}

/// The progress line of a finished round.
void logRound(const std::string& label, int round, const RefinementRound& r, double residualTolerance,
              double defectTolerance) {
  spdlog::info("{}: mesh refinement round {}: {} intervals, largest residual {:.3g}% and kinematic defect {:.3g}% "
               "(tolerances {:.3g}%, {:.3g}%), objective {:.10g}, {} iterations, {:.2f} s",
               label, round, r.intervals, 100 * r.maxResidual, 100 * r.maxDefect, 100 * residualTolerance,
               100 * defectTolerance, r.objective, r.iterations, r.seconds);
}

/// Whether the objective changed by at most `tolerance` of itself between the last two rounds.
bool objectiveSettled(const std::vector<RefinementRound>& rounds, double tolerance) {
  if (rounds.size() < 2) return false;
  const double now = rounds.back().objective, before = rounds[rounds.size() - 2].objective;
  return std::abs(now - before) <= tolerance * std::max(std::abs(now), std::abs(before));
}

/// The mesh of `intervals` and the split passes `applied`, as it was when they were applied.
void restore(TrajectoryParameterization& parameterization, int intervals, const std::vector<std::vector<int>>& applied) {
  parameterization.setMeshSize(intervals);
  for (const auto& pass : applied) parameterization.splitIntervals(pass);
}

/// The kept solution's mesh (its own size and the passes applied to it) and the next pass.
struct MeshSplits {
  int ownMesh;
  const std::vector<std::vector<int>>& applied;
  const std::vector<int>& next;
};

/// The problem on the refined mesh, started from the kept solution evaluated exactly at its
/// points, and with `multipliers` from that solution's multipliers carried over. Split to find
/// the points, back to the kept mesh to evaluate (its problem is valid again there), split again
/// to build.
std::unique_ptr<SpacetimeProblem> startRefined(const Model& model, TrajectoryParameterization& parameterization,
                                               const MeshSplits& mesh, SpacetimeProblem& kept,
                                               const SolverResult& solved, const RefinementSteps& steps,
                                               bool multipliers) {
  const bool carry = multipliers && solved.lambda.size() == kept.numConstraints() &&
                     solved.zL.size() == kept.numVariables() && solved.zU.size() == kept.numVariables();
  const MultiplierSamples carried = carry ? kept.multiplierSamples(solved.lambda, solved.zL, solved.zU)
                                          : MultiplierSamples{};
  parameterization.splitIntervals(mesh.next);
  const std::vector<double> points = parameterization.evaluationTimes();
  restore(parameterization, mesh.ownMesh, mesh.applied);
  const Trajectory samples = kept.solutionAt(solved.x, points);
  parameterization.splitIntervals(mesh.next);
  std::unique_ptr<SpacetimeProblem> refined = steps.build();
  refined->setInitialGuess(refined->guessFromMotion(sampledMotion(samples, model), samples), true);
  if (carry) refined->setInitialMultipliers(carried);
  return refined;
}

}  // namespace

std::unique_ptr<SpacetimeProblem> MeshRefinement::refine(const Model& model, TrajectoryParameterization& parameterization,
                                                         std::unique_ptr<SpacetimeProblem> problem, SolverResult& solved,
                                                         const RefinementSteps& steps, RefinementOutcome& outcome,
                                                         const std::string& label) const {
  if (!parameterization.supportsMeshRefinement())
    throw Error(parameterization.typeName() + " '" + parameterization.name() + "' has no mesh refinement");
  const int ownMesh = parameterization.meshSize();
  std::vector<std::vector<int>> applied;  // the rounds' splits of the kept solution's mesh
  for (int round = 0;; ++round) {
    const Trajectory solution = problem->solution(solved.x);
    std::vector<double> knots;
    IntervalErrors errors = shareErrors(model, parameterization, steps.motion(*problem, solved.x, solution), knots);
    outcome.knots = knots;  // the kept solution's, whatever comes next
    outcome.residuals = errors.residual;
    outcome.defects = errors.defect;
    const std::vector<int> switches = refine_switches ? switchesInside(*problem, solved.x, knots) : std::vector<int>{};
    // A bang-bang control jumps at its switch, which the defect measures there whatever the
    // interval's size: the objective's settling judges those intervals instead.
    for (int k : switches) errors.defect[k] = 0;
    const double residual = largest(errors.residual), defect = largest(errors.defect);
    const int intervals = static_cast<int>(errors.residual.size());
    outcome.rounds.push_back(
        {intervals, residual, defect, solved.iterations, solved.seconds, solved.status, solved.objective});
    logRound(label, round, outcome.rounds.back(), residual_tolerance, defect_tolerance);
    const bool switchesResolved = switches.empty() || objectiveSettled(outcome.rounds, objective_tolerance);
    if (!switchesResolved)
      spdlog::info("{}: mesh refinement: a bound on the controls switches inside {} of the intervals", label,
                   switches.size());
    if (residual <= residual_tolerance && defect <= defect_tolerance && switchesResolved) {
      outcome.status = "converged";
      return problem;
    }
    if (round == max_rounds) {
      outcome.status = "max_rounds";
      return problem;
    }
    // Halved once per round: the residual of a smooth motion falls 4 to 8 times with each halving,
    // and a smaller change keeps the re-solve near the previous solution.
    std::vector<int> split = intervalsAbove(errors.residual, residual_tolerance, errors.defect, defect_tolerance);
    if (!switchesResolved) split.insert(split.end(), switches.begin(), switches.end());
    std::sort(split.begin(), split.end());
    split.erase(std::unique(split.begin(), split.end()), split.end());
    const int next = intervals + static_cast<int>(split.size());
    if (next > max_intervals) {
      spdlog::info("{}: mesh refinement stops: the next mesh would have {} intervals, above max_intervals {}", label,
                   next, max_intervals.get());
      outcome.status = "max_intervals";
      return problem;
    }
    std::unique_ptr<SpacetimeProblem> refined =
        startRefined(model, parameterization, {ownMesh, applied, split}, *problem, solved, steps, carry_multipliers);
    SolverResult result = steps.solve(*refined);
    if (!result.success) {
      outcome.rounds.push_back(
          {next, std::nan(""), std::nan(""), result.iterations, result.seconds, result.status,
           result.objective});  // not measured
      spdlog::warn("{}: mesh refinement: the solve on {} intervals ended {}; keeping the solution on {} intervals",
                   label, next, result.status, intervals);
      outcome.status = result.interrupted ? "interrupted" : "solve_failed";
      // The kept solution's problem, built again on its mesh: building the refined one re-bound
      // the components (and the tool's own law) to that mesh, so the old one's bindings are gone.
      restore(parameterization, ownMesh, applied);
      problem.reset();
      std::unique_ptr<SpacetimeProblem> kept = steps.build();
      kept->setInitialGuess(solved.x);
      return kept;
    }
    applied.push_back(split);
    problem = std::move(refined);
    solved = std::move(result);
  }
}

IntervalErrors intervalErrors(const Model& model, const SolutionMotion& motion, const std::vector<double>& knotTimes) {
  const int intervals = knotTimes.size() > 1 ? static_cast<int>(knotTimes.size()) - 1 : 0;
  IntervalErrors out;
  out.residual.assign(intervals, 0.0);
  out.defect.assign(intervals, 0.0);
  auto data = model.createData();
  MotionSample sample, before, after;
  Eigen::VectorXd rate, needed;
  const int m = MeshRefinement::kSamplesPerInterval;
  for (int k = 0; k < intervals; ++k) {
    const double h = knotTimes[k + 1] - knotTimes[k], step = h / (m + 1) / 9;
    for (int j = 1; j <= m; ++j) {
      const double t = knotTimes[k] + h * j / (m + 1);
      motion.evaluate(t, Side::Either, sample);
      motion.evaluate(t - step, Side::Either, before);
      motion.evaluate(t + step, Side::Either, after);
      rate = (after.qd - before.qd) / (2 * step);
      // Inverse dynamics is affine in q'': the difference is M(q) (d q'/dt - q'').
      model.inverseDynamics(*data, sample.q, sample.qd, rate, sample.markerForces, needed);
      for (int i = 0; i < model.numCoordinates(); ++i) {
        const double tau = std::abs(sample.tau[i]);
        if (model.coordinates()[i].actuated) out.largestActuatedForce = std::max(out.largestActuatedForce, tau);
        else out.residual[k] = std::max(out.residual[k], tau);
        out.defect[k] = std::max(out.defect[k], std::abs(needed[i] - sample.tau[i]));
      }
    }
  }
  return out;
}

double refinementScale(const Model& model, const IntervalErrors& errors) {
  if (model.gravity().norm() > 0) return residualScale(model);
  return errors.largestActuatedForce > 0 ? errors.largestActuatedForce : 1.0;
}

std::vector<int> switchingIntervals(const std::vector<ControlBoundRow>& rows, const std::vector<double>& knotTimes) {
  std::vector<int> out;
  // A point on a knot belongs to both its intervals, whichever way its time was rounded.
  const double slack = knotTimes.empty() ? 0 : 1e-9 * std::max(1.0, std::abs(knotTimes.back()));
  for (int k = 0; k + 1 < static_cast<int>(knotTimes.size()); ++k) {
    // Per bound row (constraint, row), the activity at its first point inside the interval.
    std::map<std::pair<const Constraint*, int>, int> first;
    bool switches = false;
    for (const ControlBoundRow& r : rows) {
      if (r.time < knotTimes[k] - slack || r.time > knotTimes[k + 1] + slack) continue;
      const auto [it, inserted] = first.emplace(std::make_pair(r.constraint, r.row), r.activity);
      if (!inserted && it->second != r.activity) switches = true;
    }
    if (switches) out.push_back(k);
  }
  return out;
}

std::vector<int> intervalsAbove(const std::vector<double>& residuals, double residualTolerance,
                                const std::vector<double>& defects, double defectTolerance) {
  std::vector<int> out;
  for (int k = 0; k < static_cast<int>(residuals.size()); ++k)
    if (residuals[k] > residualTolerance || defects[k] > defectTolerance) out.push_back(k);
  return out;
}

}  // namespace spacetime
