// The order each parameterization's objective converges at, measured on
// Setups/double_pendulum_swingup.xml (the block move is exact for the cubic schemes, so it cannot
// show their order): three meshes h, h/2, h/4, observed order log2((J1 - J2) / (J2 - J3)),
// asserted against the order documented in the parameterization's header. The limit the three
// meshes point to (Richardson's, at the documented order) must be within 0.05% of the setup's
// converged optimum, 542.50, and so must the finest objective, except for the first-order
// PiecewiseLinear, whose finest is allowed 0.3% (0.05% takes it 10^4 intervals).
//
// Every solve starts from one coarse Hermite-Simpson solution (20 intervals) given as the
// initial_guess: from the setup's own guess (q1 linear, q2 = 0) PiecewiseLinear lands in the
// other local optimum (589.1, see the setup's comment) on every mesh, and CubicBezier on 160
// segments too; starting all schemes alike keeps the comparison fair (and halves the iterations).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>

#include "Core/Component/Registry.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Plugins/Parameterizations/BSpline.h"
#include "Plugins/Parameterizations/CubicBezier.h"
#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"
#include "Plugins/Solvers/IpoptSolver.h"
#include "Plugins/Parameterizations/PiecewiseLinear.h"
#include "Plugins/Parameterizations/TrapezoidalCollocation.h"

