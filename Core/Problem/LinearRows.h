#pragma once
/// @file The program's linear rows: the parameterization's (collocation defects) and the
/// constraints' rows on their own variables (friction cones).
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "Core/Problem/Constraint.h"
#include "Core/Problem/TrajectoryParameterization.h"
#include "Core/Problem/VariableLayout.h"

namespace spacetime {

/// lower <= A x <= upper, rows [firstRow, firstRow + numRows()) of the program's constraints:
/// the parameterization's, then per constraint its rows on its own variables and the rows of its
/// forceContinuities().
class LinearRows {
 public:
  LinearRows() = default;
  LinearRows(const TrajectoryParameterization& parameterization, const std::vector<Constraint*>& constraints,
             const VariableLayout& layout, int firstRow);

  const SparseRows& matrix() const { return A_; }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  int firstRow() const { return firstRow_; }
  int numRows() const { return static_cast<int>(A_.rows()); }
  /// The constraint that owns linear row `row` (0-based among them), or nullptr for the
  /// parameterization's rows; `ownRow` is the row among that constraint's own.
  const Constraint* owner(int row, int& ownRow) const;

 private:
  SparseRows A_;
  Eigen::VectorXd lower_, upper_;
  int firstRow_ = 0;
  std::vector<Constraint*> constraints_;
  std::vector<const ForceVariables*> owned_;  // per constraint, as the layout has them
  std::vector<int> ownFirst_;  // per constraint: its first row among the linear rows; then their end
};

}  // namespace spacetime
