#include "Tests/Support/ParticleReference.h"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace spacetime::test {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

/// Checks the problem; returns the via node index (0 when there is no via point).
int checkProblem(const ParticleProblem& p) {
  if (p.n < 2) throw std::invalid_argument("particle problem: n must be at least 2");
  if (!(p.mass > 0) || !(p.T > 0)) throw std::invalid_argument("particle problem: mass and T must be positive");
  if (!(p.forceLimit > 0)) throw std::invalid_argument("particle problem: forceLimit must be positive");
  if (!p.hasViaPoint) return 0;
  const double dt = p.T / p.n;
  const double k = p.viaTime / dt;
  const int node = static_cast<int>(std::lround(k));
  if (std::fabs(k - node) > 1e-9 * p.n || node < 2 || node > p.n - 1)
    throw std::invalid_argument("particle problem: viaTime " + std::to_string(p.viaTime) +
                                " is not on a node 2..n-1 (dt = " + std::to_string(dt) + ")");
  return node;
}

double objectiveOf(const MatrixXd& forces, double dt) { return dt * forces.squaredNorm(); }

/// Nodes from forces by integrating the dynamics forward from x_0 = x_1 = a.
MatrixXd integrate(const ParticleProblem& p, const MatrixXd& forces) {
  const double dt = p.T / p.n;
  MatrixXd x(p.n + 1, 2);
  x.row(0) = p.a.transpose();
  x.row(1) = p.a.transpose();
  const Eigen::RowVector2d gravity(0, -p.g);
  for (int i = 1; i < p.n; ++i)
    x.row(i + 1) = 2 * x.row(i) - x.row(i - 1) + dt * dt * (forces.row(i - 1) / p.mass + gravity);
  return x;
}

/// f(y): value, and gradient and Hessian when asked; false if y is outside the domain.
using Function = std::function<bool(const VectorXd& y, double& value, VectorXd* gradient, MatrixXd* hessian)>;

/// Damped Newton for min f(y) subject to E y = e, from a point that satisfies the equalities
/// (every step has E dy = 0). Stops when half the squared Newton decrement (the predicted
/// decrease) is below tolerance * (1 + |f|), when no step decreases f at machine precision,
/// or when stop(y) says so after a step.
void newton(VectorXd& y, const MatrixXd& E, const Function& f, double tolerance,
            const std::function<bool(const VectorXd&)>& stop = {}) {
  const Eigen::Index N = y.size(), r = E.rows();
  for (int iteration = 0; iteration < 500; ++iteration) {
    double value = 0;
    VectorXd gradient;
    MatrixXd hessian;
    if (!f(y, value, &gradient, &hessian)) throw std::logic_error("particle barrier: left the domain");
    MatrixXd K = MatrixXd::Zero(N + r, N + r);
    K.topLeftCorner(N, N) = hessian;
    K.topRightCorner(N, r) = E.transpose();
    K.bottomLeftCorner(r, N) = E;
    VectorXd rhs = VectorXd::Zero(N + r);
    rhs.head(N) = -gradient;
    const VectorXd dy = K.partialPivLu().solve(rhs).head(N);
    const double decrement2 = -gradient.dot(dy);  // = dy' H dy
    if (decrement2 / 2 <= tolerance * (1 + std::fabs(value))) return;
    double step = 1, trial = 0;
    while (step > 1e-14 && !(f(y + step * dy, trial, nullptr, nullptr) && trial <= value - 0.25 * step * decrement2))
      step /= 2;
    if (step <= 1e-14) return;  // converged as far as rounding allows
    y += step * dy;
    if (stop && stop(y)) return;
  }
  throw std::runtime_error("particle barrier: Newton did not converge in 500 iterations");
}

}  // namespace

ParticleProblem particleProblemB() {
  ParticleProblem p;
  p.forceLimit = 11;
  return p;
}

ParticleProblem particleProblemC() {
  ParticleProblem p;
  p.hasViaPoint = true;
  p.viaTime = 0.5;
  p.viaPoint = Eigen::Vector2d(0.5, 0.5);
  return p;
}

double particleContinuousOptimum(const ParticleProblem& p) {
  const Eigen::Vector2d d = p.b - p.a;
  const double dy = d.y() + p.g * p.T * p.T / 2;
  return 3 * p.mass * p.mass * (d.x() * d.x() + dy * dy) / (p.T * p.T * p.T);
}

