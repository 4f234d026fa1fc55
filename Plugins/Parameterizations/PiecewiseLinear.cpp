#include "Plugins/Parameterizations/PiecewiseLinear.h"

#include "Plugins/Parameterizations/ParameterizationTools.h"

#include <cmath>

namespace spacetime {

void PiecewiseLinear::validate() const {
  parameterization_tools::checkMeshLimit(num_intervals, "intervals");
  if (num_intervals < 2) throw num_intervals.error("expected at least 2 intervals, got " + std::to_string(num_intervals));
}

void PiecewiseLinear::initialize(int numCoordinates) {
  validate();
  n_ = numCoordinates;
}

std::vector<double> PiecewiseLinear::evaluationTimes() const {
  std::vector<double> s;
  for (int j = 1; j < num_intervals; ++j) s.push_back(static_cast<double>(j) / num_intervals);
  return s;
}

std::vector<double> PiecewiseLinear::quadratureWeights() const {
  return std::vector<double>(num_intervals - 1, 1.0 / num_intervals);
}

KinematicMaps PiecewiseLinear::evaluationMaps(int k) const { return mapsAt(static_cast<double>(k + 1) / num_intervals, Side::Either); }

KinematicMaps PiecewiseLinear::mapsAt(double s, Side) const {
  const int N = num_intervals;
  const double h = 1.0 / N;
  const int nv = numVariables();
  std::vector<Eigen::Triplet<double>> p, v, a;
  auto add = [&](std::vector<Eigen::Triplet<double>>& t, int node, double c) {
    for (int i = 0; i < n_; ++i) t.emplace_back(i, node * n_ + i, c);
  };
  // Second difference at interior node j (j clamped to 1..N-1).
  auto secondDifference = [&](int j, double c) {
    add(a, j - 1, c / (h * h));
    add(a, j, -2 * c / (h * h));
    add(a, j + 1, c / (h * h));
  };
  const double x = std::clamp(s, 0.0, 1.0) * N;
  const int nearest = static_cast<int>(std::lround(x));
  const bool atNode = std::abs(x - nearest) < 1e-9;
  if (atNode) {
    add(p, nearest, 1);
    if (nearest == 0) {
      add(v, 1, 1 / h), add(v, 0, -1 / h);
    } else if (nearest == N) {
      add(v, N, 1 / h), add(v, N - 1, -1 / h);
    } else {
      add(v, nearest + 1, 0.5 / h), add(v, nearest - 1, -0.5 / h);
    }
    secondDifference(std::clamp(nearest, 1, N - 1), 1);
  } else {
    const int j = std::min(static_cast<int>(std::floor(x)), N - 1);
    const double w = x - j;
    add(p, j, 1 - w), add(p, j + 1, w);
    add(v, j + 1, 1 / h), add(v, j, -1 / h);
    // q'' between interior nodes: linear between their second differences (constant outside).
    const double node = std::clamp(x, 1.0, static_cast<double>(N - 1));
    if (N == 2) {
      secondDifference(1, 1);
    } else {
      const int lo = std::min(static_cast<int>(std::floor(node)), N - 2);
      const double wa = node - lo;
      secondDifference(lo, 1 - wa);
      secondDifference(lo + 1, wa);
    }
  }
  KinematicMaps maps;
  maps.position.resize(n_, nv);
  maps.velocity.resize(n_, nv);
  maps.acceleration.resize(n_, nv);
  maps.position.setFromTriplets(p.begin(), p.end());
  maps.velocity.setFromTriplets(v.begin(), v.end());
  maps.acceleration.setFromTriplets(a.begin(), a.end());
  return maps;
}

Eigen::VectorXd PiecewiseLinear::fit(const std::function<Eigen::VectorXd(double s)>& q) const {
  Eigen::VectorXd x(numVariables());
  for (int j = 0; j <= num_intervals; ++j) x.segment(j * n_, n_) = q(static_cast<double>(j) / num_intervals);
  return x;
}

std::vector<double> PiecewiseLinear::outputTimes() const {
  std::vector<double> s;
  for (int j = 0; j <= num_intervals; ++j) s.push_back(static_cast<double>(j) / num_intervals);
  return s;
}

std::string PiecewiseLinear::variableName(int i) const {
  return "coordinate " + std::to_string(i % n_) + " at node " + std::to_string(i / n_);
}

}  // namespace spacetime
