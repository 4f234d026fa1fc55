#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"

#include <algorithm>
#include <cmath>

#include "Core/Common/Error.h"

#include "Plugins/Parameterizations/ParameterizationTools.h"

namespace spacetime {

using namespace parameterization_tools;

void HermiteSimpsonCollocation::validate() const {
  parameterization_tools::checkMeshLimit(num_intervals, "intervals");
  if (num_intervals < 1) throw num_intervals.error("expected at least 1 interval, got " + std::to_string(num_intervals));
}

void HermiteSimpsonCollocation::initialize(int numCoordinates) {
  validate();
  n_ = numCoordinates;
  buildMesh();
}

void HermiteSimpsonCollocation::buildMesh() {
  mesh_ = PhaseMesh::refined(num_intervals, phaseBoundaries(), splits_);
  firstPoint_.assign(mesh_.numPhases() + 1, 0);
  for (int g = 0; g < mesh_.numPhases(); ++g) firstPoint_[g + 1] = firstPoint_[g] + 2 * mesh_.intervals(g) + 1;
  numPoints_ = firstPoint_.back();
}

std::vector<double> HermiteSimpsonCollocation::evaluationTimes() const {
  std::vector<double> s;
  for (int g = 0; g < mesh_.numPhases(); ++g)
    for (int j = 0; j <= 2 * mesh_.intervals(g); ++j) s.push_back(pointTime(g, j));
  return s;
}

std::vector<double> HermiteSimpsonCollocation::quadratureWeights() const {
  std::vector<double> w;
  for (int g = 0; g < mesh_.numPhases(); ++g) {
    // Simpson's h/6, 4h/6, h/6 per interval, a node's two shares added (2h/6 on a uniform mesh).
    const int N = mesh_.intervals(g);
    for (int k = 0; k < N; ++k) {
      const double h = mesh_.length(g, k);
      if (k == 0) w.push_back(h / 6);
      else w.back() += h / 6;
      w.push_back(4 * h / 6);
      w.push_back(h / 6);
    }
  }
  return w;
}

std::vector<Side> HermiteSimpsonCollocation::evaluationSides() const {
  std::vector<Side> sides(numPoints_, Side::Either);
  for (int g = 0; g + 1 < mesh_.numPhases(); ++g) {
    sides[point(g, 2 * mesh_.intervals(g))] = Side::Before;
    sides[point(g + 1, 0)] = Side::After;
  }
  return sides;
}

KinematicMaps HermiteSimpsonCollocation::evaluationMaps(int j) const {
  return expandMaps({{3 * j, 1, 0, 0}, {3 * j + 1, 0, 1, 0}, {3 * j + 2, 0, 0, 1}}, n_, numVariables());
}

double HermiteSimpsonCollocation::pointTime(int phase, int j) const {
  return j % 2 == 0 ? mesh_.node(phase, j / 2) : mesh_.midpoint(phase, j / 2);
}

void HermiteSimpsonCollocation::splitIntervals(const std::vector<int>& intervals) {
  appendSplitRound(splits_, intervals, [this] { buildMesh(); });
}

KinematicMaps HermiteSimpsonCollocation::mapsAt(double s, Side side) const {
  const auto [g, k, t] = mesh_.locate(s, side);
  const double x = (k + t) * 2;  // in half intervals
  const int nearest = static_cast<int>(std::lround(x));
  if (std::abs(x - nearest) < 1e-9) return evaluationMaps(point(g, nearest));
  const double h = mesh_.length(g, k);
  const double t2 = t * t, t3 = t2 * t;
  const int j0 = point(g, 2 * k), jm = point(g, 2 * k + 1), j1 = point(g, 2 * k + 2);
  // Cubic Hermite basis for q (slopes scaled by h), its slope in s.
  const double H00 = 2 * t3 - 3 * t2 + 1, H10 = t3 - 2 * t2 + t, H01 = -2 * t3 + 3 * t2, H11 = t3 - t2;
  // Quadratic Lagrange basis through t = 0, 1/2, 1.
  const double L0 = 2 * (t - 0.5) * (t - 1), Lm = -4 * t * (t - 1), L1 = 2 * t * (t - 0.5);
  return expandMaps({{3 * j0, H00, 0, 0},
                     {3 * j0 + 1, h * H10, L0, 0},
                     {3 * j1, H01, 0, 0},
                     {3 * j1 + 1, h * H11, L1, 0},
                     {3 * jm + 1, 0, Lm, 0},
                     {3 * j0 + 2, 0, 0, L0},
                     {3 * jm + 2, 0, 0, Lm},
                     {3 * j1 + 2, 0, 0, L1}},
                    n_, numVariables());
}

std::vector<std::pair<int, double>> HermiteSimpsonCollocation::pointInterpolation(double s, Side side) const {
  const auto [g, k, t] = mesh_.locate(s, side);
  const double x = (k + t) * 2;
  const int nearest = static_cast<int>(std::lround(x));
  if (std::abs(x - nearest) < 1e-9) return {{point(g, nearest), 1.0}};
  return {{point(g, 2 * k), 2 * (t - 0.5) * (t - 1)},
          {point(g, 2 * k + 1), -4 * t * (t - 1)},
          {point(g, 2 * k + 2), 2 * t * (t - 0.5)}};
}

std::vector<std::vector<std::pair<int, double>>> HermiteSimpsonCollocation::interpolationControlPoints() const {
  std::vector<std::vector<std::pair<int, double>>> out;
  for (int g = 0; g < mesh_.numPhases(); ++g)
    for (int k = 0; k < mesh_.intervals(g); ++k) {
      const int j0 = point(g, 2 * k);
      if (k == 0) out.push_back({{j0, 1.0}});
      out.push_back({{j0, -0.5}, {j0 + 1, 2.0}, {j0 + 2, -0.5}});
      out.push_back({{j0 + 2, 1.0}});
    }
  return out;
}

void HermiteSimpsonCollocation::linearConstraints(SparseRows& A, Eigen::VectorXd& lower,
                                                  Eigen::VectorXd& upper) const {
  const int intervals = mesh_.numIntervals(), links = mesh_.numPhases() - 1;
  const int rows = (4 * intervals + 2 * links) * n_;
  std::vector<Eigen::Triplet<double>> t;
  for (int g = 0; g < mesh_.numPhases(); ++g) {
    for (int local = 0; local < mesh_.intervals(g); ++local) {
      const int k = mesh_.firstInterval(g) + local;
      const double h = mesh_.length(g, local);
      for (int c = 0; c < 2; ++c)  // c = 0: q from v; c = 1: v from a
        for (int i = 0; i < n_; ++i) {
          auto col = [&](int point, int which) { return (3 * point + which) * n_ + i; };
          const int j0 = point(g, 2 * local), jm = j0 + 1, j1 = j0 + 2;
          const int simpson = (4 * k + 2 * c) * n_ + i, midpoint = (4 * k + 2 * c + 1) * n_ + i;
          t.emplace_back(simpson, col(j1, c), 1.0);
          t.emplace_back(simpson, col(j0, c), -1.0);
          t.emplace_back(simpson, col(j0, c + 1), -h / 6);
          t.emplace_back(simpson, col(jm, c + 1), -4 * h / 6);
          t.emplace_back(simpson, col(j1, c + 1), -h / 6);
          t.emplace_back(midpoint, col(jm, c), 1.0);
          t.emplace_back(midpoint, col(j0, c), -0.5);
          t.emplace_back(midpoint, col(j1, c), -0.5);
          t.emplace_back(midpoint, col(j0, c + 1), -h / 8);
          t.emplace_back(midpoint, col(j1, c + 1), h / 8);
        }
    }
  }
  std::vector<std::pair<int, int>> boundaryPoints;
  for (int b = 0; b < links; ++b) boundaryPoints.emplace_back(point(b, 2 * mesh_.intervals(b)), point(b + 1, 0));
  appendLinkageRows(4 * intervals * n_, n_, boundaryPoints, t);
  A.resize(rows, numVariables());
  A.setFromTriplets(t.begin(), t.end());
  lower = Eigen::VectorXd::Zero(rows);
  upper = Eigen::VectorXd::Zero(rows);
}

TrajectoryParameterization::LinearRowDescription HermiteSimpsonCollocation::describeLinearConstraint(int row) const {
  const int intervals = mesh_.numIntervals();
  if (row >= 4 * intervals * n_) return describeLinkageRow(mesh_, row - 4 * intervals * n_, n_);
  const int kind = (row / n_) % 4, k = row / n_ / 4;
  static const char* what[4] = {"Simpson defect of q (from dq/ds)", "Hermite midpoint of q (from dq/ds)",
                                "Simpson defect of dq/ds (from d2q/ds2)",
                                "Hermite midpoint of dq/ds (from d2q/ds2)"};
  const auto [begin, end] = mesh_.intervalSpan(k);
  return {what[kind], row % n_, begin, end};
}

Eigen::VectorXd HermiteSimpsonCollocation::fit(const std::function<Eigen::VectorXd(double s)>& q) const {
  Eigen::VectorXd x(numVariables());
  for (int g = 0; g < mesh_.numPhases(); ++g) {
    const int N = mesh_.intervals(g);
    for (int j = 0; j <= 2 * N; ++j) {
      const double s = pointTime(g, j);
      // A stencil a quarter of the (smaller) interval around the point wide.
      const int before = std::max((j - 1) / 2, 0), after = std::min(j / 2, N - 1);
      const double step = std::min(mesh_.scaledLength(g, before, 0.25), mesh_.scaledLength(g, after, 0.25));
      const auto [v, a] = differences(q, s, step);
      const int p = point(g, j);
      x.segment(3 * p * n_, n_) = q(s);
      x.segment((3 * p + 1) * n_, n_) = v;
      x.segment((3 * p + 2) * n_, n_) = a;
    }
  }
  return x;
}

Eigen::VectorXd HermiteSimpsonCollocation::fitMotion(
    const std::function<void(double s, Side side, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq)>&
        motion) const {
  return pointValuesOfMotion(evaluationTimes(), evaluationSides(), n_, motion);
}

std::vector<double> HermiteSimpsonCollocation::outputTimes() const {
  std::vector<double> s = evaluationTimes();
  s.erase(std::unique(s.begin(), s.end()), s.end());  // a boundary's two nodes
  return s;
}

std::string HermiteSimpsonCollocation::variableName(int i) const {
  static const char* what[3] = {"value", "dq/ds", "d2q/ds2"};
  const int slot = i / n_, j = slot / 3;
  int g = 0;
  while (g + 1 < mesh_.numPhases() && j >= firstPoint_[g + 1]) ++g;
  const int local = j - firstPoint_[g], interval = mesh_.firstInterval(g) + local / 2;
  const Side side = evaluationSides()[j];
  const std::string where = local % 2 == 1 ? "midpoint of interval " + std::to_string(interval)
                                           : "node " + std::to_string(interval) + sideSuffix(side);
  return std::string(what[slot % 3]) + " of coordinate " + std::to_string(i % n_) + " at " + where +
         " (s = " + std::to_string(pointTime(g, local)) + ")";
}

}  // namespace spacetime
