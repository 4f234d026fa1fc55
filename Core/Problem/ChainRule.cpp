#include "Core/Problem/ChainRule.h"

namespace spacetime {

const Eigen::MatrixXd& dynamicsWeight(const EvaluationPoint& p, const PointJacobian& J, Eigen::MatrixXd& scratch) {
  if (p.forceVariables.empty() && J.inverseDynamics.size() == 0) return J.tau;
  scratch = J.tau;
  for (const EvaluationPoint::ForceVariable& f : p.forceVariables) scratch.col(f.coordinate).setZero();
  if (J.inverseDynamics.size() > 0) scratch += J.inverseDynamics;
  return scratch;
}

void chainRule(const EvaluationPoint& p, const PointValues& v, const PointJacobian& J, double D, int n,
               bool freeFinalTime, Chained& out) {
  Eigen::MatrixXd& eq = out.eq;
  Eigen::MatrixXd& eqd = out.eqd;
  Eigen::MatrixXd& eqdd = out.eqdd;
  eq = J.q;
  eqd = J.qd;
  eqdd = J.qdd;
  const Eigen::MatrixXd& W = p.needsTau ? dynamicsWeight(p, J, out.dynamicsWeight) : J.tau;
  if (p.needsTau) {
    eq += W * v.dTauDq;
    eqd += W * v.dTauDqd;
    eqdd += W * v.M;
  }
  // columns = eq P + eqd V / D + eqdd A / D^2, by the maps' entries.
  out.columns.setZero(eq.rows(), static_cast<int>(p.cols.size()));
  const Eigen::MatrixXd* blocks[3] = {&eq, &eqd, &eqdd};
  for (const MapEntry& e : p.mapEntries)
    out.columns.col(e.col) += scaledEntry(e, D, n) * blocks[e.input / n]->col(e.input % n);
  if (p.needsTau && !p.forces.empty()) out.columns += W * v.dTauDx;
  for (const EvaluationPoint::ForceVariable& f : p.forceVariables) out.columns.col(f.column) += J.tau.col(f.coordinate);
  if (freeFinalTime) out.finalTime = eqd * (-v.qd / D) + eqdd * (-2 * v.qdd / D);
}

void inputsByColumns(const EvaluationPoint& p, const PointValues& v, double D, int n, Eigen::MatrixXd& G) {
  // d(q, q', q'', tau) / d x[cols], 4n x cols: (P, V / D, A / D^2) and tau's rows
  // dTauDq P + dTauDqd V / D + M A / D^2 (+ dTauDx), by the maps' entries.
  const int nc = static_cast<int>(p.cols.size());
  G.setZero(4 * n, nc);
  const Eigen::MatrixXd* tauBlocks[3] = {&v.dTauDq, &v.dTauDqd, &v.M};
  for (const MapEntry& e : p.mapEntries) {
    const double value = scaledEntry(e, D, n);
    G(e.input, e.col) = value;
    if (p.needsTau) G.bottomRows(n).col(e.col) += value * tauBlocks[e.input / n]->col(e.input % n);
  }
  if (p.needsTau && !p.forces.empty()) G.bottomRows(n) += v.dTauDx;
  for (const EvaluationPoint::ForceVariable& f : p.forceVariables) {
    G.row(3 * n + f.coordinate).setZero();
    G(3 * n + f.coordinate, f.column) = 1;
  }
}

}  // namespace spacetime
