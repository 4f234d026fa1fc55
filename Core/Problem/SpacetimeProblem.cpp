#include "Core/Problem/SpacetimeProblem.h"

#include <algorithm>
#include <cmath>

#include "Core/Common/Error.h"
#include "Core/Problem/InitialGuess.h"

namespace spacetime {

SpacetimeProblem::SpacetimeProblem(const Model& model, TrajectoryParameterization& parameterization,
                                   std::vector<Objective*> objectives, std::vector<Constraint*> constraints,
                                   TimeSettings times, const TranscriptionOptions& options)
    : transcription_(model, parameterization, std::move(objectives), std::move(constraints), times, options),
      evaluator_(transcription_),
      objective_(transcription_, evaluator_),
      constraints_(transcription_, evaluator_),
      hessian_(transcription_, evaluator_, constraints_.bindingWorkspaces()),
      initialGuess_(spacetime::generateInitialGuess(transcription_)) {
  if (transcription_.times.freeFinalTime()) constraints_.jacobianStructure(jacobianRows_, jacobianCols_);
}

SpacetimeProblem::~SpacetimeProblem() = default;

double SpacetimeProblem::forceScale() const {
  return transcription_.model.totalMass() * transcription_.model.gravity().norm();
}

void SpacetimeProblem::variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  transcription_.layout.bounds(transcription_.times.settings(), lower, upper);
}

void SpacetimeProblem::constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower.resize(numConstraints());
  upper.resize(numConstraints());
  transcription_.bindings.bounds(lower, upper);
  const LinearRows& linear = transcription_.linear;
  lower.segment(linear.firstRow(), linear.numRows()) = linear.lower();
  upper.segment(linear.firstRow(), linear.numRows()) = linear.upper();
}

double SpacetimeProblem::objective(const Eigen::VectorXd& x) {
  double total = 0;
  for (double value : objective_.terms(x)) total += value;
  return total;
}

std::vector<std::pair<std::string, double>> SpacetimeProblem::objectiveBreakdown(const Eigen::VectorXd& x) {
  const std::vector<double> values = objective_.terms(x);
  std::vector<std::pair<std::string, double>> out;
  for (size_t i = 0; i < transcription_.objectives.size(); ++i)
    out.emplace_back(transcription_.objectives[i]->name(), values[i]);
  return out;
}

void SpacetimeProblem::objectiveGradient(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) {
  objective_.gradient(x, gradient);
}

void SpacetimeProblem::constraints(const Eigen::VectorXd& x, Eigen::VectorXd& values) { constraints_.values(x, values); }

void SpacetimeProblem::jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const {
  constraints_.jacobianStructure(rows, cols);
}

void SpacetimeProblem::jacobianValues(const Eigen::VectorXd& x, Eigen::VectorXd& values) {
  constraints_.jacobianValues(x, values);
}

void SpacetimeProblem::hessianStructure(std::vector<int>& rows, std::vector<int>& cols) const {
  rows = hessian_.pattern().rows();
  cols = hessian_.pattern().cols();
}

void SpacetimeProblem::hessianValues(const Eigen::VectorXd& x, double objectiveFactor,
                                     const Eigen::VectorXd& multipliers, Eigen::VectorXd& values) {
  // A free final time's row differences the whole Lagrangian's gradient, which only the facade
  // assembles (the objective's and the Jacobian's).
  auto lagrangianGradient = [&](const Eigen::VectorXd& at) {
    return weightedLagrangianGradient(at, objectiveFactor, multipliers, jacobianRows_, jacobianCols_);
  };
  hessian_.values(x, objectiveFactor, multipliers, lagrangianGradient, values);
}

Eigen::VectorXd SpacetimeProblem::weightedLagrangianGradient(const Eigen::VectorXd& x, double objectiveFactor,
                                                             const Eigen::VectorXd& multipliers,
                                                             const std::vector<int>& rows,
                                                             const std::vector<int>& cols) {
  Eigen::VectorXd g, jacobian;
  objectiveGradient(x, g);
  g *= objectiveFactor;
  jacobianValues(x, jacobian);
  for (size_t k = 0; k < rows.size(); ++k) g[cols[k]] += multipliers[rows[k]] * jacobian[k];
  return g;
}

ConstraintRowInfo SpacetimeProblem::describeConstraint(int row, const Eigen::VectorXd& x) const {
  const Transcription& t = transcription_;
  const double duration = t.duration(x);
  if (row >= 0 && row < t.bindings.numRows())
    return t.bindings.describeRow(row, [&](int point) { return t.pointTime(point, duration); });
  if (row >= t.linear.firstRow() && row < t.numConstraints()) {
    int ownRow = 0;
    if (const Constraint* c = t.linear.owner(row - t.linear.firstRow(), ownRow))
      return {c->typeName() + " '" + c->name() + "'", "linear row " + std::to_string(ownRow), {}, false};
    const auto d = t.parameterization.describeLinearConstraint(ownRow);
    const auto& coordinates = t.model.coordinates();
    ConstraintRowInfo info{t.parameterization.typeName() + " '" + t.parameterization.name() + "'", d.what, {}, false,
                           true};
    if (d.coordinate >= 0 && d.coordinate < static_cast<int>(coordinates.size()))
      info.quantity += " of " + coordinates[d.coordinate].name;
    if (!std::isnan(d.begin)) info.times = {t.times.pointTime(d.begin, duration)};
    if (!std::isnan(d.begin) && d.end != d.begin) {
      info.times.push_back(t.times.pointTime(d.end, duration));
      info.spansInterval = true;
    }
    return info;
  }
  return {"constraint " + std::to_string(row), "", {}, false};
}

