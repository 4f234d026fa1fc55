#include "Plugins/Parameterizations/TrapezoidalCollocation.h"

#include <algorithm>
#include <cmath>

#include "Plugins/Parameterizations/ParameterizationTools.h"

namespace spacetime {

using namespace parameterization_tools;

void TrapezoidalCollocation::validate() const {
  if (num_intervals < 1) throw num_intervals.error("expected at least 1 interval, got " + std::to_string(num_intervals));
}

void TrapezoidalCollocation::initialize(int numCoordinates) {
  validate();
  n_ = numCoordinates;
}

std::vector<double> TrapezoidalCollocation::evaluationTimes() const {
  std::vector<double> s;
  for (int k = 0; k <= num_intervals; ++k) s.push_back(uniform(k, num_intervals));
  return s;
}

std::vector<double> TrapezoidalCollocation::quadratureWeights() const {
  const double h = 1.0 / num_intervals;
  std::vector<double> w(num_intervals + 1, h);
  w.front() = w.back() = h / 2;
  return w;
}

KinematicMaps TrapezoidalCollocation::evaluationMaps(int k) const {
  return expandMaps({{3 * k, 1, 0, 0}, {3 * k + 1, 0, 1, 0}, {3 * k + 2, 0, 0, 1}}, n_, numVariables());
}

KinematicMaps TrapezoidalCollocation::mapsAt(double s) const {
  const int N = num_intervals;
  const double h = 1.0 / N;
  const double x = std::clamp(s, 0.0, 1.0) * N;
  const int nearest = static_cast<int>(std::lround(x));
  if (std::abs(x - nearest) < 1e-9) return evaluationMaps(nearest);
  const int k = std::min(static_cast<int>(std::floor(x)), N - 1);
  const double w = x - k, tau = w * h;
  const int q0 = 3 * k, v0 = 3 * k + 1, a0 = 3 * k + 2, v1 = 3 * k + 4, a1 = 3 * k + 5;
  return expandMaps({{q0, 1, 0, 0},
                     {v0, tau - tau * tau / (2 * h), 1 - w, 0},
                     {v1, tau * tau / (2 * h), w, 0},
                     {a0, 0, 0, 1 - w},
                     {a1, 0, 0, w}},
                    n_, numVariables());
}

void TrapezoidalCollocation::linearConstraints(SparseRows& A, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  const int N = num_intervals;
  const double h = 1.0 / N;
  const int rows = 2 * N * n_;
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < N; ++k)
    for (int c = 0; c < 2; ++c)  // c = 0: q from v; c = 1: v from a
      for (int i = 0; i < n_; ++i) {
        const int r = (2 * k + c) * n_ + i;
        auto col = [&](int node, int which) { return (3 * node + which) * n_ + i; };
        t.emplace_back(r, col(k + 1, c), 1.0);
        t.emplace_back(r, col(k, c), -1.0);
        t.emplace_back(r, col(k, c + 1), -h / 2);
        t.emplace_back(r, col(k + 1, c + 1), -h / 2);
      }
  A.resize(rows, numVariables());
  A.setFromTriplets(t.begin(), t.end());
  lower = Eigen::VectorXd::Zero(rows);
  upper = Eigen::VectorXd::Zero(rows);
}

std::string TrapezoidalCollocation::linearConstraintName(int row) const {
  const int i = row % n_, c = (row / n_) % 2, k = row / n_ / 2;
  return std::string("trapezoidal defect of ") + (c == 0 ? "q (from dq/ds)" : "dq/ds (from d2q/ds2)") +
         " of coordinate " + std::to_string(i) + " on interval " + std::to_string(k);
}

Eigen::VectorXd TrapezoidalCollocation::fit(const std::function<Eigen::VectorXd(double s)>& q) const {
  const int N = num_intervals;
  Eigen::VectorXd x(numVariables());
  for (int k = 0; k <= N; ++k) {
    const double s = uniform(k, N);
    const auto [v, a] = differences(q, s, 0.25 / N);
    x.segment(3 * k * n_, n_) = q(s);
    x.segment((3 * k + 1) * n_, n_) = v;
    x.segment((3 * k + 2) * n_, n_) = a;
  }
  return x;
}

std::vector<double> TrapezoidalCollocation::outputTimes() const {
  std::vector<double> s;
  for (int j = 0; j <= 2 * num_intervals; ++j) s.push_back(uniform(j, 2 * num_intervals));
  return s;
}

std::string TrapezoidalCollocation::variableName(int i) const {
  static const char* what[3] = {"value", "dq/ds", "d2q/ds2"};
  const int slot = i / n_, k = slot / 3;
  return std::string(what[slot % 3]) + " of coordinate " + std::to_string(i % n_) + " at node " + std::to_string(k) +
         " (s = " + std::to_string(uniform(k, num_intervals)) + ")";
}

}  // namespace spacetime
