#include "Tests/Support/ParameterizationChecks.h"

#include <algorithm>
#include <cmath>

namespace spacetime::test {

TestFunction polynomial(int degree) {
  // Coefficients of coordinate i: c_k = (k + 1 + i) / (k + 2) * (-1)^k.
  auto coefficient = [](int i, int k) { return (k + 1.0 + i) / (k + 2.0) * (k % 2 ? -1 : 1); };
  auto eval = [degree, coefficient](int derivative) {
    return [degree, coefficient, derivative](double s) {
      Eigen::VectorXd out = Eigen::VectorXd::Zero(2);
      for (int i = 0; i < 2; ++i)
        for (int k = derivative; k <= degree; ++k) {
          double factor = 1;
          for (int d = 0; d < derivative; ++d) factor *= k - d;
          out[i] += coefficient(i, k) * factor * std::pow(s, k - derivative);
        }
      return out;
    };
  };
  return {eval(0), eval(1), eval(2)};
}

TestFunction smooth() {
  auto q = [](double s) { return Eigen::Vector2d(std::sin(3 * s + 0.2), std::exp(s)).eval(); };
  auto v = [](double s) { return Eigen::Vector2d(3 * std::cos(3 * s + 0.2), std::exp(s)).eval(); };
  auto a = [](double s) { return Eigen::Vector2d(-9 * std::sin(3 * s + 0.2), std::exp(s)).eval(); };
  return {[q](double s) -> Eigen::VectorXd { return q(s); }, [v](double s) -> Eigen::VectorXd { return v(s); },
          [a](double s) -> Eigen::VectorXd { return a(s); }};
}

double MapErrors::worst() const {
  double w = 0;
  for (int d = 0; d < 3; ++d) w = std::max({w, evaluation[d], anywhere[d]});
  return w;
}

namespace {
void accumulate(const KinematicMaps& m, const Eigen::VectorXd& x, const TestFunction& f, double s, double* err) {
  err[0] = std::max(err[0], (m.position * x - f.q(s)).cwiseAbs().maxCoeff());
  err[1] = std::max(err[1], (m.velocity * x - f.v(s)).cwiseAbs().maxCoeff());
  err[2] = std::max(err[2], (m.acceleration * x - f.a(s)).cwiseAbs().maxCoeff());
}
}  // namespace

MapErrors mapErrors(const TrajectoryParameterization& p, const Eigen::VectorXd& x, const TestFunction& f) {
  MapErrors e;
  const auto s = p.evaluationTimes();
  for (size_t k = 0; k < s.size(); ++k) accumulate(p.evaluationMaps(static_cast<int>(k)), x, f, s[k], e.evaluation);
  // A grid that is not aligned with any mesh, plus the ends and the output times.
  std::vector<double> grid = p.outputTimes();
  for (int r = 0; r <= 997; ++r) grid.push_back(r / 997.0);
  for (double si : grid) accumulate(p.mapsAt(si, Side::Either), x, f, si, e.anywhere);
  return e;
}

double quadratureError(const TrajectoryParameterization& p, int degree) {
  const auto s = p.evaluationTimes();
  const auto w = p.quadratureWeights();
  double sum = 0;
  for (size_t k = 0; k < s.size(); ++k) sum += w[k] * std::pow(s[k], degree);
  return std::abs(sum - 1.0 / (degree + 1));
}

double linearViolation(const TrajectoryParameterization& p, const Eigen::VectorXd& x) {
  SparseRows A;
  Eigen::VectorXd lower, upper;
  p.linearConstraints(A, lower, upper);
  if (A.rows() == 0) return 0;
  const Eigen::VectorXd r = A * x;
  return std::max((r - upper).maxCoeff(), (lower - r).maxCoeff());
}

double observedOrder(double coarse, double fine) { return std::log2(coarse / fine); }

}  // namespace spacetime::test
