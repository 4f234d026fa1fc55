#include "Core/Problem/LinearRows.h"

namespace spacetime {

LinearRows::LinearRows(const TrajectoryParameterization& parameterization, const std::vector<Constraint*>& constraints,
                       const VariableLayout& layout, int firstRow)
    : firstRow_(firstRow), constraints_(constraints) {
  for (size_t ci = 0; ci < constraints_.size(); ++ci) owned_.push_back(layout.ownVariables(ci));
  // The parameterization's rows, then each constraint's rows on its own variables.
  SparseRows A;
  Eigen::VectorXd lower, upper;
  std::vector<Eigen::Triplet<double>> triplets;
  std::vector<double> lo, hi;
  int row = 0;
  auto append = [&](const SparseRows& block, const Eigen::VectorXd& l, const Eigen::VectorXd& u, int firstColumn) {
    for (int r = 0; r < block.outerSize(); ++r)
      for (SparseRows::InnerIterator it(block, r); it; ++it)
        triplets.emplace_back(row + r, firstColumn + static_cast<int>(it.col()), it.value());
    lo.insert(lo.end(), l.data(), l.data() + l.size());
    hi.insert(hi.end(), u.data(), u.data() + u.size());
    row += static_cast<int>(block.rows());
  };
  parameterization.linearConstraints(A, lower, upper);
  append(A, lower, upper, 0);
  for (size_t ci = 0; ci < constraints_.size(); ++ci) {
    ownFirst_.push_back(row);
    if (!owned_[ci]) continue;
    owned_[ci]->ownLinearConstraints(A, lower, upper);
    append(A, lower, upper, layout.ownFirst(ci));
  }
  A_.resize(row, layout.numVariables());
  A_.setFromTriplets(triplets.begin(), triplets.end());
  lower_ = Eigen::Map<Eigen::VectorXd>(lo.data(), static_cast<Eigen::Index>(lo.size()));
  upper_ = Eigen::Map<Eigen::VectorXd>(hi.data(), static_cast<Eigen::Index>(hi.size()));
}

const Constraint* LinearRows::owner(int row, int& ownRow) const {
  for (size_t ci = constraints_.size(); ci-- > 0;)
    if (owned_[ci] && row >= ownFirst_[ci]) {
      ownRow = row - ownFirst_[ci];
      return constraints_[ci];
    }
  ownRow = row;
  return nullptr;
}

}  // namespace spacetime
