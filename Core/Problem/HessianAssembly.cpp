#include "Core/Problem/HessianAssembly.h"

#include <algorithm>
#include <cmath>

#include "Core/Problem/ConstraintAssembly.h"

namespace spacetime {

HessianAssembly::HessianAssembly(const Transcription& transcription, PointEvaluator& evaluator,
                                 std::vector<PointGradient>& bindingWorkspaces)
    : t_(transcription),
      evaluator_(evaluator),
      bindingJacobians_(bindingWorkspaces),
      pattern_(transcription.points, transcription.times.freeFinalTime(), transcription.layout.finalTimeIndex()) {}

void HessianAssembly::values(const Eigen::VectorXd& x, double objectiveFactor, const Eigen::VectorXd& multipliers,
                             const LagrangianGradient& lagrangianGradient, Eigen::VectorXd& values) {
  evaluator_.evaluate(x, true);
  values.setZero(pattern_.numEntries());
  const double D = t_.duration(x);
  const int numPoints = static_cast<int>(t_.points.all.size());
  pointHessians_.resize(numPoints);
  // The objectives' integrands, per point in parallel (each point's sums in objective order).
  evaluator_.forEach(numPoints, [&](int k, ModelData& data) { objectiveCurvature(k, D, objectiveFactor, data); });
  if (exact()) {
    pairTauWeights(D, objectiveFactor);
    multiPointTauWeights(D, multipliers);
  }
  // Per point in parallel (each point's Lin, mu and Hx are its own; a constraint's hessian() and
  // jacobian() see only the point and that thread's ModelData).
  bindingMultipliers_.resize(t_.bindings.bindings().size());
  bindingJacobians_.resize(t_.bindings.bindings().size());
  evaluator_.forEach(numPoints, [&](int pi, ModelData& data) { pointCurvature(pi, D, multipliers, data); });
  for (int pi = 0; pi < numPoints; ++pi) {
    const int nc = static_cast<int>(t_.points.all[pi].cols.size());
    const std::vector<int>& index = pattern_.ofPoint(pi);
    for (int a = 0; a < nc; ++a)
      for (int c = 0; c <= a; ++c) values[index[a * nc + c]] += pointHessians_[pi].Hx(a, c);  // each pair once
  }
  // Pair terms couple adjacent points: their Hessian runs over the union of both points' columns.
  pairHessians_.resize(t_.points.pairs.size());
  for (const Objective* o : t_.objectives)
    if (o->hasPairs()) addPairCurvature(*o, D, objectiveFactor, values);
  if (t_.times.freeFinalTime()) finalTimeColumn(x, lagrangianGradient, values);
}

void HessianAssembly::objectiveCurvature(int k, double D, double objectiveFactor, ModelData& data) {
  PointHessian& w = pointHessians_[k];
  inputsByColumns(t_.points.all[k], evaluator_.values(k), D, t_.n, w.G);
  w.Lin.setZero(w.G.rows(), w.G.rows());
  w.Hx.setZero(w.G.cols(), w.G.cols());
  if (exact()) w.mu.setZero(t_.n);
  if (k >= t_.points.numEvaluation) return;
  const PointState state = evaluator_.state(k, D, data);
  for (const Objective* o : t_.objectives) {
    if (!o->hasIntegral()) continue;
    const double c = objectiveFactor * o->weight * D * t_.points.all[k].weight;
    o->integrandHessian(state, w.term);
    w.Lin += c * w.term;
    if (exact() && t_.points.all[k].needsTau) {
      o->integrandGradient(state, w.gradient);
      w.mu += c * w.gradient.tau.row(0).transpose();
    }
  }
}

void HessianAssembly::pairTauWeights(double D, double objectiveFactor) {
  // Pair terms' weight on tau (none for those whose pairInputs leave tau out: a jerk term).
  PointJacobian ga, gb;
  for (const Objective* o : t_.objectives) {
    if (!(o->hasPairs() && o->pairInputs().tau)) continue;
    double gdt;
    for (const AdjacentPair& pair : t_.points.pairs) {
      o->pairGradient(evaluator_.state(pair.a, D), evaluator_.state(pair.b, D), pair.ds * D, ga, gb, gdt);
      pointHessians_[pair.a].mu += objectiveFactor * o->weight * ga.tau.row(0).transpose();
      pointHessians_[pair.b].mu += objectiveFactor * o->weight * gb.tau.row(0).transpose();
    }
  }
}

void HessianAssembly::multiPointTauWeights(double D, const Eigen::VectorXd& multipliers) {
  // Multi-point constraints: their weight on tau (no curvature of their own: exact when linear).
  std::vector<PointJacobian> jacobians;
  for (const MultiPointBinding& b : t_.bindings.multiPointBindings()) {
    const Eigen::VectorXd lambda = multipliers.segment(b.firstRow, b.rows);
    if (lambda.isZero(0)) continue;
    b.constraint->jacobian(multiPointStates(b, evaluator_, D), jacobians);
    for (size_t k = 0; k < b.points.size(); ++k)
      if (t_.points.all[b.points[k]].needsTau) pointHessians_[b.points[k]].mu += jacobians[k].tau.transpose() * lambda;
  }
}

void HessianAssembly::pointCurvature(int pi, double D, const Eigen::VectorXd& multipliers, ModelData& data) {
  // The constraint rows here, then with the exact Hessian the curvature of mu^T tau, then
  // Hx += G^T Lin G.
  const EvaluationPoint& p = t_.points.all[pi];
  PointHessian& w = pointHessians_[pi];
  const PointState state = evaluator_.state(pi, D, data);
  // Where tau is a force variable, the objectives' weight on it meets no inverse dynamics: the
  // force definition's rows carry it there (dynamicsWeight()).
  if (exact())
    for (const EvaluationPoint::ForceVariable& f : p.forceVariables) w.mu[f.coordinate] = 0;
  for (int bi : t_.bindings.atPoint(pi)) {
    const Binding& b = t_.bindings.bindings()[bi];
    Eigen::VectorXd& lambda = bindingMultipliers_[bi];
    lambda = multipliers.segment(b.firstRow, b.rows);
    if (lambda.isZero(0)) continue;
    b.constraint->hessian(state, lambda, w.term);
    w.Lin += w.term;
    if (exact() && b.usesTau) {  // its weight on tau (a kinematic row has none)
      PointJacobian& J = bindingJacobians_[bi].gradient;
      b.constraint->jacobian(state, J);
      w.mu += dynamicsWeight(p, J, w.dynamicsWeight).transpose() * lambda;
    }
  }
  if (exact() && p.needsTau && !w.mu.isZero(0)) {
    dynamicsCurvature(t_.model, p, evaluator_.values(pi), w, data);
    w.Lin.topLeftCorner(3 * t_.n, 3 * t_.n) += w.curvature;  // G's first 3n rows: (P, V / D, A / D^2)
    if (!p.forces.empty()) {
      // Marker forces: d^2(mu^T tau) / dq dy, tau = ... - J(q)^T F(y).
      w.crossHalf.setZero(w.Hx.rows(), w.Hx.cols());  // P^T cross, by P's entries
      for (const MapEntry& e : p.mapEntries)
        if (e.input < t_.n) w.crossHalf.row(e.col) += e.value * w.cross.row(e.input);
      w.Hx += w.crossHalf + w.crossHalf.transpose();
    }
  }
  if (!w.Lin.isZero(0)) carryToColumns(p, w);
}

void HessianAssembly::carryToColumns(const EvaluationPoint& p, PointHessian& w) const {
  // Hx += G^T Lin G with G = [K; T]: K, the maps' rows, by its entries (sparse), T, tau's rows,
  // by products (dense).
  const int n = t_.n;
  const auto T = w.G.bottomRows(n);
  w.LinG.setZero(w.G.rows(), w.G.cols());
  for (const MapEntry& e : p.mapEntries) w.LinG.col(e.col) += w.G(e.input, e.col) * w.Lin.col(e.input);
  if (p.needsTau) w.LinG.noalias() += w.Lin.rightCols(n) * T;
  for (const MapEntry& e : p.mapEntries) w.Hx.row(e.col) += w.G(e.input, e.col) * w.LinG.row(e.input);
  if (p.needsTau) w.Hx.noalias() += T.transpose() * w.LinG.bottomRows(n);
}

void HessianAssembly::addPairCurvature(const Objective& o, double D, double objectiveFactor, Eigen::VectorXd& values) {
  // Per pair in parallel (each its own product), then added in pair order.
  const std::vector<AdjacentPair>& pairs = t_.points.pairs;
  const int n = t_.n;
  evaluator_.forEach(static_cast<int>(pairs.size()), [&](int k, ModelData& data) {
    const AdjacentPair& pair = pairs[k];
    PairHessian& w = pairHessians_[k];
    o.pairHessian(evaluator_.state(pair.a, D, data), evaluator_.state(pair.b, D, data), pair.ds * D, w.L);
    // d(inputs of a, inputs of b) / d(union variables): blocks chain * Z per point.
    const int nu = static_cast<int>(pair.cols.size());
    w.inputs.setZero(8 * n, nu);
    for (int side = 0; side < 2; ++side) {
      const int pi = side == 0 ? pair.a : pair.b;
      const std::vector<int>& where = side == 0 ? pair.localA : pair.localB;
      for (size_t j = 0; j < t_.points.all[pi].cols.size(); ++j)
        if (where[j] >= 0) w.inputs.block(4 * n * side, where[j], 4 * n, 1) += pointHessians_[pi].G.col(j);
    }
    // Over the inputs the term has curvature in only (a jerk term: the q'' of both points): the
    // rest of L is zero, and the product over all of them took most of the Hessian's time.
    w.used.clear();
    for (int r = 0; r < w.L.rows(); ++r)
      if (!w.L.row(r).isZero(0)) w.used.push_back(r);
    w.usedL = w.L(w.used, w.used);
    w.usedInputs = w.inputs(w.used, Eigen::all);
    w.H.noalias() = (objectiveFactor * o.weight) * w.usedInputs.transpose() * w.usedL * w.usedInputs;
  });
  for (size_t k = 0; k < pairs.size(); ++k) {
    const int nu = static_cast<int>(pairs[k].cols.size());
    const std::vector<int>& index = pattern_.ofPair(static_cast<int>(k));
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j <= i; ++j) values[index[i * nu + j]] += pairHessians_[k].H(i, j);
  }
}

void HessianAssembly::finalTimeColumn(const Eigen::VectorXd& x, const LagrangianGradient& lagrangianGradient,
                                      Eigen::VectorXd& values) {
  // The final time's row and column: central differences, in tf alone, of the Lagrangian's
  // gradient (the per-point terms above hold the duration fixed).
  const int t = t_.layout.finalTimeIndex();
  const double h = 1e-6 * std::max(1.0, std::abs(x[t]));
  Eigen::VectorXd plus = x, minus = x;
  plus[t] += h;
  minus[t] -= h;
  const Eigen::VectorXd column = (lagrangianGradient(plus) - lagrangianGradient(minus)) / (2 * h);
  const std::vector<int>& index = pattern_.ofFinalTime();
  for (int j = 0; j <= t; ++j) values[index[j]] = column[j];
  evaluator_.evaluate(x, true);  // leave the cache at x
}

}  // namespace spacetime