ParticleReferenceResult solveParticleByKkt(const ParticleProblem& p) {
  const int via = checkProblem(p);
  if (std::isfinite(p.forceLimit))
    throw std::invalid_argument("solveParticleByKkt: only equality constraints (use solveParticleByBarrier)");
  const int n = p.n;
  const double dt = p.T / n, m = p.mass;
  // z = [x_0, ..., x_n, f_0, ..., f_{n-2}], each a 2-vector.
  const int numVariables = 2 * (n + 1) + 2 * (n - 1);
  const auto xi = [](int node, int d) { return 2 * node + d; };
  const auto fi = [n](int force, int d) { return 2 * (n + 1) + 2 * force + d; };
  const int numConstraints = 2 * 3 + 2 * (n - 1) + (via ? 2 : 0);

  MatrixXd A = MatrixXd::Zero(numConstraints, numVariables);
  VectorXd c = VectorXd::Zero(numConstraints);
  int row = 0;
  for (int d = 0; d < 2; ++d, ++row) {  // x_0 = a
    A(row, xi(0, d)) = 1;
    c(row) = p.a(d);
  }
  for (int d = 0; d < 2; ++d, ++row) {  // x_1 - x_0 = 0
    A(row, xi(1, d)) = 1;
    A(row, xi(0, d)) = -1;
  }
  for (int d = 0; d < 2; ++d, ++row) {  // x_n = b
    A(row, xi(n, d)) = 1;
    c(row) = p.b(d);
  }
  for (int i = 1; i <= n - 1; ++i) {  // m (x_{i+1} - 2 x_i + x_{i-1}) / dt^2 - f_{i-1} = -m g e_y
    for (int d = 0; d < 2; ++d, ++row) {
      A(row, xi(i + 1, d)) = m / (dt * dt);
      A(row, xi(i, d)) = -2 * m / (dt * dt);
      A(row, xi(i - 1, d)) = m / (dt * dt);
      A(row, fi(i - 1, d)) = -1;
      c(row) = d == 1 ? -m * p.g : 0.0;
    }
  }
  if (via)
    for (int d = 0; d < 2; ++d, ++row) {  // x_via = viaPoint
      A(row, xi(via, d)) = 1;
      c(row) = p.viaPoint(d);
    }

  // Objective dt * sum |f|^2 = z' H z: its Hessian 2H has 2 dt on the force entries.
  MatrixXd K = MatrixXd::Zero(numVariables + numConstraints, numVariables + numConstraints);
  for (int j = 0; j < n - 1; ++j)
    for (int d = 0; d < 2; ++d) K(fi(j, d), fi(j, d)) = 2 * dt;
  K.topRightCorner(numVariables, numConstraints) = A.transpose();
  K.bottomLeftCorner(numConstraints, numVariables) = A;
  VectorXd rhs = VectorXd::Zero(numVariables + numConstraints);
  rhs.tail(numConstraints) = c;
  const Eigen::PartialPivLU<MatrixXd> lu(K);
  VectorXd solution = lu.solve(rhs);
  solution += lu.solve(rhs - K * solution);  // one step of iterative refinement

  ParticleReferenceResult result;
  result.nodes.resize(n + 1, 2);
  result.forces.resize(n - 1, 2);
  for (int i = 0; i <= n; ++i)
    for (int d = 0; d < 2; ++d) result.nodes(i, d) = solution(xi(i, d));
  for (int j = 0; j < n - 1; ++j)
    for (int d = 0; d < 2; ++d) result.forces(j, d) = solution(fi(j, d));
  result.objective = objectiveOf(result.forces, dt);
  return result;
}

