#include "Plugins/Parameterizations/TrapezoidalCollocation.h"

#include <algorithm>
#include <cmath>

#include "Core/Common/Error.h"

#include "Plugins/Parameterizations/ParameterizationTools.h"

namespace spacetime {

using namespace parameterization_tools;

void TrapezoidalCollocation::validate() const {
  parameterization_tools::checkMeshLimit(num_intervals, "intervals");
  if (num_intervals < 1) throw num_intervals.error("expected at least 1 interval, got " + std::to_string(num_intervals));
}

void TrapezoidalCollocation::initialize(int numCoordinates) {
  validate();
  n_ = numCoordinates;
  buildMesh();
}

void TrapezoidalCollocation::buildMesh() {
  mesh_ = PhaseMesh::refined(num_intervals, phaseBoundaries(), splits_);
  firstNode_.assign(mesh_.numPhases() + 1, 0);
  for (int g = 0; g < mesh_.numPhases(); ++g) firstNode_[g + 1] = firstNode_[g] + mesh_.intervals(g) + 1;
  numNodes_ = firstNode_.back();
}

std::vector<double> TrapezoidalCollocation::evaluationTimes() const {
  std::vector<double> s;
  for (int g = 0; g < mesh_.numPhases(); ++g)
    for (int k = 0; k <= mesh_.intervals(g); ++k) s.push_back(mesh_.node(g, k));
  return s;
}

std::vector<double> TrapezoidalCollocation::quadratureWeights() const {
  std::vector<double> w;
  for (int g = 0; g < mesh_.numPhases(); ++g) {
    // h/2 at each end of an interval, a node's two shares added (h on a uniform mesh).
    for (int k = 0; k < mesh_.intervals(g); ++k) {
      const double h = mesh_.length(g, k);
      if (k == 0) w.push_back(h / 2);
      else w.back() += h / 2;
      w.push_back(h / 2);
    }
  }
  return w;
}

std::vector<Side> TrapezoidalCollocation::evaluationSides() const {
  std::vector<Side> sides(numNodes_, Side::Either);
  for (int g = 0; g + 1 < mesh_.numPhases(); ++g) {
    sides[node(g, mesh_.intervals(g))] = Side::Before;
    sides[node(g + 1, 0)] = Side::After;
  }
  return sides;
}

KinematicMaps TrapezoidalCollocation::evaluationMaps(int k) const {
  return expandMaps({{3 * k, 1, 0, 0}, {3 * k + 1, 0, 1, 0}, {3 * k + 2, 0, 0, 1}}, n_, numVariables());
}

void TrapezoidalCollocation::splitIntervals(const std::vector<int>& intervals) {
  appendSplitRound(splits_, intervals, [this] { buildMesh(); });
}

KinematicMaps TrapezoidalCollocation::mapsAt(double s, Side side) const {
  const auto [g, k, w] = mesh_.locate(s, side);
  const int nearest = static_cast<int>(std::lround(k + w));
  if (std::abs(k + w - nearest) < 1e-9) return evaluationMaps(node(g, nearest));
  const double h = mesh_.length(g, k), tau = w * h;
  const int first = node(g, k);
  const int q0 = 3 * first, v0 = 3 * first + 1, a0 = 3 * first + 2, v1 = 3 * first + 4, a1 = 3 * first + 5;
  return expandMaps({{q0, 1, 0, 0},
                     {v0, tau - tau * tau / (2 * h), 1 - w, 0},
                     {v1, tau * tau / (2 * h), w, 0},
                     {a0, 0, 0, 1 - w},
                     {a1, 0, 0, w}},
                    n_, numVariables());
}

std::vector<std::pair<int, double>> TrapezoidalCollocation::pointInterpolation(double s, Side side) const {
  const auto [g, k, w] = mesh_.locate(s, side);
  const int nearest = static_cast<int>(std::lround(k + w));
  if (std::abs(k + w - nearest) < 1e-9) return {{node(g, nearest), 1.0}};
  return {{node(g, k), 1 - w}, {node(g, k + 1), w}};
}

void TrapezoidalCollocation::linearConstraints(SparseRows& A, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  const int intervals = mesh_.numIntervals(), links = mesh_.numPhases() - 1;
  const int rows = (2 * intervals + 2 * links) * n_;
  std::vector<Eigen::Triplet<double>> t;
  for (int g = 0; g < mesh_.numPhases(); ++g) {
    for (int local = 0; local < mesh_.intervals(g); ++local) {
      const int k = mesh_.firstInterval(g) + local, first = node(g, local);
      const double h = mesh_.length(g, local);
      for (int c = 0; c < 2; ++c)  // c = 0: q from v; c = 1: v from a
        for (int i = 0; i < n_; ++i) {
          const int r = (2 * k + c) * n_ + i;
          auto col = [&](int nodeIndex, int which) { return (3 * nodeIndex + which) * n_ + i; };
          t.emplace_back(r, col(first + 1, c), 1.0);
          t.emplace_back(r, col(first, c), -1.0);
          t.emplace_back(r, col(first, c + 1), -h / 2);
          t.emplace_back(r, col(first + 1, c + 1), -h / 2);
        }
    }
  }
  std::vector<std::pair<int, int>> boundaryNodes;
  for (int b = 0; b < links; ++b) boundaryNodes.emplace_back(node(b, mesh_.intervals(b)), node(b + 1, 0));
  appendLinkageRows(2 * intervals * n_, n_, boundaryNodes, t);
  A.resize(rows, numVariables());
  A.setFromTriplets(t.begin(), t.end());
  lower = Eigen::VectorXd::Zero(rows);
  upper = Eigen::VectorXd::Zero(rows);
}

TrajectoryParameterization::LinearRowDescription TrapezoidalCollocation::describeLinearConstraint(int row) const {
  const int intervals = mesh_.numIntervals();
  if (row >= 2 * intervals * n_) return describeLinkageRow(mesh_, row - 2 * intervals * n_, n_);
  const int c = (row / n_) % 2, k = row / n_ / 2;
  const auto [begin, end] = mesh_.intervalSpan(k);
  return {std::string("trapezoidal defect of ") + (c == 0 ? "q (from dq/ds)" : "dq/ds (from d2q/ds2)"), row % n_,
          begin, end};
}

Eigen::VectorXd TrapezoidalCollocation::fit(const std::function<Eigen::VectorXd(double s)>& q) const {
  Eigen::VectorXd x(numVariables());
  for (int g = 0; g < mesh_.numPhases(); ++g) {
    const int N = mesh_.intervals(g);
    for (int k = 0; k <= N; ++k) {
      const double s = mesh_.node(g, k);
      // A stencil a quarter of the (smaller) interval around the node wide.
      const double step = std::min(mesh_.scaledLength(g, std::max(k - 1, 0), 0.25),
                                   mesh_.scaledLength(g, std::min(k, N - 1), 0.25));
      const auto [v, a] = differences(q, s, step);
      const int p = node(g, k);
      x.segment(3 * p * n_, n_) = q(s);
      x.segment((3 * p + 1) * n_, n_) = v;
      x.segment((3 * p + 2) * n_, n_) = a;
    }
  }
  return x;
}

Eigen::VectorXd TrapezoidalCollocation::fitMotion(
    const std::function<void(double s, Side side, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq)>&
        motion) const {
  return pointValuesOfMotion(evaluationTimes(), evaluationSides(), n_, motion);
}

std::vector<double> TrapezoidalCollocation::outputTimes() const {
  std::vector<double> s;
  for (int g = 0; g < mesh_.numPhases(); ++g)
    for (int j = g == 0 ? 0 : 1; j <= 2 * mesh_.intervals(g); ++j)
      s.push_back(j % 2 == 0 ? mesh_.node(g, j / 2) : mesh_.midpoint(g, j / 2));
  return s;
}

std::string TrapezoidalCollocation::variableName(int i) const {
  static const char* what[3] = {"value", "dq/ds", "d2q/ds2"};
  const int slot = i / n_, k = slot / 3;
  int g = 0;
  while (g + 1 < mesh_.numPhases() && k >= firstNode_[g + 1]) ++g;
  const int local = k - firstNode_[g];
  const Side side = evaluationSides()[k];
  return std::string(what[slot % 3]) + " of coordinate " + std::to_string(i % n_) + " at node " +
         std::to_string(mesh_.firstInterval(g) + local) + sideSuffix(side) +
         " (s = " + std::to_string(mesh_.node(g, local)) + ")";
}

}  // namespace spacetime
