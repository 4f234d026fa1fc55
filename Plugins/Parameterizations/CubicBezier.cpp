#include "Plugins/Parameterizations/CubicBezier.h"

#include <algorithm>
#include <cmath>

#include "Plugins/Parameterizations/ParameterizationTools.h"

namespace spacetime {

using namespace parameterization_tools;

void CubicBezier::validate() const {
  parameterization_tools::checkMeshLimit(num_segments, "segments");
  if (num_segments < 1) throw num_segments.error("expected at least 1 segment, got " + std::to_string(num_segments));
  if (points_per_segment < 1 || points_per_segment > 5)
    throw points_per_segment.error("expected 1 to 5 points per segment, got " + std::to_string(points_per_segment));
}

void CubicBezier::initialize(int numCoordinates) {
  validate();
  n_ = numCoordinates;
}

std::vector<double> CubicBezier::evaluationTimes() const {
  std::vector<double> xi, w, s;
  gaussLegendre(points_per_segment, xi, w);
  const int M = num_segments;
  for (int j = 0; j < M; ++j)
    for (double x : xi) s.push_back((j + x) / M);
  return s;
}

std::vector<double> CubicBezier::quadratureWeights() const {
  std::vector<double> xi, w, out;
  gaussLegendre(points_per_segment, xi, w);
  for (int j = 0; j < num_segments; ++j)
    for (double wg : w) out.push_back(wg / num_segments);
  return out;
}

KinematicMaps CubicBezier::evaluationMaps(int k) const {
  std::vector<double> xi, w;
  gaussLegendre(points_per_segment, xi, w);
  return mapsAt((k / points_per_segment + xi.at(k % points_per_segment)) / num_segments, Side::Either);
}

KinematicMaps CubicBezier::mapsAt(double s, Side) const {
  const int M = num_segments;
  const double h = 1.0 / M;
  const double x = std::clamp(s, 0.0, 1.0) * M;
  const int j = std::min(static_cast<int>(std::floor(x)), M - 1);
  const double t = x - j;
  const double t2 = t * t, t3 = t2 * t;
  // Cubic Hermite basis, its first and second derivatives in t.
  const double H[4] = {2 * t3 - 3 * t2 + 1, t3 - 2 * t2 + t, -2 * t3 + 3 * t2, t3 - t2};
  const double dH[4] = {6 * t2 - 6 * t, 3 * t2 - 4 * t + 1, -6 * t2 + 6 * t, 3 * t2 - 2 * t};
  const double ddH[4] = {12 * t - 6, 6 * t - 4, -12 * t + 6, 6 * t - 2};
  const int slots[4] = {2 * j, 2 * j + 1, 2 * j + 2, 2 * j + 3};
  const double scale[4] = {1, h, 1, h};  // slopes enter multiplied by h
  std::vector<ScalarTerm> terms;
  for (int b = 0; b < 4; ++b)
    terms.push_back({slots[b], scale[b] * H[b], scale[b] * dH[b] / h, scale[b] * ddH[b] / (h * h)});
  return expandMaps(terms, n_, numVariables());
}

Eigen::VectorXd CubicBezier::fit(const std::function<Eigen::VectorXd(double s)>& q) const {
  const int M = num_segments;
  Eigen::VectorXd x(numVariables());
  for (int j = 0; j <= M; ++j) {
    const double s = uniform(j, M);
    x.segment(2 * j * n_, n_) = q(s);
    x.segment((2 * j + 1) * n_, n_) = differences(q, s, 0.25 / M).first;
  }
  return x;
}

std::vector<double> CubicBezier::outputTimes() const {
  std::vector<double> s = evaluationTimes();
  for (int j = 0; j <= num_segments; ++j) s.push_back(uniform(j, num_segments));
  std::sort(s.begin(), s.end());
  return s;
}

std::string CubicBezier::variableName(int i) const {
  const int slot = i / n_, node = slot / 2;
  return std::string(slot % 2 == 0 ? "value" : "dq/ds") + " of coordinate " + std::to_string(i % n_) +
         " at node " + std::to_string(node) + " (s = " + std::to_string(uniform(node, num_segments)) + ")";
}

}  // namespace spacetime
