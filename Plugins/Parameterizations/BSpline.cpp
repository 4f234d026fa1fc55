#include "Plugins/Parameterizations/BSpline.h"

#include <algorithm>
#include <cmath>

#include "Plugins/Parameterizations/ParameterizationTools.h"

namespace spacetime {

using namespace parameterization_tools;

void BSpline::validate() const {
  parameterization_tools::checkMeshLimit(num_control_points, "control points");
  if (degree < 3 || degree > 5) throw degree.error("expected a degree from 3 to 5, got " + std::to_string(degree));
  if (points_per_span < 1 || points_per_span > 6)
    throw points_per_span.error("expected 1 to 6 points per span, got " + std::to_string(points_per_span));
  if (num_control_points < degree + 1)
    throw num_control_points.error("expected at least degree + 1 = " + std::to_string(degree + 1) +
                                   " control points, got " + std::to_string(num_control_points));
}

void BSpline::initialize(int numCoordinates) {
  validate();
  n_ = numCoordinates;
}

std::vector<double> BSpline::knots() const {
  const int m = num_control_points, p = degree, L = numSpans();
  std::vector<double> U(m + p + 1);
  for (int i = 0; i < m + p + 1; ++i) U[i] = i <= p ? 0.0 : i >= m ? 1.0 : static_cast<double>(i - p) / L;
  return U;
}

int BSpline::basisAt(double s, std::vector<std::vector<double>>& ders) const {
  const int p = degree, L = numSpans(), nd = 2;
  const std::vector<double> U = knots();
  const double u = std::clamp(s, 0.0, 1.0);
  // Knot span: U[span] <= u < U[span + 1] (the last span includes u = 1).
  const int span = p + std::min(static_cast<int>(std::floor(u * L)), L - 1);
  // Piegl and Tiller A2.3: basis functions (Cox-de Boor) and their derivatives (de Boor).
  std::vector<std::vector<double>> ndu(p + 1, std::vector<double>(p + 1, 0)), a(2, std::vector<double>(p + 1, 0));
  std::vector<double> left(p + 1, 0), right(p + 1, 0);
  ndu[0][0] = 1;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - U[span + 1 - j];
    right[j] = U[span + j] - u;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  ders.assign(nd + 1, std::vector<double>(p + 1, 0));
  for (int j = 0; j <= p; ++j) ders[0][j] = ndu[j][p];
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1;
    for (int k = 1; k <= nd; ++k) {
      double d = 0;
      const int rk = r - k, pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = r - 1 <= pk ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k][r] = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int k = 1; k <= nd; ++k) {
    for (int j = 0; j <= p; ++j) ders[k][j] *= factor;
    factor *= p - k;
  }
  return span - p;
}

std::vector<double> BSpline::evaluationTimes() const {
  std::vector<double> xi, w, s;
  gaussLegendre(points_per_span, xi, w);
  const int L = numSpans();
  for (int k = 0; k < L; ++k)
    for (double x : xi) s.push_back((k + x) / L);
  return s;
}

std::vector<double> BSpline::quadratureWeights() const {
  std::vector<double> xi, w, out;
  gaussLegendre(points_per_span, xi, w);
  for (int k = 0; k < numSpans(); ++k)
    for (double wg : w) out.push_back(wg / numSpans());
  return out;
}

KinematicMaps BSpline::evaluationMaps(int k) const {
  std::vector<double> xi, w;
  gaussLegendre(points_per_span, xi, w);
  return mapsAt((k / points_per_span + xi.at(k % points_per_span)) / numSpans(), Side::Either);
}

KinematicMaps BSpline::mapsAt(double s, Side) const {
  std::vector<std::vector<double>> basis;
  const int first = basisAt(s, basis);
  std::vector<ScalarTerm> terms;
  for (int r = 0; r <= degree; ++r) terms.push_back({first + r, basis[0][r], basis[1][r], basis[2][r]});
  return expandMaps(terms, n_, numVariables());
}

Eigen::VectorXd BSpline::fit(const std::function<Eigen::VectorXd(double s)>& q) const {
  const int m = num_control_points, L = numSpans();
  std::vector<double> xi, w, samples;
  gaussLegendre(degree + 1, xi, w);
  for (int k = 0; k <= L; ++k) samples.push_back(uniform(k, L));
  for (int k = 0; k < L; ++k)
    for (double x : xi) samples.push_back((k + x) / L);
  const int S = static_cast<int>(samples.size());
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(S, m), Q(S, n_);
  std::vector<std::vector<double>> basis;
  for (int r = 0; r < S; ++r) {
    const int first = basisAt(samples[r], basis);
    for (int c = 0; c <= degree; ++c) B(r, first + c) = basis[0][c];
    Q.row(r) = q(samples[r]).transpose();
  }
  const Eigen::MatrixXd C = B.colPivHouseholderQr().solve(Q);  // m x n
  Eigen::VectorXd x(numVariables());
  for (int j = 0; j < m; ++j) x.segment(j * n_, n_) = C.row(j).transpose();
  return x;
}

std::vector<double> BSpline::outputTimes() const {
  std::vector<double> s = evaluationTimes();
  for (int k = 0; k <= numSpans(); ++k) s.push_back(uniform(k, numSpans()));
  std::sort(s.begin(), s.end());
  return s;
}

std::string BSpline::variableName(int i) const {
  return "control point " + std::to_string(i / n_) + " of coordinate " + std::to_string(i % n_);
}

}  // namespace spacetime