namespace spacetime {
namespace {

constexpr double kSwingupOptimum = 542.50;  // the setup's converged continuous optimum (542.4972 here)

std::string doublePendulumSwingupSetup() {
  return std::string(SPACETIME_SOURCE_DIR) + "/Setups/double_pendulum_swingup.xml";
}

std::filesystem::path folderFor(const std::string& name) {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  return std::filesystem::temp_directory_path() /
         ("spacetime_dp_convergence_" + test + "_" + name + "_" + std::to_string(::getpid()));
}

using MakeParameterization = std::function<std::unique_ptr<TrajectoryParameterization>(int mesh)>;

struct MeshSolve {
  bool success = false;
  std::string status;
  double objective = 0;
  int iterations = 0;
};

/// The setup with its parameterization replaced, from `guess` (a .sto) when not empty.
MeshSolve solve(std::unique_ptr<TrajectoryParameterization> parameterization, const std::string& guess,
                const std::string& name) {
  auto tool = readSetup(doublePendulumSwingupSetup(), test::builtinRegistry());
  parameterization->setName("mesh");
  tool->parameterization.set(std::move(parameterization));
  // On 10^4 intervals the dual infeasibility stalls near 1e-8 (the floor of the per-point
  // differences); the objective, which is what is measured, has converged long before.
  dynamic_cast<IpoptSolver&>(tool->solver.get()).tolerance = 1e-7;
  if (!guess.empty()) tool->initial_guess.set(guess);
  const auto folder = folderFor(name);
  std::filesystem::remove_all(folder);
  const SpacetimeTool::Result r = tool->run(folder.string());
  std::filesystem::remove_all(folder);
  return {r.solver.success, r.solver.status, r.solver.objective, r.solver.iterations};
}

/// The coarse Hermite-Simpson solution every scheme starts from: its folder's solution.sto.
/// Solved with the Gauss-Newton Hessian, which from the generated guess reaches the 542.50
/// optimum (the exact Hessian reaches the other one, 589.1, from there).
std::string warmStart() {
  auto tool = readSetup(doublePendulumSwingupSetup(), test::builtinRegistry());
  auto coarse = std::make_unique<HermiteSimpsonCollocation>();
  coarse->num_intervals = 20;
  coarse->setName("mesh");
  tool->parameterization.set(std::move(coarse));
  dynamic_cast<IpoptSolver&>(tool->solver.get()).hessian_approximation = std::string("gauss-newton");
  const auto folder = folderFor("guess");
  std::filesystem::remove_all(folder);
  const SpacetimeTool::Result r = tool->run(folder.string());
  EXPECT_TRUE(r.solver.success) << r.solver.status;
  return (folder / "solution.sto").string();
}

/// Solves on meshes m, 2m, 4m; asserts the observed order, the limit and the finest objective.
void expectOrder(const std::string& scheme, const MakeParameterization& make, int coarsest, double documentedOrder,
                 double margin, double finestTolerance = 0.0005) {
  const std::string guess = warmStart();
  std::vector<double> J;
  for (int mesh = coarsest; mesh <= 4 * coarsest; mesh *= 2) {
    const MeshSolve s = solve(make(mesh), guess, std::to_string(mesh));
    ASSERT_TRUE(s.success) << scheme << " on mesh " << mesh << ": " << s.status;
    J.push_back(s.objective);
    ::testing::Test::RecordProperty("objective_" + std::to_string(mesh), std::to_string(s.objective));
  }
  std::filesystem::remove_all(std::filesystem::path(guess).parent_path());
  const double order = std::log2((J[0] - J[1]) / (J[1] - J[2]));
  // Richardson: the limit the three meshes point to at the documented order.
  const double extrapolated = J[2] + (J[2] - J[1]) / (std::pow(2.0, documentedOrder) - 1);
  ::testing::Test::RecordProperty("observed_order", std::to_string(order));
  std::printf("%-28s meshes %4d %4d %4d: J = %.6f %.6f %.6f, observed order %.2f (documented %g), "
              "extrapolated %.4f\n",
              scheme.c_str(), coarsest, 2 * coarsest, 4 * coarsest, J[0], J[1], J[2], order, documentedOrder,
              extrapolated);
  EXPECT_GT(order, documentedOrder - margin) << scheme << ": J = " << J[0] << " " << J[1] << " " << J[2];
  EXPECT_NEAR(J[2], kSwingupOptimum, finestTolerance * kSwingupOptimum) << scheme;
  EXPECT_NEAR(extrapolated, kSwingupOptimum, 0.0005 * kSwingupOptimum) << scheme;
}

TEST(DoublePendulumConvergence, HermiteSimpsonCollocationIsFourthOrder) {
  // Measured: 40/80/160 intervals, order 4.12; 542.497179 on the finest.
  expectOrder("HermiteSimpsonCollocation", [](int N) {
    auto p = std::make_unique<HermiteSimpsonCollocation>();
    p->num_intervals = N;
    return p;
  }, 40, 4, 0.3);
}

TEST(DoublePendulumConvergence, CubicBezierIsFourthOrder) {
  // Measured: 40/80/160 segments, order 3.99 (20/40/80 is not yet asymptotic: 5.2).
  expectOrder("CubicBezier", [](int M) {
    auto p = std::make_unique<CubicBezier>();
    p->num_segments = M;
    return p;
  }, 40, 4, 0.3);
}

TEST(DoublePendulumConvergence, CubicBSplineIsFourthOrder) {
  // Degree 3: 2 (p - 1) = 4. Measured: 40/80/160 knot spans, order 4.27.
  expectOrder("BSpline degree 3", [](int L) {
    auto p = std::make_unique<BSpline>();
    p->degree = 3;
    p->num_control_points = L + 3;
    return p;
  }, 40, 4, 0.3);
}

TEST(DoublePendulumConvergence, QuarticBSplineIsSixthOrder) {
  // Degree 4: 2 (p - 1) = 6. Measured: 20/40/80 knot spans, order 6.9.
  expectOrder("BSpline degree 4", [](int L) {
    auto p = std::make_unique<BSpline>();
    p->degree = 4;
    p->num_control_points = L + 4;
    return p;
  }, 20, 6, 0.3);
}

TEST(DoublePendulumConvergence, TrapezoidalCollocationIsSecondOrder) {
  // Measured: 80/160/320 intervals, order 1.97; 542.5229 on the finest (0.005% high).
  expectOrder("TrapezoidalCollocation", [](int N) {
    auto p = std::make_unique<TrapezoidalCollocation>();
    p->num_intervals = N;
    return p;
  }, 80, 2, 0.2);
}

TEST(DoublePendulumConvergence, PiecewiseLinearIsFirstOrder) {
  expectOrder("PiecewiseLinear", [](int N) {
    auto p = std::make_unique<PiecewiseLinear>();
    p->num_intervals = N;
    return p;
  }, 320, 1, 0.15, 0.003);
}

}  // namespace
}  // namespace spacetime
