#include "Plugins/Parameterizations/PhaseMesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "Core/Common/Error.h"

namespace spacetime {

PhaseMesh::PhaseMesh(int numIntervals, const std::vector<double>& boundaries) {
  edges_ = {0.0};
  edges_.insert(edges_.end(), boundaries.begin(), boundaries.end());
  edges_.push_back(1.0);
  const int G = static_cast<int>(edges_.size()) - 1;
  // Largest remainder: each phase its whole share, then one more to the largest fractions.
  std::vector<double> share(G);
  std::vector<int> count(G, 0);
  for (int g = 0; g < G; ++g) {
    share[g] = numIntervals * (edges_[g + 1] - edges_[g]);
    count[g] = static_cast<int>(std::floor(share[g]));
  }
  std::vector<int> order(G);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return share[a] - count[a] > share[b] - count[b]; });
  int missing = numIntervals - std::accumulate(count.begin(), count.end(), 0);
  for (int g : order)
    if (missing-- > 0) ++count[g];
  knots_.assign(G, {});
  denominator_.assign(G, 1);
  for (int g = 0; g < G; ++g) {
    denominator_[g] = std::max(count[g], 1);
    for (long long k = 0; k <= denominator_[g]; ++k) knots_[g].push_back(k);
  }
  countIntervals();
}

PhaseMesh PhaseMesh::refined(int numIntervals, const std::vector<double>& boundaries,
                             const std::vector<std::vector<int>>& splits) {
  PhaseMesh mesh(numIntervals, boundaries);
  for (const std::vector<int>& round : splits) mesh = mesh.split(round);
  return mesh;
}

void PhaseMesh::countIntervals() {
  firstInterval_.assign(numPhases() + 1, 0);
  for (int g = 0; g < numPhases(); ++g) firstInterval_[g + 1] = firstInterval_[g] + intervals(g);
}

double PhaseMesh::at(int phase, long long index, long long parts) const {
  const double fraction = index == parts ? 1.0 : static_cast<double>(index) / static_cast<double>(parts);
  return index == parts ? end(phase) : start(phase) + (end(phase) - start(phase)) * fraction;
}

PhaseMesh::Location PhaseMesh::locate(double s, Side side) const {
  const int g = phaseAt(s, side), N = intervals(g);
  const double u = std::clamp((s - start(g)) / (end(g) - start(g)), 0.0, 1.0);
  const double x = u * static_cast<double>(denominator_[g]);  // in the phase's finest steps
  const std::vector<long long>& k = knots_[g];
  // The last knot at or before x, but never the phase's end.
  const int i = std::clamp(static_cast<int>(std::upper_bound(k.begin(), k.end(), static_cast<long long>(std::floor(x))) -
                                            k.begin()) - 1,
                           0, N - 1);
  return {g, i, (x - static_cast<double>(k[i])) / static_cast<double>(span(g, i))};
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

std::pair<double, double> PhaseMesh::intervalSpan(int k) const {
  int g = 0;
  while (g + 1 < numPhases() && k >= firstInterval(g + 1)) ++g;
  const int local = k - firstInterval(g);
  return {node(g, local), node(g, local + 1)};
}

std::vector<double> PhaseMesh::knots() const {
  std::vector<double> out;
  for (int g = 0; g < numPhases(); ++g)
    for (int i = g == 0 ? 0 : 1; i <= intervals(g); ++i) out.push_back(node(g, i));
  return out;
}

PhaseMesh PhaseMesh::split(const std::vector<int>& intervals) const {
  std::vector<std::vector<bool>> halve(numPhases());
  for (int g = 0; g < numPhases(); ++g) halve[g].assign(this->intervals(g), false);
  for (int global : intervals) {
    if (global < 0 || global >= numIntervals())
      throw Error("PhaseMesh::split: interval " + std::to_string(global) + " outside the mesh of " +
                  std::to_string(numIntervals()) + " intervals");
    const int g = static_cast<int>(std::upper_bound(firstInterval_.begin(), firstInterval_.end(), global) -
                                   firstInterval_.begin()) - 1;
    halve[g][global - firstInterval_[g]] = true;
  }
  PhaseMesh out = *this;
  for (int g = 0; g < numPhases(); ++g) {
    if (std::find(halve[g].begin(), halve[g].end(), true) == halve[g].end()) continue;
    // Twice the resolution, so every old knot and every new middle is an integer index.
    std::vector<long long>& k = out.knots_[g];
    k.clear();
    for (int i = 0; i < this->intervals(g); ++i) {
      k.push_back(2 * knots_[g][i]);
      if (halve[g][i]) k.push_back(knots_[g][i] + knots_[g][i + 1]);
    }
    k.push_back(2 * knots_[g].back());
    out.denominator_[g] = 2 * denominator_[g];
  }
  out.countIntervals();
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

TrajectoryParameterization::LinearRowDescription describeLinkageRow(const PhaseMesh& mesh, int row, int n) {
  const int b = row / n / 2, c = (row / n) % 2;
  return {std::string("continuity of ") + (c == 0 ? "q" : "dq/ds") + " across a phase boundary", row % n, mesh.end(b),
          mesh.end(b)};
}

std::string sideSuffix(Side side) {
  return side == Side::Before  ? " (the end of the phase before it)"
         : side == Side::After ? " (the start of the phase after it)"
                               : "";
}

}  // namespace spacetime
