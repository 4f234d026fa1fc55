#include "Core/Problem/ObjectiveAssembly.h"

#include <cmath>

#include "Core/Common/Text.h"

namespace spacetime {

namespace {

/// Whether a point's inputs to `o` are finite: a NaN made from them is then the term's own.
bool inputsFinite(const Objective& o, const PointState& point) {
  return point.q.allFinite() && point.qd.allFinite() && point.qdd.allFinite() &&
         (!o.integrandUsesTau() || point.tau.allFinite());
}

/// The first entry of a term's local gradient that is NaN or infinite; 0 when all are finite.
double nonFiniteEntry(const PointJacobian& g) {
  for (const Eigen::MatrixXd* block : {&g.q, &g.qd, &g.qdd, &g.tau})
    for (Eigen::Index i = 0; i < block->size(); ++i)
      if (!std::isfinite(block->data()[i])) return block->data()[i];
  return 0;
}

}  // namespace

void ObjectiveAssembly::noteNonFinite(const Objective& o, double value, const PointState& point, const char* what) {
  if (!firstNonFinite_.empty() || std::isfinite(value) || !inputsFinite(o, point)) return;
  firstNonFinite_ = "objective '" + o.name() + "' (" + o.typeName() + ") returned " + what + formatDouble(value) +
                    " at t = " + formatDouble(point.time) + " s, from a finite motion there";
}

std::vector<double> ObjectiveAssembly::terms(const Eigen::VectorXd& x) {
  evaluator_.evaluate(x, false);
  const double D = t_.duration(x), tf = t_.finalTime(x);
  const TranscriptionPoints& points = t_.points;
  std::vector<double> out;
  for (const Objective* o : t_.objectives) {
    double integral = 0;
    if (o->hasIntegral()) {
      for (int k = 0; k < points.numEvaluation; ++k) {
        const PointState point = evaluator_.state(k, D);
        const double value = o->integrand(point);
        noteNonFinite(*o, value, point);
        integral += points.all[k].weight * value;
      }
    }
    double pairs = 0;
    if (o->hasPairs()) {
      for (const AdjacentPair& pair : points.pairs) {
        const PointState a = evaluator_.state(pair.a, D), b = evaluator_.state(pair.b, D);
        const double value = o->pairCost(a, b, pair.ds * D);
        if (inputsFinite(*o, b)) noteNonFinite(*o, value, a);
        pairs += value;
      }
    }
    out.push_back(o->weight * (D * integral + pairs + o->endpoint(t_.times.initialTime(), tf)));
  }
  return out;
}

void ObjectiveAssembly::gradient(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) {
  evaluator_.evaluate(x, true);
  gradient.setZero(t_.layout.numVariables());
  const double D = t_.duration(x), tf = t_.finalTime(x);
  pointGradients_.resize(t_.points.numEvaluation);
  for (const Objective* o : t_.objectives) {
    if (o->hasIntegral()) addIntegralGradient(*o, D, gradient);
    if (o->hasPairs()) addPairGradient(*o, D, gradient);
    if (t_.times.freeFinalTime())
      gradient[t_.layout.finalTimeIndex()] += o->weight * o->endpointDerivative(t_.times.initialTime(), tf);
  }
}

void ObjectiveAssembly::addIntegralGradient(const Objective& o, double D, Eigen::VectorXd& gradient) {
  const bool freeFinalTime = t_.times.freeFinalTime();
  evaluator_.forEach(t_.points.numEvaluation, [&](int k, ModelData& data) {
    PointGradient& w = pointGradients_[k];
    const PointState state = evaluator_.state(k, D, data);
    o.integrandGradient(state, w.gradient);
    chainRule(t_.points.all[k], evaluator_.values(k), w.gradient, D, t_.n, freeFinalTime, w.chained);
    if (freeFinalTime) w.integrand = o.integrand(state);
  });
  for (int k = 0; k < t_.points.numEvaluation; ++k) {
    if (const double bad = nonFiniteEntry(pointGradients_[k].gradient); !std::isfinite(bad))
      noteNonFinite(o, bad, evaluator_.state(k, D), "a gradient entry ");
    const EvaluationPoint& p = t_.points.all[k];
    const Chained& chained = pointGradients_[k].chained;
    const double c = o.weight * D * p.weight;
    for (size_t j = 0; j < p.cols.size(); ++j) gradient[p.cols[j]] += c * chained.columns(0, j);
    if (freeFinalTime)
      gradient[t_.layout.finalTimeIndex()] += o.weight * p.weight * pointGradients_[k].integrand + c * chained.finalTime[0];
  }
}

void ObjectiveAssembly::addPairGradient(const Objective& o, double D, Eigen::VectorXd& gradient) {
  const bool freeFinalTime = t_.times.freeFinalTime();
  PointJacobian ga, gb;
  Chained chained;
  double gdt = 0;
  for (const AdjacentPair& pair : t_.points.pairs) {
    o.pairGradient(evaluator_.state(pair.a, D), evaluator_.state(pair.b, D), pair.ds * D, ga, gb, gdt);
    for (const PointJacobian* g : {&ga, &gb})
      if (const double bad = nonFiniteEntry(*g); !std::isfinite(bad) && inputsFinite(o, evaluator_.state(pair.b, D)))
        noteNonFinite(o, bad, evaluator_.state(pair.a, D), "a gradient entry ");
    double dT = o.weight * gdt * pair.ds;
    for (int side = 0; side < 2; ++side) {
      const int pi = side == 0 ? pair.a : pair.b;
      const EvaluationPoint& p = t_.points.all[pi];
      chainRule(p, evaluator_.values(pi), side == 0 ? ga : gb, D, t_.n, freeFinalTime, chained);
      for (size_t j = 0; j < p.cols.size(); ++j) gradient[p.cols[j]] += o.weight * chained.columns(0, j);
      if (freeFinalTime) dT += o.weight * chained.finalTime[0];
    }
    if (freeFinalTime) gradient[t_.layout.finalTimeIndex()] += dT;
  }
}

}  // namespace spacetime
