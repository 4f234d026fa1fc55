#pragma once
/// @file Constraints bound to the points they apply at: their rows and their Jacobian's
/// structural nonzeros.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "Core/Problem/Constraint.h"
#include "Core/Problem/ConstraintRowInfo.h"
#include "Core/Problem/EvaluationPoints.h"

namespace spacetime {

/// A constraint bound to one point: rows [firstRow, firstRow + rows) of g, and the structural
/// nonzeros of its Jacobian: (row, local column) pairs, local column == cols.size() meaning tf.
struct Binding {
  SinglePointConstraint* constraint = nullptr;
  int point = 0;
  int firstRow = 0;
  int rows = 0;
  bool usesTau = false;  ///< some row depends on tau (its sparsity says so)
  std::vector<std::pair<int, int>> pattern;
  int firstEntry = 0;  ///< where its pattern's values start among the Jacobian's entries
};

/// A multi-point constraint bound to several points at once: its Jacobian runs over the union of their
/// columns (`cols`, then tf), `local[k][j]` being point k's column j in that union.
struct MultiPointBinding {
  MultiPointConstraint* constraint = nullptr;
  std::vector<int> points;
  int firstRow = 0;
  int rows = 0;
  std::vector<int> cols;
  std::vector<std::vector<int>> local;
  std::vector<std::pair<int, int>> pattern;  // (row, union column); cols.size() is tf
  int firstEntry = 0;
};

/// The structural pattern of one constraint row at one point: the point's local columns that row
/// r can depend on through its sparsity and the point's maps (every column but the force
/// variables' when the row depends on inverse dynamics, which depends on every coordinate's q,
/// q', q'': through tau where tau is inverse dynamics, or directly; a force variable's column
/// when it depends on that tau), in column order.
void rowColumns(const PointSparsity& sparsity, int r, const EvaluationPoint& point, int numCoordinates,
                std::vector<int>& columns);
/// Whether row r depends on a free final time (through q', q'' or tau).
bool rowDependsOnFinalTime(const PointSparsity& sparsity, int r);

/// Every constraint's rows in constraint order: per point binding, or one multi-point binding for a
/// multi-point constraint. Jacobian entries: the bindings' patterns in order, then the multi-point ones'.
class ConstraintBindings {
 public:
  ConstraintBindings() = default;
  ConstraintBindings(const std::vector<Constraint*>& constraints, const TranscriptionPoints& points,
                     int numCoordinates, bool freeFinalTime);

  const std::vector<Binding>& bindings() const { return bindings_; }
  const std::vector<MultiPointBinding>& multiPointBindings() const { return multiPointBindings_; }
  /// Per point, the indices of its bindings (in order).
  const std::vector<int>& atPoint(int point) const { return atPoint_[point]; }
  int numRows() const { return numRows_; }
  /// Jacobian entries of all bindings (the per-point bindings' first).
  int numEntries() const { return numEntries_; }

  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;
  /// The constraint, quantity and time(s) of `row` (< numRows()), given each point's time.
  ConstraintRowInfo describeRow(int row, const std::function<double(int point)>& pointTime) const;

 private:
  std::vector<Binding> bindings_;
  std::vector<MultiPointBinding> multiPointBindings_;
  std::vector<std::vector<int>> atPoint_;
  int numRows_ = 0, numEntries_ = 0;
};

}  // namespace spacetime
