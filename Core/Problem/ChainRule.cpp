#include "Core/Problem/ChainRule.h"

namespace spacetime {

void chainRule(const EvaluationPoint& p, const PointValues& v, const PointJacobian& J, double D, int n,
               bool freeFinalTime, Chained& out) {
  Eigen::MatrixXd& eq = out.eq;
  Eigen::MatrixXd& eqd = out.eqd;
  Eigen::MatrixXd& eqdd = out.eqdd;
  eq = J.q;
  eqd = J.qd;
  eqdd = J.qdd;
  if (p.needsTau) {
    eq += J.tau * v.dTauDq;
    eqd += J.tau * v.dTauDqd;
    eqdd += J.tau * v.M;
  }
  // columns = eq P + eqd V / D + eqdd A / D^2, by the maps' entries.
  out.columns.setZero(eq.rows(), static_cast<int>(p.cols.size()));
  const Eigen::MatrixXd* blocks[3] = {&eq, &eqd, &eqdd};
  for (const MapEntry& e : p.mapEntries)
    out.columns.col(e.col) += scaledEntry(e, D, n) * blocks[e.input / n]->col(e.input % n);
  if (p.needsTau && !p.forces.empty()) out.columns += J.tau * v.dTauDx;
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
}

}  // namespace spacetime
