// Setups/pendulum_swingup.xml end to end, against two references that share nothing with the
// transcription: the Euler-Lagrange boundary value problem solved by shooting (below, from the
// physics alone), and a fine-mesh solve with another parameterization (BSpline, degree 4); the
// solution's own columns must satisfy the pendulum's inverse dynamics written out by hand.
#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>

#include "Core/Component/Registry.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Plugins/Parameterizations/BSpline.h"

namespace spacetime {
namespace {

// Models/pendulum.osim: point mass m on a massless link of length l, gravity g along -y, q from +x.
constexpr double m = 1, l = 1, g = 9.81;
constexpr double kFrom = -M_PI / 2, kTo = M_PI / 2, kDuration = 1;

std::string pendulumRunFolder(const std::string& name) {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("spacetime_pendulum_" + test + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

std::string pendulumSwingupSetup() { return std::string(SPACETIME_SOURCE_DIR) + "/Setups/pendulum_swingup.xml"; }

/// The continuous optimum by the calculus of variations. With tau = m l^2 q'' + m g l cos q and
/// the Lagrangian tau^2, the Euler-Lagrange equation d^2/dt^2 (dL/dq'') + dL/dq = 0 is
/// 2 m l^2 tau'' - 2 m g l sin(q) tau = 0. So (q, q', tau, tau') obeys
///     q'' = (tau - m g l cos q) / (m l^2),   tau'' = (g / l) sin(q) tau,
/// with q, q' given at both ends (the torque bound is not active). Shooting: Newton on the two
/// unknown initial values tau(0), tau'(0); classical RK4 with the objective as a fifth state.
struct ShootingSolution {
  double objective = 0;
  std::vector<double> times, q, tau;  ///< at every `sampleEvery`-th step
  double endQ = 0, endSpeed = 0;      ///< q(T) - q_T and q'(T)
};

using State = std::array<double, 5>;  // q, q', tau, tau', integral of tau^2

State rate(const State& y) {
  return {y[1], (y[2] - m * g * l * std::cos(y[0])) / (m * l * l), y[3], g / l * std::sin(y[0]) * y[2], y[2] * y[2]};
}

ShootingSolution shoot(double tau0, double dtau0, int steps, int sampleEvery) {
  ShootingSolution out;
  State y{kFrom, 0, tau0, dtau0, 0};
  const double h = kDuration / steps;
  auto add = [](const State& a, const State& b, double c) {
    State r;
    for (int i = 0; i < 5; ++i) r[i] = a[i] + c * b[i];
    return r;
  };
  for (int k = 0;; ++k) {
    if (k % sampleEvery == 0) {
      out.times.push_back(k * h);
      out.q.push_back(y[0]);
      out.tau.push_back(y[2]);
    }
    if (k == steps) break;
    const State k1 = rate(y), k2 = rate(add(y, k1, h / 2)), k3 = rate(add(y, k2, h / 2)), k4 = rate(add(y, k3, h));
    for (int i = 0; i < 5; ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  out.objective = y[4];
  out.endQ = y[0] - kTo;
  out.endSpeed = y[1];
  return out;
}

ShootingSolution solveByShooting(int steps, int sampleEvery) {
  // Newton on (tau(0), tau'(0)) with a finite-difference Jacobian of the end residual, from the
  // torque and torque rate at t = 0 of the cubic q0 + (q1 - q0)(3 t^2 - 2 t^3) (T = 1).
  double u0 = 6 * (kTo - kFrom) * m * l * l + m * g * l * std::cos(kFrom), u1 = -12 * (kTo - kFrom) * m * l * l;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const ShootingSolution r = shoot(u0, u1, steps, steps);
    if (std::abs(r.endQ) + std::abs(r.endSpeed) < 1e-12) break;
    const double d = 1e-6;
    const ShootingSolution a = shoot(u0 + d, u1, steps, steps), b = shoot(u0, u1 + d, steps, steps);
    const double J00 = (a.endQ - r.endQ) / d, J10 = (a.endSpeed - r.endSpeed) / d;
    const double J01 = (b.endQ - r.endQ) / d, J11 = (b.endSpeed - r.endSpeed) / d;
    const double det = J00 * J11 - J01 * J10;
    u0 -= (J11 * r.endQ - J01 * r.endSpeed) / det;
    u1 -= (-J10 * r.endQ + J00 * r.endSpeed) / det;
  }
  return shoot(u0, u1, steps, sampleEvery);
}

TEST(PendulumSwingupSetup, SolvesAndMatchesTheEulerLagrangeShootingSolutionAndAFineBSplineSolve) {
  auto tool = readSetup(pendulumSwingupSetup(), test::builtinRegistry());
  const std::string folder = pendulumRunFolder("hs50");
  const SpacetimeTool::Result r = tool->run(folder);
  ASSERT_TRUE(r.solver.success) << r.solver.status;
  const Trajectory& s = r.solution;
  const Eigen::VectorXd q = s.column("/jointset/pin/q/value");
  const Eigen::VectorXd v = s.column("/jointset/pin/q/speed");
  const Eigen::VectorXd a = s.column("/jointset/pin/q/accel");
  const Eigen::VectorXd tau = s.column("/jointset/pin/q/generalized_force");
  const Eigen::VectorXd control = s.column("/forceset/tau");
  const std::vector<double>& t = s.times();
  ASSERT_EQ(t.size(), 101u);  // 50 intervals: nodes and midpoints

  // Hanging at rest to upright at rest.
  EXPECT_NEAR(q[0], kFrom, 1e-8);
  EXPECT_NEAR(q[q.size() - 1], kTo, 1e-8);
  EXPECT_NEAR(v[0], 0, 1e-8);
  EXPECT_NEAR(v[v.size() - 1], 0, 1e-8);
  EXPECT_NEAR(t.front(), 0, 1e-15);
  EXPECT_NEAR(t.back(), kDuration, 1e-15);

  // The pendulum's inverse dynamics, written out, holds at every output sample; the control of
  // the CoordinateActuator (optimal_force 1) is the torque; the 100 N m bound is not active.
  double largest = 0;
  for (int k = 0; k < q.size(); ++k) {
    EXPECT_NEAR(tau[k], m * l * l * a[k] + m * g * l * std::cos(q[k]), 1e-6) << "t = " << t[k];
    EXPECT_NEAR(control[k], tau[k], 1e-12) << "t = " << t[k];
    largest = std::max(largest, std::abs(tau[k]));
  }
  EXPECT_LT(largest, 100 - 1);
  RecordProperty("largest_torque", std::to_string(largest));

  // The continuous optimum from the Euler-Lagrange equations (RK4, 2000 steps: h^4 ~ 1e-13).
  const ShootingSolution exact = solveByShooting(2000, 20);  // samples every 0.01 s
  ASSERT_LT(std::abs(exact.endQ) + std::abs(exact.endSpeed), 1e-10);
  RecordProperty("euler_lagrange_objective", std::to_string(exact.objective));
  RecordProperty("hermite_simpson_50_objective", std::to_string(r.solver.objective));
  // Hermite-Simpson's objective error is O(h^4): about 3e-8 relative at 50 intervals.
  EXPECT_NEAR(r.solver.objective, exact.objective, 1e-6 * exact.objective);
  // The motion and torque at the output samples (0.01 s apart, the shooting grid's samples).
  ASSERT_EQ(exact.times.size(), t.size());
  double qError = 0, tauError = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    ASSERT_NEAR(exact.times[k], t[k], 1e-12);
    qError = std::max(qError, std::abs(q[k] - exact.q[k]));
    tauError = std::max(tauError, std::abs(tau[k] - exact.tau[k]));
  }
  // q converges fast (measured 1.9e-7 at 50 intervals, order 5 from 50 to 100 to 200); the
  // collocated accelerations, and so tau, at second order (6.0e-3 here, 4.5e-3 -> 1.1e-3 between
  // successive halvings): Hermite-Simpson's objective and states are 4th order, its q'' is not.
  EXPECT_LT(qError, 1e-6);
  EXPECT_LT(tauError, 2e-2);
  RecordProperty("max_q_error", std::to_string(qError));
  RecordProperty("max_tau_error", std::to_string(tauError));

  // An independent discretization of the same setup: a degree-4 B-spline on 40 knot spans
  // (objective error O(h^6)), through the same tool.
  auto fine = readSetup(pendulumSwingupSetup(), test::builtinRegistry());
  auto spline = std::make_unique<BSpline>();
  spline->setName("mesh");
  spline->degree = 4;
  spline->num_control_points = 40 + 4;
  fine->parameterization.set(std::move(spline));
  const SpacetimeTool::Result f = fine->run(pendulumRunFolder("bspline40"));
  ASSERT_TRUE(f.solver.success) << f.solver.status;
  RecordProperty("bspline_degree4_40_objective", std::to_string(f.solver.objective));
  EXPECT_NEAR(f.solver.objective, exact.objective, 1e-7 * exact.objective);
  EXPECT_NEAR(r.solver.objective, f.solver.objective, 1e-6 * f.solver.objective);
  std::printf("pendulum_swingup: Hermite-Simpson 50 %.10f, BSpline p=4 L=40 %.10f, Euler-Lagrange %.10f; "
              "max |tau| %.3f; max |q - q_EL| %.1e, |tau - tau_EL| %.1e\n",
              r.solver.objective, f.solver.objective, exact.objective, largest, qError, tauError);
  std::filesystem::remove_all(folder);
  std::filesystem::remove_all(f.resultsDirectory);
}

}  // namespace
}  // namespace spacetime
