#pragma once
/// @file Small helpers shared by the built-in parameterizations (not a component): Gauss-Legendre
/// rules, maps built from per-coordinate scalar stencils, and derivatives of a sampled q(s).
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "Core/Common/InputLimits.h"
#include "Core/Problem/TrajectoryParameterization.h"

namespace spacetime::parameterization_tools {

/// Throws at `size`'s line when the mesh it sets (of `unit`: intervals, segments, control points)
/// is above inputLimits().intervals: refused before its variables are allocated.
inline void checkMeshLimit(const Property<int>& size, const char* unit) {
  const int limit = inputLimits().intervals;
  if (size > limit) throw size.error(std::to_string(size.get()) + " " + unit + ", " + limitText(limit, unit, "intervals"));
}

/// Gauss-Legendre rule with `count` points on [0, 1] (weights sum to 1; exact for degree
/// 2 count - 1). Newton iteration on the Legendre polynomial (Golub and Welsch give the same).
inline void gaussLegendre(int count, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.assign(count, 0);
  weights.assign(count, 0);
  const double pi = 3.14159265358979323846;
  // P_count(x) and its derivative by the three-term recurrence.
  auto legendre = [count](double x, double& pn, double& dpn) {
    double p0 = 1, p1 = x;
    for (int k = 2; k <= count; ++k) {
      const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    pn = p1;
    dpn = count * (x * p1 - p0) / (x * x - 1);
  };
  for (int i = 0; i < count; ++i) {
    double x = std::cos(pi * (i + 0.75) / (count + 0.5)), pn = 0, dpn = 1;
    for (int it = 0; it < 100; ++it) {
      legendre(x, pn, dpn);
      const double dx = pn / dpn;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    legendre(x, pn, dpn);
    // Ascending on [0, 1]; 2 / ((1 - x^2) P'^2) on [-1, 1], halved.
    nodes[count - 1 - i] = 0.5 * (1 + x);
    weights[count - 1 - i] = 1.0 / ((1 - x * x) * dpn * dpn);
  }
}

/// One term of a scalar stencil: variable slot `slot` enters q, dq/ds, d2q/ds2 with these
/// coefficients. Coordinate i of slot j is variable j * n + i (slot-major).
struct ScalarTerm {
  int slot;
  double p, v, a;
};

/// The maps of a scalar stencil applied to each of n coordinates. Built row by row: Eigen's
/// setFromTriplets on a row-major matrix goes through a column-major copy with numVariables
/// columns, which made every off-point query (the verifier's replay, the soundness grid) cost
/// O(numVariables) instead of O(terms).
inline KinematicMaps expandMaps(const std::vector<ScalarTerm>& terms, int n, int numVariables) {
  KinematicMaps maps;
  SparseRows* targets[3] = {&maps.position, &maps.velocity, &maps.acceleration};
  for (int m = 0; m < 3; ++m) {
    SparseRows& map = *targets[m];
    map.resize(n, numVariables);
    map.reserve(Eigen::VectorXi::Constant(n, static_cast<int>(terms.size())));
    for (const ScalarTerm& t : terms) {
      const double c = m == 0 ? t.p : m == 1 ? t.v : t.a;
      if (c == 0) continue;
      for (int i = 0; i < n; ++i) map.coeffRef(i, t.slot * n + i) += c;
    }
    map.makeCompressed();
  }
  return maps;
}

/// Fornberg's (1988, Math. Comp. 51) weights: c[m][j] is the weight of f(x_j) in the m-th
/// derivative at z of the polynomial interpolating f at the nodes x (m = 0..maxOrder).
inline std::vector<std::vector<double>> fornbergWeights(double z, const std::vector<double>& x, int maxOrder) {
  const int n = static_cast<int>(x.size());
  std::vector<std::vector<double>> c(maxOrder + 1, std::vector<double>(n, 0));
  double c1 = 1, c4 = x[0] - z;
  c[0][0] = 1;
  for (int i = 1; i < n; ++i) {
    const int mn = std::min(i, maxOrder);
    double c2 = 1;
    const double c5 = c4;
    c4 = x[i] - z;
    for (int j = 0; j < i; ++j) {
      const double c3 = x[i] - x[j];
      c2 *= c3;
      if (j == i - 1) {
        for (int k = mn; k >= 1; --k) c[k][i] = c1 * (k * c[k - 1][i - 1] - c5 * c[k][i - 1]) / c2;
        c[0][i] = -c1 * c5 * c[0][i - 1] / c2;
      }
      for (int k = mn; k >= 1; --k) c[k][j] = (c4 * c[k][j] - k * c[k - 1][j]) / c3;
      c[0][j] = c4 * c[0][j] / c3;
    }
    c1 = c2;
  }
  return c;
}

/// dq/ds and d2q/ds2 of q at s, from the quartic through 5 samples spaced `step` apart, centred
/// on s where they fit in [0, 1] and shifted inside at the ends (q is never sampled outside
/// [0, 1]). Error O(step^4) in dq/ds, O(step^3) in d2q/ds2 (O(step^4) where centred).
inline std::pair<Eigen::VectorXd, Eigen::VectorXd> differences(const std::function<Eigen::VectorXd(double)>& q,
                                                              double s, double step) {
  if (4 * step >= 1) step = 0.25;  // the stencil spans at most [0, 1]
  const double first = std::clamp(s - 2 * step, 0.0, 1.0 - 4 * step);
  std::vector<double> x(5);
  for (int j = 0; j < 5; ++j) x[j] = j == 4 ? std::min(1.0, first + 4 * step) : first + j * step;
  const auto c = fornbergWeights(s, x, 2);
  Eigen::VectorXd v, a;
  for (int j = 0; j < 5; ++j) {
    const Eigen::VectorXd f = q(x[j]);
    if (j == 0) v = Eigen::VectorXd::Zero(f.size()), a = Eigen::VectorXd::Zero(f.size());
    v += c[1][j] * f;
    a += c[2][j] * f;
  }
  return {v, a};
}

/// Normalized time at `index` of `count` equal parts of [0, 1], exactly 1 at the end.
inline double uniform(int index, int count) { return index == count ? 1.0 : static_cast<double>(index) / count; }

/// A collocation scheme's variables, (3 p + c) n + i for point p (c = 0: q, 1: dq/ds, 2: d2q/ds2;
/// coordinate i of n), taken from a motion at its points' times and sides.
inline Eigen::VectorXd pointValuesOfMotion(
    const std::vector<double>& times, const std::vector<Side>& sides, int n,
    const std::function<void(double s, Side side, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq)>&
        motion) {
  Eigen::VectorXd x(3 * static_cast<Eigen::Index>(times.size()) * n), q, dq, ddq;
  for (size_t p = 0; p < times.size(); ++p) {
    motion(times[p], sides[p], q, dq, ddq);
    x.segment(3 * p * n, n) = q;
    x.segment((3 * p + 1) * n, n) = dq;
    x.segment((3 * p + 2) * n, n) = ddq;
  }
  return x;
}

}  // namespace spacetime::parameterization_tools
