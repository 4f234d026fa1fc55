#include "Plugins/Parameterizations/PhaseMesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace spacetime {

PhaseMesh::PhaseMesh(int numIntervals, const std::vector<double>& boundaries) {
  edges_ = {0.0};
  edges_.insert(edges_.end(), boundaries.begin(), boundaries.end());
  edges_.push_back(1.0);
  const int G = static_cast<int>(edges_.size()) - 1;
  // Largest remainder: each phase its whole share, then one more to the largest fractions.
  std::vector<double> share(G);
  count_.assign(G, 0);
  for (int g = 0; g < G; ++g) {
    share[g] = numIntervals * (edges_[g + 1] - edges_[g]);
    count_[g] = static_cast<int>(std::floor(share[g]));
  }
  std::vector<int> order(G);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return share[a] - count_[a] > share[b] - count_[b]; });
  int missing = numIntervals - std::accumulate(count_.begin(), count_.end(), 0);
  for (int g : order)
    if (missing-- > 0) ++count_[g];
  for (int& c : count_) c = std::max(c, 1);
  firstInterval_.assign(G + 1, 0);
  for (int g = 0; g < G; ++g) firstInterval_[g + 1] = firstInterval_[g] + count_[g];
}

double PhaseMesh::at(int phase, int index, int parts) const {
  const double fraction = index == parts ? 1.0 : static_cast<double>(index) / parts;
  return index == parts ? end(phase) : start(phase) + (end(phase) - start(phase)) * fraction;
}

int PhaseMesh::phaseAt(double s, Side side) const {
  const int G = numPhases();
  for (int g = 0; g + 1 < G; ++g) {
    const double boundary = end(g);
    if (std::abs(s - boundary) <= 1e-12) return side == Side::Before ? g : g + 1;
    if (s < boundary) return g;
  }
  return G - 1;
}

std::vector<double> PhaseMesh::knots() const {
  std::vector<double> out;
  for (int g = 0; g < numPhases(); ++g)
    for (int i = g == 0 ? 0 : 1; i <= count_[g]; ++i) out.push_back(at(g, i, count_[g]));
  return out;
}

void appendLinkageRows(int firstRow, int n, const std::vector<std::pair<int, int>>& boundaryPoints,
                       std::vector<Eigen::Triplet<double>>& triplets) {
  for (size_t b = 0; b < boundaryPoints.size(); ++b)
    for (int c = 0; c < 2; ++c)
      for (int i = 0; i < n; ++i) {
        const int row = firstRow + (2 * static_cast<int>(b) + c) * n + i;
        triplets.emplace_back(row, (3 * boundaryPoints[b].first + c) * n + i, 1.0);
        triplets.emplace_back(row, (3 * boundaryPoints[b].second + c) * n + i, -1.0);
      }
}

std::string linkageRowName(const PhaseMesh& mesh, int row, int n) {
  const int b = row / n / 2, c = (row / n) % 2;
  return std::string("continuity of ") + (c == 0 ? "q" : "dq/ds") + " of coordinate " + std::to_string(row % n) +
         " across the phase boundary at s = " + std::to_string(mesh.end(b));
}

std::string sideSuffix(Side side) {
  return side == Side::Before  ? " (the end of the phase before it)"
         : side == Side::After ? " (the start of the phase after it)"
                               : "";
}

}  // namespace spacetime
