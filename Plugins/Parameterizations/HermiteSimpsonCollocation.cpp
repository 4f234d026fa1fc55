#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"

#include <algorithm>
#include <cmath>

#include "Plugins/Parameterizations/ParameterizationTools.h"

namespace spacetime {

using namespace parameterization_tools;

void HermiteSimpsonCollocation::validate() const {
  if (num_intervals < 1) throw num_intervals.error("expected at least 1 interval, got " + std::to_string(num_intervals));
}

void HermiteSimpsonCollocation::initialize(int numCoordinates) {
  validate();
  n_ = numCoordinates;
}

std::vector<double> HermiteSimpsonCollocation::evaluationTimes() const {
  std::vector<double> s;
  for (int j = 0; j <= 2 * num_intervals; ++j) s.push_back(uniform(j, 2 * num_intervals));
  return s;
}

std::vector<double> HermiteSimpsonCollocation::quadratureWeights() const {
  const double h = 1.0 / num_intervals;
  std::vector<double> w(2 * num_intervals + 1);
  for (int j = 0; j <= 2 * num_intervals; ++j) w[j] = j % 2 == 1 ? 4 * h / 6 : 2 * h / 6;
  w.front() = w.back() = h / 6;
  return w;
}

KinematicMaps HermiteSimpsonCollocation::evaluationMaps(int j) const {
  return expandMaps({{3 * j, 1, 0, 0}, {3 * j + 1, 0, 1, 0}, {3 * j + 2, 0, 0, 1}}, n_, numVariables());
}

KinematicMaps HermiteSimpsonCollocation::mapsAt(double s) const {
  const int N = num_intervals;
  const double h = 1.0 / N;
  const double u = std::clamp(s, 0.0, 1.0);
  const int nearest = static_cast<int>(std::lround(u * 2 * N));
  if (std::abs(u * 2 * N - nearest) < 1e-9) return evaluationMaps(nearest);
  const int k = std::min(static_cast<int>(std::floor(u * N)), N - 1);
  const double t = u * N - k, t2 = t * t, t3 = t2 * t;
  const int j0 = 2 * k, jm = 2 * k + 1, j1 = 2 * k + 2;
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

void HermiteSimpsonCollocation::linearConstraints(SparseRows& A, Eigen::VectorXd& lower,
                                                  Eigen::VectorXd& upper) const {
  const int N = num_intervals;
  const double h = 1.0 / N;
  const int rows = 4 * N * n_;
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < N; ++k)
    for (int c = 0; c < 2; ++c)  // c = 0: q from v; c = 1: v from a
      for (int i = 0; i < n_; ++i) {
        auto col = [&](int point, int which) { return (3 * point + which) * n_ + i; };
        const int j0 = 2 * k, jm = 2 * k + 1, j1 = 2 * k + 2;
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
  A.resize(rows, numVariables());
  A.setFromTriplets(t.begin(), t.end());
  lower = Eigen::VectorXd::Zero(rows);
  upper = Eigen::VectorXd::Zero(rows);
}

std::string HermiteSimpsonCollocation::linearConstraintName(int row) const {
  const int i = row % n_, kind = (row / n_) % 4, k = row / n_ / 4;
  static const char* what[4] = {"Simpson defect of q (from dq/ds)", "Hermite midpoint of q (from dq/ds)",
                                "Simpson defect of dq/ds (from d2q/ds2)",
                                "Hermite midpoint of dq/ds (from d2q/ds2)"};
  return std::string(what[kind]) + " of coordinate " + std::to_string(i) + " on interval " + std::to_string(k);
}

Eigen::VectorXd HermiteSimpsonCollocation::fit(const std::function<Eigen::VectorXd(double s)>& q) const {
  const int N = num_intervals;
  Eigen::VectorXd x(numVariables());
  for (int j = 0; j <= 2 * N; ++j) {
    const double s = uniform(j, 2 * N);
    const auto [v, a] = differences(q, s, 0.25 / N);
    x.segment(3 * j * n_, n_) = q(s);
    x.segment((3 * j + 1) * n_, n_) = v;
    x.segment((3 * j + 2) * n_, n_) = a;
  }
  return x;
}

std::vector<double> HermiteSimpsonCollocation::outputTimes() const { return evaluationTimes(); }

std::string HermiteSimpsonCollocation::variableName(int i) const {
  static const char* what[3] = {"value", "dq/ds", "d2q/ds2"};
  const int slot = i / n_, j = slot / 3;
  const std::string where = j % 2 == 0 ? "node " + std::to_string(j / 2) : "midpoint of interval " + std::to_string(j / 2);
  return std::string(what[slot % 3]) + " of coordinate " + std::to_string(i % n_) + " at " + where +
         " (s = " + std::to_string(uniform(j, 2 * num_intervals)) + ")";
}

}  // namespace spacetime
