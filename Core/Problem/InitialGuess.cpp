#include "Core/Problem/InitialGuess.h"

#include <algorithm>
#include <map>

#include "Core/Common/Error.h"
#include "Core/Problem/PointEvaluation.h"

namespace spacetime {

namespace {

/// Per coordinate, the (normalized time, value) pairs the constraints' hints give, later hints
/// replacing earlier ones at the same time.
std::vector<std::map<double, double>> hintKnots(const Transcription& t) {
  std::vector<std::map<double, double>> knots(t.n);
  std::vector<GuessHint> hints;
  for (const Constraint* c : t.constraints) {
    hints.clear();
    c->guessHints(hints);
    for (const GuessHint& h : hints) knots.at(h.coordinate)[t.times.toNormalized(h.time, *c)] = h.value;
  }
  return knots;
}

/// The coordinates linear in time between their knots, constant beyond, the defaults without.
GuessMotion hintedMotion(const Transcription& t) {
  return [knots = hintKnots(t), &coordinates = t.model.coordinates(), n = t.n](double s) {
    Eigen::VectorXd out(n);
    for (int i = 0; i < n; ++i) {
      const auto& k = knots[i];
      if (k.empty()) {
        out[i] = coordinates[i].defaultValue;
        continue;
      }
      auto hi = k.lower_bound(s);
      if (hi == k.begin()) { out[i] = hi->second; continue; }
      if (hi == k.end()) { out[i] = std::prev(hi)->second; continue; }
      auto lo = std::prev(hi);
      const double a = (s - lo->first) / (hi->first - lo->first);
      out[i] = (1 - a) * lo->second + a * hi->second;
    }
    return out;
  };
}

/// Each constraint's own variables in x fitted to the trajectory by its fitOwnVariables().
void fitOwnVariables(const Transcription& t, const Trajectory& trajectory, Eigen::VectorXd& x) {
  const GuessContext context = guessContext(t);
  for (size_t ci = 0; ci < t.constraints.size(); ++ci) {
    const ForceVariables* own = t.layout.ownVariables(ci);
    if (!own) continue;
    const int m = own->numOwnVariables();
    Eigen::VectorXd y = x.segment(t.layout.ownFirst(ci), m);
    own->fitOwnVariables(context, trajectory, y);
    x.segment(t.layout.ownFirst(ci), m) = y;
  }
}

}  // namespace

void setForceVariablesToInverseDynamics(const Transcription& t, Eigen::VectorXd& x) {
  if (t.layout.forceVariableCoordinates().empty()) return;
  const std::unique_ptr<ModelData> data = t.model.createData();
  const double D = t.duration(x);
  PointValues v;
  for (const EvaluationPoint& p : t.points.all) {
    if (p.forceVariables.empty()) continue;
    evaluatePoint(t.model, p, x, D, false, *data, v);
    for (const EvaluationPoint::ForceVariable& f : p.forceVariables)
      x[p.cols[f.column]] = v.inverseDynamics[f.coordinate];
  }
}

GuessContext guessContext(const Transcription& t) {
  GuessContext context{t.model, t.times.initialTime(), t.times.settings().finalTime, {}, {}, t.constraints};
  for (int k = 0; k < t.points.numEvaluation; ++k) {
    context.evaluationTimes.push_back(t.times.pointTime(t.points.all[k].s, t.times.fixedDuration()));
    context.evaluationSides.push_back(t.points.all[k].side);
  }
  return context;
}

Eigen::VectorXd generateInitialGuess(const Transcription& t) {
  GuessMotion motion = hintedMotion(t);
  const GuessContext context = guessContext(t);
  for (const Constraint* c : t.constraints) c->shapeGuess(context, motion);
  // Zero first: the force variables are read (times zero in the points' maps) before they are set.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(t.layout.numVariables());
  x.head(t.layout.numTrajectoryVariables()) = t.parameterization.fit(motion);
  for (size_t ci = 0; ci < t.constraints.size(); ++ci)
    if (const ForceVariables* own = t.layout.ownVariables(ci))
      x.segment(t.layout.ownFirst(ci), own->numOwnVariables()) = own->ownInitialGuess();
  if (t.times.freeFinalTime()) x[t.layout.finalTimeIndex()] = t.times.finalTimeGuess();
  setForceVariablesToInverseDynamics(t, x);
  return x;
}

Eigen::VectorXd guessFromTrajectory(const Transcription& t, const Trajectory& trajectory) {
  const auto& coordinates = t.model.coordinates();
  std::vector<int> columns(t.n, -1);
  bool any = false;
  for (int i = 0; i < t.n; ++i) {
    const std::string label = coordinates[i].path + "/value";
    if (trajectory.hasColumn(label)) {
      columns[i] = trajectory.columnIndex(label);
      any = true;
    }
  }
  if (!any || trajectory.numRows() < 1)
    throw Error("the initial guess trajectory has no column '<coordinate path>/value' of this model, e.g. '" +
                coordinates.at(0).path + "/value'");
  Eigen::VectorXd x = generateInitialGuess(t);
  const double D = t.duration(x);
  auto q = [&](double s) {
    Eigen::VectorXd out(t.n);
    const double time = t.times.pointTime(s, D);
    for (int i = 0; i < t.n; ++i) out[i] = columns[i] >= 0 ? trajectory.interpolate(columns[i], time) : 0;
    return out;
  };
  x.head(t.layout.numTrajectoryVariables()) = t.parameterization.fit(q);
  fitOwnVariables(t, trajectory, x);
  setForceVariablesToInverseDynamics(t, x);
  return x;
}

Eigen::VectorXd guessFromMotion(const Transcription& t, const TimedMotion& motion, const Trajectory& trajectory) {
  if (trajectory.numRows() < 1) throw Error("the previous solution has no rows");
  Eigen::VectorXd x = generateInitialGuess(t);
  if (t.times.freeFinalTime()) x[t.layout.finalTimeIndex()] = trajectory.times().back();
  const double D = t.duration(x);
  Eigen::VectorXd qd, qdd;
  x.head(t.layout.numTrajectoryVariables()) = t.parameterization.fitMotion(
      [&](double s, Side side, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq) {
        motion(t.times.pointTime(s, D), side, q, qd, qdd);
        dq = qd * D;
        ddq = qdd * (D * D);
      });
  fitOwnVariables(t, trajectory, x);
  setForceVariablesToInverseDynamics(t, x);
  return x;
}

}  // namespace spacetime
