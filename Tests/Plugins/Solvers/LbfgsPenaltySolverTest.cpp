// Specification of LbfgsPenaltySolver: the quadratic penalty method with L-BFGS-B. It reaches a
// feasible point of equality and inequality rows while keeping variable bounds exactly, reports
// total L-BFGS iterations and one history record per penalty round, stops at its iteration and
// penalty limits, rejects bad properties, and solves particle_A to Ipopt's objective.
#include "Plugins/Solvers/LbfgsPenaltySolver.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "Core/Common/Interruption.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"

namespace spacetime {
namespace {

/// min (x0 - 2)^2 + (x1 - 2)^2 + (x2 - 1)^2 s.t. x0 + x1 + x2 = 2 (equality), x0 - x1 <= -1
/// (inequality), 0 <= x0 <= 0.25 (bound). Optimum: x0 = 0.25 on its bound, x1 = 1.375,
/// x2 = 0.375 (the equality's multiplier balances x1 and x2; the inequality, -1.125, is inactive).
class BoundedProgram : public NonlinearProgram {
 public:
  int numVariables() const override { return 3; }
  int numConstraints() const override { return 2; }
  void variableBounds(Eigen::VectorXd& l, Eigen::VectorXd& u) const override {
    l = Eigen::Vector3d(0, -1e20, -1e20);
    u = Eigen::Vector3d(0.25, 1e20, 1e20);
  }
  void constraintBounds(Eigen::VectorXd& l, Eigen::VectorXd& u) const override {
    l = Eigen::Vector2d(2, -1e20);
    u = Eigen::Vector2d(2, -1);
  }
  Eigen::VectorXd initialGuess() const override { return Eigen::Vector3d(3, 0, 0); }  // outside the bound
  double objective(const Eigen::VectorXd& x) override {
    return (x[0] - 2) * (x[0] - 2) + (x[1] - 2) * (x[1] - 2) + (x[2] - 1) * (x[2] - 1);
  }
  void objectiveGradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
    g = 2 * (x - Eigen::Vector3d(2, 2, 1));
  }
  void constraints(const Eigen::VectorXd& x, Eigen::VectorXd& c) override { c = Eigen::Vector2d(x.sum(), x[0] - x[1]); }
  void jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const override {
    rows = {0, 0, 0, 1, 1};
    cols = {0, 1, 2, 0, 1};
  }
  void jacobianValues(const Eigen::VectorXd&, Eigen::VectorXd& v) override {
    v.resize(5);
    v << 1, 1, 1, 1, -1;
  }
};

TEST(LbfgsPenaltySolver, ReachesTheConstrainedOptimumWithBoundsKeptExactly) {
  LbfgsPenaltySolver solver;
  solver.setName("penalty");
  BoundedProgram program;
  const SolverResult r = solver.solve(program);
  ASSERT_TRUE(r.success) << r.status;
  EXPECT_EQ(r.status, "Solve_Succeeded");
  EXPECT_LE(r.primalInfeasibility, solver.constraint_tolerance.get());
  EXPECT_EQ(r.x[0], 0.25);  // on its bound, exactly: L-BFGS-B projects
  // The penalty minimizer is off the optimum by O(lambda / rho): within the tolerance's order.
  EXPECT_NEAR(r.x[1], 1.375, 1e-5);
  EXPECT_NEAR(r.x[2], 0.375, 1e-5);
  EXPECT_NEAR(r.objective, 1.75 * 1.75 + 0.625 * 0.625 + 0.625 * 0.625, 1e-5);
  EXPECT_GT(r.seconds, 0);
}

TEST(LbfgsPenaltySolver, HistoryHasOneRecordPerRoundWithRunningIterationsAndFallingInfeasibility) {
  LbfgsPenaltySolver solver;
  solver.initial_penalty = 1.0;
  solver.penalty_growth = 10.0;
  BoundedProgram program;
  const SolverResult r = solver.solve(program);
  ASSERT_TRUE(r.success) << r.status;
  // Violation ~ lambda / rho with lambda = 1.25: rho = 1, 10, ... 1e6 all end above 1e-6; the
  // round at rho = 1e7 is the first below it.
  ASSERT_GE(r.history.size(), 6u);
  for (size_t k = 1; k < r.history.size(); ++k) {
    EXPECT_GE(r.history[k].iteration, r.history[k - 1].iteration);
    EXPECT_LT(r.history[k].primalInfeasibility, r.history[k - 1].primalInfeasibility);
    EXPECT_GE(r.history[k].elapsedSeconds, r.history[k - 1].elapsedSeconds);
  }
  EXPECT_EQ(r.iterations, r.history.back().iteration);
  EXPECT_GT(r.iterations, static_cast<int>(r.history.size()));
  EXPECT_LE(r.history.back().primalInfeasibility, 1e-6);
  EXPECT_GT(r.history.front().primalInfeasibility, 0.1);
}

TEST(LbfgsPenaltySolver, StopsAtItsIterationAndPenaltyLimits) {
  BoundedProgram program;
  LbfgsPenaltySolver few;
  few.max_iterations = 3;
  const SolverResult a = few.solve(program);
  EXPECT_FALSE(a.success);
  EXPECT_EQ(a.status, "Maximum_Iterations_Exceeded");
  EXPECT_EQ(a.iterations, 3);
  EXPECT_GT(a.primalInfeasibility, 1e-6);

  LbfgsPenaltySolver low;
  low.initial_penalty = 1.0;
  low.max_penalty = 100.0;
  const SolverResult b = low.solve(program);
  EXPECT_FALSE(b.success);
  EXPECT_EQ(b.status, "Maximum_Penalty_Exceeded");
  EXPECT_EQ(b.history.size(), 3u);  // rho = 1, 10, 100
  EXPECT_GT(b.primalInfeasibility, 1e-3);
}

TEST(LbfgsPenaltySolver, AnInterruptionStopsTheSolveWithStatusInterrupted) {
  LbfgsPenaltySolver solver;
  solver.setName("penalty");
  BoundedProgram program;
  requestInterruption();
  const SolverResult r = solver.solve(program);
  clearInterruption();
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.status, "Interrupted");
  EXPECT_TRUE(r.x.allFinite());
  EXPECT_TRUE(solver.solve(program).success);
}

