#include "Core/Problem/ConstraintBindings.h"

#include <algorithm>
#include <set>

#include "Core/Common/Text.h"

namespace spacetime {

void rowColumns(const PointSparsity& sp, int r, const EvaluationPoint& p, int n, std::vector<int>& columns) {
  columns.clear();
  // Inverse dynamics depends on every coordinate's q, q', q'' and on the marker forces: on every
  // column but the force variables'. A tau that is a force variable depends on its column alone.
  bool dynamics = sp.inverseDynamics.size() > 0 && sp.inverseDynamics.row(r).any();
  std::vector<bool> forceColumn(p.cols.size(), false), forceColumnUsed(p.cols.size(), false);
  for (const EvaluationPoint::ForceVariable& f : p.forceVariables) {
    forceColumn[f.column] = true;
    forceColumnUsed[f.column] = sp.tau(r, f.coordinate);
  }
  for (int i = 0; i < n && !dynamics; ++i) dynamics = sp.tau(r, i) && p.forceVariableColumn(i) < 0;
  for (size_t j = 0; j < p.cols.size(); ++j) {
    bool nonzero = forceColumn[j] ? forceColumnUsed[j] : dynamics;
    for (int i = 0; i < n && !nonzero; ++i)
      nonzero = (sp.q(r, i) && p.P(i, j) != 0) || (sp.qd(r, i) && p.V(i, j) != 0) || (sp.qdd(r, i) && p.A(i, j) != 0);
    if (nonzero) columns.push_back(static_cast<int>(j));
  }
}

bool rowDependsOnFinalTime(const PointSparsity& sp, int r) {
  return sp.tau.row(r).any() || sp.qd.row(r).any() || sp.qdd.row(r).any() ||
         (sp.inverseDynamics.size() > 0 && sp.inverseDynamics.row(r).any());
}

namespace {

Binding bindAtPoint(SinglePointConstraint* c, int pi, const EvaluationPoint& p, const PointSparsity& sp, int n,
                    bool freeFinalTime, int firstRow) {
  Binding b;
  b.constraint = c;
  b.point = pi;
  b.firstRow = firstRow;
  b.rows = c->numRows();
  b.usesTau = sp.needsTau();
  const int nc = static_cast<int>(p.cols.size());
  std::vector<int> columns;
  for (int r = 0; r < b.rows; ++r) {
    rowColumns(sp, r, p, n, columns);
    for (int j : columns) b.pattern.emplace_back(r, j);
    if (freeFinalTime && rowDependsOnFinalTime(sp, r)) b.pattern.emplace_back(r, nc);
  }
  return b;
}

MultiPointBinding bindMultiPoint(MultiPointConstraint* c, const std::vector<int>& pointIndices,
                                 const std::vector<EvaluationPoint>& points, const PointSparsity& sp, int n,
                                 bool freeFinalTime, int firstRow) {
  MultiPointBinding b;
  b.constraint = c;
  b.points = pointIndices;
  b.firstRow = firstRow;
  b.rows = c->numRows();
  std::set<int> all;
  for (int pi : pointIndices) all.insert(points[pi].cols.begin(), points[pi].cols.end());
  b.cols.assign(all.begin(), all.end());
  for (int pi : pointIndices) {
    std::vector<int> local;
    for (int col : points[pi].cols)
      local.push_back(static_cast<int>(std::lower_bound(b.cols.begin(), b.cols.end(), col) - b.cols.begin()));
    b.local.push_back(std::move(local));
  }
  const int nu = static_cast<int>(b.cols.size());
  std::vector<int> columns;
  for (int r = 0; r < b.rows; ++r) {
    std::set<int> touched;
    for (size_t k = 0; k < pointIndices.size(); ++k) {
      rowColumns(sp, r, points[pointIndices[k]], n, columns);
      for (int j : columns) touched.insert(b.local[k][j]);
    }
    for (int j : touched) b.pattern.emplace_back(r, j);
    if (freeFinalTime && rowDependsOnFinalTime(sp, r)) b.pattern.emplace_back(r, nu);
  }
  return b;
}

}  // namespace

ConstraintBindings::ConstraintBindings(const std::vector<Constraint*>& constraints, const TranscriptionPoints& points,
                                       int n, bool freeFinalTime) {
  int row = 0;
  for (size_t ci = 0; ci < constraints.size(); ++ci) {
    Constraint* c = constraints[ci];
    PointSparsity sp;
    c->sparsity(n, sp);
    const std::vector<int>& pointIndices = points.ofConstraint[ci];
    if (auto* multiPoint = dynamic_cast<MultiPointConstraint*>(c)) {
      multiPointBindings_.push_back(bindMultiPoint(multiPoint, pointIndices, points.all, sp, n, freeFinalTime, row));
      row += c->numRows();
      continue;
    }
    // Every other constraint is a path or point one (Constraint's only other direct base).
    auto* singlePoint = static_cast<SinglePointConstraint*>(c);
    for (int pi : pointIndices) {
      bindings_.push_back(bindAtPoint(singlePoint, pi, points.all[pi], sp, n, freeFinalTime, row));
      row += c->numRows();
    }
  }
  numRows_ = row;
  atPoint_.assign(points.all.size(), {});
  for (size_t bi = 0; bi < bindings_.size(); ++bi) atPoint_[bindings_[bi].point].push_back(static_cast<int>(bi));
  numEntries_ = 0;  // the per-point bindings' entries first
  for (Binding& b : bindings_) {
    b.firstEntry = numEntries_;
    numEntries_ += static_cast<int>(b.pattern.size());
  }
  for (MultiPointBinding& b : multiPointBindings_) {
    b.firstEntry = numEntries_;
    numEntries_ += static_cast<int>(b.pattern.size());
  }
}

void ConstraintBindings::bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  Eigen::VectorXd l, u;
  for (const Binding& b : bindings_) {
    b.constraint->bounds(l, u);
    lower.segment(b.firstRow, b.rows) = l;
    upper.segment(b.firstRow, b.rows) = u;
  }
  for (const MultiPointBinding& b : multiPointBindings_) {
    b.constraint->bounds(l, u);
    lower.segment(b.firstRow, b.rows) = l;
    upper.segment(b.firstRow, b.rows) = u;
  }
}

ConstraintRowInfo ConstraintBindings::describeRow(int row, const std::function<double(int point)>& pointTime) const {
  auto component = [](const Constraint& c) { return c.typeName() + " '" + c.name() + "'"; };
  for (const Binding& b : bindings_)
    if (row >= b.firstRow && row < b.firstRow + b.rows)
      return {component(*b.constraint), b.constraint->rowName(row - b.firstRow), {pointTime(b.point)}, false};
  for (const MultiPointBinding& b : multiPointBindings_)
    if (row >= b.firstRow && row < b.firstRow + b.rows) {
      ConstraintRowInfo info{component(*b.constraint), b.constraint->rowName(row - b.firstRow), {}, false};
      for (int pi : b.points) info.times.push_back(pointTime(pi));
      return info;
    }
  return {"constraint " + std::to_string(row), "", {}, false};
}

}  // namespace spacetime
