#pragma once
/// @file The tests' view of a problem's constraint rows by the names of the variables they touch.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "Core/Problem/NonlinearProgram.h"

namespace spacetime::test {

/// One constraint row at x: its entries as (variable name, Jacobian value) and its bounds.
struct NamedRow {
  std::vector<std::pair<std::string, double>> entries;
  double lower = 0, upper = 0;
};

/// Every row of the program's Jacobian at its initial guess, by row index.
inline std::map<int, NamedRow> namedRows(NonlinearProgram& problem) {
  std::vector<int> rows, cols;
  problem.jacobianStructure(rows, cols);
  Eigen::VectorXd values, lower, upper;
  problem.jacobianValues(problem.initialGuess(), values);
  problem.constraintBounds(lower, upper);
  std::map<int, NamedRow> out;
  for (size_t k = 0; k < rows.size(); ++k) {
    NamedRow& row = out[rows[k]];
    row.entries.emplace_back(problem.variableName(cols[k]), values[k]);
    row.lower = lower[rows[k]];
    row.upper = upper[rows[k]];
  }
  return out;
}

/// Whether every entry's variable name contains `text`.
inline bool allNamed(const NamedRow& row, const std::string& text) {
  for (const auto& [name, value] : row.entries)
    if (name.find(text) == std::string::npos) return false;
  return !row.entries.empty();
}

/// Whether the row holds two variables equal, x_a - x_b = 0: two entries of opposite values, both
/// bounds zero, and every entry's name containing `text` (e.g. "heel force_").
inline bool equatesTwo(const NamedRow& row, const std::string& text) {
  const auto& e = row.entries;
  return allNamed(row, text) && e.size() == 2 && e[0].second == -e[1].second && row.lower == 0 && row.upper == 0;
}

}  // namespace spacetime::test
