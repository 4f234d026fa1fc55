#include "Core/Problem/LinearRows.h"

#include <tuple>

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
  // d . (F(before-) - F(after+)) = 0 for the marker's force summed over every constraint's
  // variables, without the variables their bounds fix (a planar contact's out-of-plane force).
  std::vector<Eigen::VectorXd> ownLower(constraints_.size()), ownUpper(constraints_.size());
  for (size_t cj = 0; cj < constraints_.size(); ++cj)
    if (owned_[cj]) owned_[cj]->ownVariableBounds(ownLower[cj], ownUpper[cj]);
  auto appendContinuity = [&](const ForceContinuity& c) {
    for (const Eigen::Vector3d& d : c.directions) {
      std::vector<Eigen::Triplet<double>> entries;
      for (size_t cj = 0; cj < constraints_.size(); ++cj) {
        if (!owned_[cj]) continue;
        for (const auto& [time, side, sign] : {std::tuple{c.before, Side::Before, 1.0}, std::tuple{c.after, Side::After, -1.0}}) {
          std::vector<MarkerForceMap> forces;
          owned_[cj]->markerForces(time, side, forces);
          for (const MarkerForceMap& f : forces) {
            if (f.marker != c.marker) continue;
            const Eigen::RowVectorXd along = d.transpose() * f.map;
            for (int k = 0; k < along.size(); ++k)
              if (along[k] != 0 && ownLower[cj][k] < ownUpper[cj][k])
                entries.emplace_back(row, layout.ownFirst(cj) + k, sign * along[k]);
          }
        }
      }
      if (entries.empty()) continue;
      triplets.insert(triplets.end(), entries.begin(), entries.end());
      lo.push_back(0);
      hi.push_back(0);
      ++row;
    }
  };
  parameterization.linearConstraints(A, lower, upper);
  append(A, lower, upper, 0);
  for (size_t ci = 0; ci < constraints_.size(); ++ci) {
    ownFirst_.push_back(row);
    if (owned_[ci]) {
      owned_[ci]->ownLinearConstraints(A, lower, upper);
      append(A, lower, upper, layout.ownFirst(ci));
    }
    for (const ForceContinuity& c : constraints_[ci]->forceContinuities()) appendContinuity(c);
  }
  ownFirst_.push_back(row);
  A_.resize(row, layout.numVariables());
  A_.setFromTriplets(triplets.begin(), triplets.end());
  lower_ = Eigen::Map<Eigen::VectorXd>(lo.data(), static_cast<Eigen::Index>(lo.size()));
  upper_ = Eigen::Map<Eigen::VectorXd>(hi.data(), static_cast<Eigen::Index>(hi.size()));
}

const Constraint* LinearRows::owner(int row, int& ownRow) const {
  for (size_t ci = constraints_.size(); ci-- > 0;)
    if (row >= ownFirst_[ci] && row < ownFirst_[ci + 1]) {
      ownRow = row - ownFirst_[ci];
      return constraints_[ci];
    }
  ownRow = row;
  return nullptr;
}

}  // namespace spacetime