ParticleReferenceResult solveParticleByBarrier(const ParticleProblem& p) {
  const int via = checkProblem(p);
  const int n = p.n, numForces = n - 1, N = 2 * numForces;
  const double dt = p.T / n;

  // Nodes are affine in the forces: x_k = q_k + sum_j W(k, j) f_j (same W for x and y).
  MatrixXd W = MatrixXd::Zero(n + 1, numForces);
  MatrixXd q(n + 1, 2);
  q.row(0) = q.row(1) = p.a.transpose();
  for (int i = 1; i < n; ++i) {
    W.row(i + 1) = 2 * W.row(i) - W.row(i - 1);
    W(i + 1, i - 1) += dt * dt / p.mass;
    q.row(i + 1) = 2 * q.row(i) - q.row(i - 1) + Eigen::RowVector2d(0, -dt * dt * p.g);
  }
  // Variables v: v(2j + d) = f_j(d). Equalities E v = e: x_n = b, and x_via = viaPoint.
  const int numEqualities = via ? 4 : 2;
  MatrixXd E = MatrixXd::Zero(numEqualities, N);
  VectorXd e(numEqualities);
  const auto addNode = [&](int row, int node, const Eigen::Vector2d& target) {
    for (int d = 0; d < 2; ++d) {
      for (int j = 0; j < numForces; ++j) E(row + d, 2 * j + d) = W(node, j);
      e(row + d) = target(d) - q(node, d);
    }
  };
  addNode(0, n, p.b);
  if (via) addNode(2, via, p.viaPoint);

  // Minimum-norm solution of the equalities: the optimum when there is no force limit.
  VectorXd v = E.transpose() * (E * E.transpose()).ldlt().solve(e);
  const auto forceSquared = [](const VectorXd& y, int j) { return y.segment<2>(2 * j).squaredNorm(); };
  const auto largestForceSquared = [&](const VectorXd& y) {
    double largest = 0;
    for (int j = 0; j < numForces; ++j) largest = std::max(largest, forceSquared(y, j));
    return largest;
  };
  const bool limited = std::isfinite(p.forceLimit);
  const double limit2 = p.forceLimit * p.forceLimit;

  if (limited && !(largestForceSquared(v) < limit2)) {
    // Phase I: minimize sigma - mu sum log(sigma - |f_j|^2) over (v, sigma) until max |f_j|^2 < L^2.
    VectorXd y(N + 1);
    y << v, largestForceSquared(v) + 1;
    MatrixXd E1 = MatrixXd::Zero(numEqualities, N + 1);
    E1.leftCols(N) = E;
    bool found = false;
    for (int k = 0; k <= 12 && !found; ++k) {
      const double mu = std::pow(10.0, -k);
      const Function phase1 = [&](const VectorXd& z, double& value, VectorXd* gradient, MatrixXd* hessian) {
        const double sigma = z(N);
        value = sigma;
        if (gradient) *gradient = VectorXd::Unit(N + 1, N);
        if (hessian) *hessian = MatrixXd::Zero(N + 1, N + 1);
        for (int j = 0; j < numForces; ++j) {
          const double s = sigma - forceSquared(z, j);
          if (!(s > 0)) return false;
          value -= mu * std::log(s);
          if (gradient) {  // grad s = (-2 f_j, 1)
            gradient->segment<2>(2 * j) += 2 * mu / s * z.segment<2>(2 * j);
            (*gradient)(N) -= mu / s;
          }
          if (hessian) {  // mu (grad s grad s' / s^2 - hess s / s), hess s = diag(-2 I, 0)
            VectorXd grad = VectorXd::Zero(N + 1);
            grad.segment<2>(2 * j) = -2 * z.segment<2>(2 * j);
            grad(N) = 1;
            *hessian += mu / (s * s) * grad * grad.transpose();
            hessian->block<2, 2>(2 * j, 2 * j) += 2 * mu / s * Eigen::Matrix2d::Identity();
          }
        }
        return true;
      };
      newton(y, E1, phase1, 1e-14, [&](const VectorXd& z) { return largestForceSquared(z.head(N)) < limit2; });
      found = largestForceSquared(y.head(N)) < limit2;
    }
    if (!found)
      throw std::runtime_error("solveParticleByBarrier: no forces within the limit " +
                               std::to_string(p.forceLimit) + " N satisfy the boundary conditions");
    v = y.head(N);
  }

  // Barrier: minimize dt |v|^2 - mu sum log(L^2 - |f_j|^2), mu -> 1e-12.
  for (int k = 0; k <= 12; ++k) {
    const double weight = limited ? std::pow(10.0, -k) : 0.0;
    const Function barrier = [&](const VectorXd& z, double& value, VectorXd* gradient, MatrixXd* hessian) {
      value = dt * z.squaredNorm();
      if (gradient) *gradient = 2 * dt * z;
      if (hessian) *hessian = 2 * dt * MatrixXd::Identity(N, N);
      if (!limited) return true;
      for (int j = 0; j < numForces; ++j) {
        const double s = limit2 - forceSquared(z, j);
        if (!(s > 0)) return false;
        value -= weight * std::log(s);
        const Eigen::Vector2d f = z.segment<2>(2 * j);
        if (gradient) gradient->segment<2>(2 * j) += 2 * weight / s * f;
        if (hessian)
          hessian->block<2, 2>(2 * j, 2 * j) +=
              2 * weight / s * Eigen::Matrix2d::Identity() + 4 * weight / (s * s) * f * f.transpose();
      }
      return true;
    };
    newton(v, E, barrier, 1e-15);
    if (!limited) break;
  }

  ParticleReferenceResult result;
  result.forces.resize(numForces, 2);
  for (int j = 0; j < numForces; ++j) result.forces.row(j) = v.segment<2>(2 * j).transpose();
  result.nodes = integrate(p, result.forces);
  result.objective = objectiveOf(result.forces, dt);
  return result;
}

}  // namespace spacetime::test