std::vector<ControlBoundRow> SpacetimeProblem::controlBoundRows(const Eigen::VectorXd& x, double tolerance) {
  Eigen::VectorXd values, lower, upper;
  constraints(x, values);
  constraintBounds(lower, upper);
  const Transcription& t = transcription_;
  const int n = t.model.numCoordinates();
  const double duration = t.duration(x);
  std::vector<ControlBoundRow> out;
  PointSparsity sparsity;
  for (const Binding& b : t.bindings.bindings()) {
    if (!b.usesTau) continue;
    b.constraint->sparsity(n, sparsity);
    for (int r = 0; r < b.rows; ++r) {
      const int row = b.firstRow + r;
      if (lower[row] == upper[row] || !sparsity.tau.row(r).any() || sparsity.q.row(r).any() ||
          sparsity.qd.row(r).any() || sparsity.qdd.row(r).any())
        continue;
      auto at = [&](double bound) {
        return std::isfinite(bound) && std::abs(values[row] - bound) <= tolerance * std::max(1.0, std::abs(bound));
      };
      out.push_back({b.constraint, r, t.pointTime(b.point, duration), at(lower[row]) ? -1 : at(upper[row]) ? 1 : 0});
    }
  }
  return out;
}

std::string SpacetimeProblem::variableName(int i) const {
  return transcription_.layout.name(i, transcription_.parameterization);
}

void SpacetimeProblem::setInitialGuess(const Eigen::VectorXd& x, bool nearSolution) {
  if (x.size() != numVariables())
    throw Error("initial guess has " + std::to_string(x.size()) + " variables, the problem " +
                std::to_string(numVariables()));
  initialGuess_ = x;
  guessNearSolution_ = nearSolution;
  initialLambda_.resize(0);
  initialZL_.resize(0);
  initialZU_.resize(0);
}

bool SpacetimeProblem::initialMultipliers(Eigen::VectorXd& lambda, Eigen::VectorXd& zL, Eigen::VectorXd& zU) const {
  if (initialLambda_.size() == 0) return false;
  lambda = initialLambda_;
  zL = initialZL_;
  zU = initialZU_;
  return true;
}

MultiplierSamples SpacetimeProblem::multiplierSamples(const Eigen::VectorXd& lambda, const Eigen::VectorXd& zL,
                                                      const Eigen::VectorXd& zU) const {
  return sampleMultipliers(transcription_, lambda, zL, zU);
}

void SpacetimeProblem::setInitialMultipliers(const MultiplierSamples& previous) {
  Eigen::VectorXd lambda, zL, zU;
  carryMultipliers(transcription_, previous, lambda, zL, zU);
  initialLambda_ = std::move(lambda);
  initialZL_ = std::move(zL);
  initialZU_ = std::move(zU);
}

Eigen::VectorXd SpacetimeProblem::lagrangianGradient(const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                                                     const Eigen::VectorXd& zL, const Eigen::VectorXd& zU) {
  if (x.size() != numVariables() || lambda.size() != numConstraints() || zL.size() != numVariables() ||
      zU.size() != numVariables())
    throw Error("the Lagrangian's gradient needs " + std::to_string(numVariables()) + " variables and " +
                std::to_string(numConstraints()) + " multipliers");
  std::vector<int> rows, cols;
  jacobianStructure(rows, cols);
  return weightedLagrangianGradient(x, 1, lambda, rows, cols) - zL + zU;
}

Eigen::VectorXd SpacetimeProblem::generateInitialGuess() const { return spacetime::generateInitialGuess(transcription_); }

Eigen::VectorXd SpacetimeProblem::guessFromTrajectory(const Trajectory& trajectory) const {
  return spacetime::guessFromTrajectory(transcription_, trajectory);
}

Eigen::VectorXd SpacetimeProblem::guessFromMotion(const TimedMotion& motion, const Trajectory& trajectory) const {
  return spacetime::guessFromMotion(transcription_, motion, trajectory);
}

Trajectory SpacetimeProblem::solution(const Eigen::VectorXd& x) {
  return solutionTrajectory(transcription_, x, evaluator_.callerData());
}

Trajectory SpacetimeProblem::solutionAt(const Eigen::VectorXd& x, const std::vector<double>& normalizedTimes) {
  return solutionTrajectory(transcription_, x, evaluator_.callerData(), normalizedTimes);
}

void SpacetimeProblem::motionAt(const Eigen::VectorXd& x, double t, Side side, Eigen::VectorXd& q,
                                Eigen::VectorXd& qd, Eigen::VectorXd& qdd, Eigen::VectorXd& tau,
                                std::vector<MarkerForce>& forces) {
  MotionInstant& m = motion_;  // its buffers kept: the replay calls this at every step
  motionAtNormalized(transcription_, x, transcription_.times.clampedNormalized(t, transcription_.duration(x)), side,
                     evaluator_.callerData(), m);
  q = m.q;
  qd = m.qd;
  qdd = m.qdd;
  tau = m.tau;
  forces = m.markerForces;
}

std::vector<AppliedMarkerForce> SpacetimeProblem::markerForcesAt(const Eigen::VectorXd& x, double time,
                                                                 Side side) const {
  return spacetime::markerForcesAt(transcription_, x, time, side);
}

}  // namespace spacetime
