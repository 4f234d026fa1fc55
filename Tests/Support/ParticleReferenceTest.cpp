// Checks the independent reference solutions of the spacetime particle (ParticleReference.h)
// against each other, against the problem's equations and against the continuous optimum.
#include "Tests/Support/ParticleReference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <stdexcept>

namespace spacetime::test {
namespace {

double relativeDifference(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(a), std::fabs(b)); }

/// Largest violation of the problem's equations, written out directly from their definition.
double largestResidual(const ParticleProblem& p, const ParticleReferenceResult& r) {
  const double dt = p.T / p.n;
  const auto x = [&](int i) -> Eigen::Vector2d { return r.nodes.row(i).transpose(); };
  double largest = 0;
  const auto check = [&](const Eigen::Vector2d& residual) { largest = std::max(largest, residual.cwiseAbs().maxCoeff()); };
  check(x(0) - p.a);
  check(x(1) - x(0));
  check(x(p.n) - p.b);
  for (int i = 1; i <= p.n - 1; ++i) {
    const Eigen::Vector2d velocityNow = (x(i + 1) - x(i)) / dt, velocityBefore = (x(i) - x(i - 1)) / dt;
    check(p.mass * (velocityNow - velocityBefore) / dt - r.forces.row(i - 1).transpose() -
          p.mass * Eigen::Vector2d(0, -p.g));
  }
  if (p.hasViaPoint) check(x(static_cast<int>(std::lround(p.viaTime / (p.T / p.n)))) - p.viaPoint);
  return largest;
}

TEST(ParticleReference, ShapesOfTheSolution) {
  const ParticleReferenceResult r = solveParticleByKkt(ParticleProblem{});
  EXPECT_EQ(r.nodes.rows(), 21);
  EXPECT_EQ(r.nodes.cols(), 2);
  EXPECT_EQ(r.forces.rows(), 19);
  EXPECT_EQ(r.forces.cols(), 2);
  EXPECT_DOUBLE_EQ(r.objective, 0.05 * r.forces.squaredNorm());
}

TEST(ParticleReference, KktSolutionSatisfiesTheDynamicsAndBoundaryConditions) {
  for (const ParticleProblem& p : {ParticleProblem{}, particleProblemC()}) {
    const ParticleReferenceResult r = solveParticleByKkt(p);
    EXPECT_LT(largestResidual(p, r), 1e-9) << "via point: " << p.hasViaPoint;
  }
}

TEST(ParticleReference, BarrierSolutionSatisfiesTheDynamicsAndBoundaryConditions) {
  for (const ParticleProblem& p : {ParticleProblem{}, particleProblemB(), particleProblemC()}) {
    const ParticleReferenceResult r = solveParticleByBarrier(p);
    EXPECT_LT(largestResidual(p, r), 1e-9) << "limit " << p.forceLimit << " via " << p.hasViaPoint;
  }
}

TEST(ParticleReference, KktAndBarrierAgreeOnAAndC) {
  for (const ParticleProblem& p : {ParticleProblem{}, particleProblemC()}) {
    const ParticleReferenceResult kkt = solveParticleByKkt(p);
    const ParticleReferenceResult barrier = solveParticleByBarrier(p);
    EXPECT_LT(relativeDifference(kkt.objective, barrier.objective), 1e-8) << kkt.objective << " " << barrier.objective;
    EXPECT_LT((kkt.forces - barrier.forces).norm() / kkt.forces.norm(), 1e-8);
    EXPECT_LT((kkt.nodes - barrier.nodes).norm() / kkt.nodes.norm(), 1e-8);
  }
}

TEST(ParticleReference, BarrierSolutionOfBRespectsTheForceLimitWithSomeActive) {
  const ParticleProblem p = particleProblemB();
  const ParticleReferenceResult r = solveParticleByBarrier(p);
  int active = 0;
  for (int j = 0; j < r.forces.rows(); ++j) {
    const double magnitude = r.forces.row(j).norm();
    EXPECT_LE(magnitude, 11 + 1e-6) << "force " << j;
    active += magnitude >= 11 - 1e-6 ? 1 : 0;
  }
  EXPECT_GE(active, 1);
  EXPECT_LT(active, r.forces.rows());
  EXPECT_GT(r.objective, solveParticleByKkt(ParticleProblem{}).objective);  // the limit costs effort
}

TEST(ParticleReference, BarrierSolutionOfBIsOptimal) {
  // KKT conditions of B, worked out by hand: with multipliers nu_j >= 0 of |f_j|^2 <= L^2 and
  // lambda_i of the dynamics, stationarity in x gives lambda_i = c (n - i) and in f gives
  // f_j = c (n - 1 - j) / (2 (dt + nu_j)). So every force points along one direction c;
  // off the limit |f_j| = r (n - 1 - j) with one r = |c| / (2 dt); at the limit r (n - 1 - j) >= L.
  // B is convex, so a point meeting these is the global optimum.
  const ParticleProblem p = particleProblemB();
  const ParticleReferenceResult result = solveParticleByBarrier(p);
  const int numForces = static_cast<int>(result.forces.rows());
  const Eigen::Vector2d direction = result.forces.row(0).transpose().normalized();
  double ratio = -1;
  for (int j = 0; j < numForces; ++j) {
    const Eigen::Vector2d f = result.forces.row(j).transpose();
    EXPECT_NEAR(f.x() * direction.y() - f.y() * direction.x(), 0, 1e-6) << "force " << j << " not parallel";
    EXPECT_GT(f.dot(direction), 0);
    if (f.norm() < p.forceLimit - 1e-6) {
      const double r = f.norm() / (numForces - j);
      if (ratio < 0) ratio = r;
      EXPECT_NEAR(r, ratio, 1e-6 * ratio) << "force " << j;
    }
  }
  ASSERT_GT(ratio, 0) << "no force below the limit";
  for (int j = 0; j < numForces; ++j) {
    if (result.forces.row(j).norm() >= p.forceLimit - 1e-6) {
      EXPECT_GE(ratio * (numForces - j), p.forceLimit - 1e-6);
    }
  }
}

TEST(ParticleReference, BarrierSolutionOfBMatchesTheClippedLinearClosedForm) {
  // From the conditions above, f_j = u min(rho k_j, L) with k_j = n - 1 - j and a unit u.
  // Integrating the dynamics, x_n = b becomes sum_j k_j f_j = R with
  // R = m (b - a) / dt^2 + m g e_y n (n - 1) / 2, so u = R / |R| and rho solves the monotone
  // scalar equation S(rho) = sum_j k_j min(rho k_j, L) = |R|: bisection to machine precision.
  const ParticleProblem p = particleProblemB();
  const int n = p.n;
  const double dt = p.T / n, L = p.forceLimit;
  const Eigen::Vector2d R = p.mass * (p.b - p.a) / (dt * dt) + Eigen::Vector2d(0, p.mass * p.g * n * (n - 1) / 2.0);
  const auto S = [&](double rho) {
    double sum = 0;
    for (int j = 0; j < n - 1; ++j) sum += (n - 1 - j) * std::min(rho * (n - 1 - j), L);
    return sum;
  };
  double low = 0, high = L;
  ASSERT_GT(S(high), R.norm());
  for (int iteration = 0; iteration < 200; ++iteration) (S((low + high) / 2) < R.norm() ? low : high) = (low + high) / 2;
  const double rho = (low + high) / 2;
  double objective = 0;
  Eigen::MatrixXd forces(n - 1, 2);
  for (int j = 0; j < n - 1; ++j) {
    forces.row(j) = R.normalized().transpose() * std::min(rho * (n - 1 - j), L);
    objective += dt * forces.row(j).squaredNorm();
  }
  const ParticleReferenceResult barrier = solveParticleByBarrier(p);
  std::cout << std::setprecision(17) << "particle B closed form: " << objective << ", barrier: " << barrier.objective
            << "\n";
  EXPECT_LT(relativeDifference(barrier.objective, objective), 1e-10);
  EXPECT_LT((barrier.forces - forces).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(ParticleReference, DiscreteOptimumOfAApproachesTheContinuousOne) {
  const double continuous = particleContinuousOptimum(ParticleProblem{});
  EXPECT_NEAR(continuous, 3 * (1 + std::pow(9.81 / 2, 2)), 1e-12);
  double previousError = std::numeric_limits<double>::infinity();
  for (int n : {20, 40, 80, 160}) {
    ParticleProblem p;
    p.n = n;
    const double error = std::fabs(solveParticleByKkt(p).objective - continuous);
    std::cout << "particle A, n = " << n << ": |J_n - J| = " << error << "\n";
    EXPECT_LT(error, previousError) << "n = " << n;
    EXPECT_LT(error, 10.0 * continuous / n) << "n = " << n;  // first order
    previousError = error;
  }
}

TEST(ParticleReference, RejectsInvalidProblems) {
  ParticleProblem p;
  p.n = 1;
  EXPECT_THROW(solveParticleByKkt(p), std::invalid_argument);
  p = particleProblemC();
  p.viaTime = 0.52;  // not on a node of dt = 0.05
  EXPECT_THROW(solveParticleByKkt(p), std::invalid_argument);
  EXPECT_THROW(solveParticleByBarrier(p), std::invalid_argument);
  p.viaTime = 0.05;  // node 1 is fixed by the start at rest
  EXPECT_THROW(solveParticleByKkt(p), std::invalid_argument);
  EXPECT_THROW(solveParticleByKkt(particleProblemB()), std::invalid_argument);
  p = particleProblemB();
  p.forceLimit = 9;  // cannot even hold the particle against gravity (9.81 N)
  EXPECT_THROW(solveParticleByBarrier(p), std::runtime_error);
}

TEST(ParticleReference, PrintsTheObjectivesAtTwentyIntervals) {
  const double a = solveParticleByKkt(ParticleProblem{}).objective;
  const double b = solveParticleByBarrier(particleProblemB()).objective;
  const double c = solveParticleByKkt(particleProblemC()).objective;
  std::cout << std::setprecision(17) << "particle reference objectives, n = 20:\n"
            << "  A (free):           " << a << "\n"
            << "  B (|f| <= 11 N):    " << b << "\n"
            << "  C (via (0.5, 0.5)): " << c << "\n"
            << "  continuous A:       " << particleContinuousOptimum(ParticleProblem{}) << "\n";
  EXPECT_GT(b, a);
  EXPECT_GT(c, a);
}

}  // namespace
}  // namespace spacetime::test
