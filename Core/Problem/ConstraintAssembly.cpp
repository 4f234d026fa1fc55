#include "Core/Problem/ConstraintAssembly.h"

#include <cmath>

#include "Core/Common/Text.h"

namespace spacetime {

std::vector<PointState> multiPointStates(const MultiPointBinding& b, const PointEvaluator& evaluator,
                                         double duration) {
  std::vector<PointState> states;
  for (int pi : b.points) states.push_back(evaluator.state(pi, duration));
  return states;
}

void ConstraintAssembly::noteNonFinite(const Constraint& c, const Eigen::Ref<const Eigen::VectorXd>& rows,
                                       const std::vector<PointState>& states) {
  if (!firstNonFinite_.empty() || rows.allFinite()) return;
  // A non-finite generalized force from a finite motion is the model's (a singular pose); the
  // rows are then not the constraint's doing.
  for (const PointState& s : states)
    if (!(s.q.allFinite() && s.qd.allFinite() && s.qdd.allFinite() && s.tau.allFinite())) return;
  Eigen::Index row = 0;
  while (std::isfinite(rows[row])) ++row;
  firstNonFinite_ = "constraint '" + c.name() + "' (" + c.typeName() + ") returned " + formatDouble(rows[row]) +
                    " in its row " + std::to_string(row) + " at t = " + formatDouble(states.front().time) +
                    " s, from a finite motion there";
}

void ConstraintAssembly::values(const Eigen::VectorXd& x, Eigen::VectorXd& values) {
  evaluator_.evaluate(x, false);
  values.resize(t_.numConstraints());
  const double D = t_.duration(x);
  for (const Binding& b : t_.bindings.bindings()) {
    const PointState state = evaluator_.state(b.point, D);
    b.constraint->evaluate(state, values.segment(b.firstRow, b.rows));
    // The check's vector only when a value is not finite: this loop runs at every point.
    if (firstNonFinite_.empty() && !values.segment(b.firstRow, b.rows).allFinite())
      noteNonFinite(*b.constraint, values.segment(b.firstRow, b.rows), {state});
  }
  for (const MultiPointBinding& b : t_.bindings.multiPointBindings()) {
    const std::vector<PointState> states = multiPointStates(b, evaluator_, D);
    b.constraint->evaluate(states, values.segment(b.firstRow, b.rows));
    noteNonFinite(*b.constraint, values.segment(b.firstRow, b.rows), states);
  }
  values.segment(t_.linear.firstRow(), t_.linear.numRows()) = t_.linear.matrix() * x;
}

void ConstraintAssembly::jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const {
  rows.clear();
  cols.clear();
  const int tf = t_.layout.finalTimeIndex();
  for (const Binding& b : t_.bindings.bindings()) {
    const EvaluationPoint& p = t_.points.all[b.point];
    for (const auto& [r, j] : b.pattern) {
      rows.push_back(b.firstRow + r);
      cols.push_back(j == static_cast<int>(p.cols.size()) ? tf : p.cols[j]);
    }
  }
  for (const MultiPointBinding& b : t_.bindings.multiPointBindings())
    for (const auto& [r, j] : b.pattern) {
      rows.push_back(b.firstRow + r);
      cols.push_back(j == static_cast<int>(b.cols.size()) ? tf : b.cols[j]);
    }
  const SparseRows& A = t_.linear.matrix();
  for (int r = 0; r < A.outerSize(); ++r)
    for (SparseRows::InnerIterator it(A, r); it; ++it) {
      rows.push_back(t_.linear.firstRow() + r);
      cols.push_back(static_cast<int>(it.col()));
    }
}

void ConstraintAssembly::jacobianValues(const Eigen::VectorXd& x, Eigen::VectorXd& values) {
  evaluator_.evaluate(x, true);
  values.resize(t_.bindings.numEntries() + static_cast<int>(t_.linear.matrix().nonZeros()));
  const double D = t_.duration(x);
  const std::vector<Binding>& bindings = t_.bindings.bindings();
  bindingJacobians_.resize(bindings.size());
  evaluator_.forEach(static_cast<int>(bindings.size()), [&](int bi, ModelData& data) {
    const Binding& b = bindings[bi];
    const EvaluationPoint& p = t_.points.all[b.point];
    PointGradient& w = bindingJacobians_[bi];
    b.constraint->jacobian(evaluator_.state(b.point, D, data), w.gradient);
    chainRule(p, evaluator_.values(b.point), w.gradient, D, t_.n, t_.times.freeFinalTime(), w.chained);
    const Chained& chained = w.chained;
    const int nc = static_cast<int>(p.cols.size());
    int k = b.firstEntry;
    for (const auto& [r, j] : b.pattern) values[k++] = j == nc ? chained.finalTime[r] : chained.columns(r, j);
  });
  multiPointJacobianValues(D, values);
  int k = t_.bindings.numEntries();
  const SparseRows& A = t_.linear.matrix();
  for (int r = 0; r < A.outerSize(); ++r)
    for (SparseRows::InnerIterator it(A, r); it; ++it) values[k++] = it.value();
}

void ConstraintAssembly::multiPointJacobianValues(double D, Eigen::VectorXd& values) const {
  std::vector<PointJacobian> jacobians;
  Chained chained;
  for (const MultiPointBinding& b : t_.bindings.multiPointBindings()) {
    b.constraint->jacobian(multiPointStates(b, evaluator_, D), jacobians);
    const int nu = static_cast<int>(b.cols.size());
    Eigen::MatrixXd local = Eigen::MatrixXd::Zero(b.rows, nu + 1);  // last column: tf
    for (size_t kp = 0; kp < b.points.size(); ++kp) {
      const EvaluationPoint& p = t_.points.all[b.points[kp]];
      chainRule(p, evaluator_.values(b.points[kp]), jacobians[kp], D, t_.n, t_.times.freeFinalTime(), chained);
      for (size_t j = 0; j < p.cols.size(); ++j) local.col(b.local[kp][j]) += chained.columns.col(j);
      if (t_.times.freeFinalTime()) local.col(nu) += chained.finalTime;
    }
    int k = b.firstEntry;
    for (const auto& [r, j] : b.pattern) values[k++] = local(r, j);
  }
}

}  // namespace spacetime