TEST(LbfgsPenaltySolver, BadPropertiesAreInputErrors) {
  auto expectInvalid = [](const std::function<void(LbfgsPenaltySolver&)>& edit, const std::string& property) {
    LbfgsPenaltySolver s;
    edit(s);
    try {
      s.validate();
      ADD_FAILURE() << property << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("<" + property + ">"), std::string::npos) << e.what();
    }
  };
  expectInvalid([](auto& s) { s.initial_penalty = 0.0; }, "initial_penalty");
  expectInvalid([](auto& s) { s.penalty_growth = 1.0; }, "penalty_growth");
  expectInvalid([](auto& s) { s.max_penalty = 1.0; }, "max_penalty");  // below initial_penalty 10
  expectInvalid([](auto& s) { s.constraint_tolerance = 0.0; }, "constraint_tolerance");
  expectInvalid([](auto& s) { s.tolerance = -1.0; }, "tolerance");
  expectInvalid([](auto& s) { s.max_iterations = 0; }, "max_iterations");
  expectInvalid([](auto& s) { s.memory = 0; }, "memory");
  LbfgsPenaltySolver defaults;
  EXPECT_NO_THROW(defaults.validate());
}

TEST(LbfgsPenaltySolver, SolvesParticleAToIpoptsObjective) {
  const std::string setup = std::string(SPACETIME_SOURCE_DIR) + "/Setups/particle_A.xml";
  const auto dir = std::filesystem::temp_directory_path() / ("spacetime_lbfgs_" + std::to_string(::getpid()));
  auto ipoptTool = readSetup(setup, test::builtinRegistry());
  const auto ipopt = ipoptTool->run((dir / "ipopt").string());
  ASSERT_TRUE(ipopt.solver.success) << ipopt.solver.status;

  auto tool = readSetup(setup, test::builtinRegistry());
  auto penalty = std::make_unique<LbfgsPenaltySolver>();
  penalty->setName("penalty");
  tool->solver.set(std::move(penalty));
  const auto r = tool->run((dir / "penalty").string());
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(r.solver.success) << r.solver.status;
  EXPECT_LE(r.solver.primalInfeasibility, 1e-6);
  EXPECT_NEAR(r.solver.objective, ipopt.solver.objective, 1e-4 * ipopt.solver.objective);
  // Same physics: the replay of the penalty solution passes the setup's own check.
  EXPECT_TRUE(r.verified);
  EXPECT_TRUE(r.verification.passed);
  // The seed's method needs many more iterations than Ipopt (the point of the baseline).
  EXPECT_GT(r.solver.iterations, ipopt.solver.iterations);
}

}  // namespace
}  // namespace spacetime
