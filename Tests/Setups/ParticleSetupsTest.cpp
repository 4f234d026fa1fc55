// The spacetime particle end to end: Setups/particle_{A,B,C}.xml solved through the tool, checked
// against independent solutions of the same discrete problem (Tests/Support/ParticleReference).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "Core/Component/Registry.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Plugins/Parameterizations/PiecewiseLinear.h"
#include "Tests/Support/ParticleReference.h"

namespace spacetime {
namespace {

std::string shippedSetupPath(const std::string& name) { return std::string(SPACETIME_SOURCE_DIR) + "/Setups/" + name; }

std::string particleRunFolder(const std::string& name) {
  // Unique per test and process: ctest runs tests in parallel processes.
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("spacetime_particle_" + test + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

struct SolvedParticle {
  SpacetimeTool::Result result;
  std::string folder;
};

SolvedParticle solveSetup(const std::string& file, int numIntervals = 0) {
  auto tool = readSetup(shippedSetupPath(file), test::builtinRegistry());
  if (numIntervals > 0) dynamic_cast<PiecewiseLinear&>(tool->parameterization.get()).num_intervals = numIntervals;
  const std::string folder = particleRunFolder(file + std::to_string(numIntervals));
  return {tool->run(folder), folder};
}

/// Node positions of the solution, (n+1) x 2.
Eigen::MatrixXd nodes(const Trajectory& solution) {
  Eigen::MatrixXd out(solution.numRows(), 2);
  out.col(0) = solution.column("/jointset/tx_joint/tx/value");
  out.col(1) = solution.column("/jointset/ty_joint/ty/value");
  return out;
}

void expectMatchesReference(const SolvedParticle& s, const test::ParticleReferenceResult& reference) {
  ASSERT_TRUE(s.result.solver.success) << s.result.solver.status;
  EXPECT_NEAR(s.result.solver.objective, reference.objective, 1e-6 * reference.objective);
  const Eigen::MatrixXd q = nodes(s.result.solution);
  ASSERT_EQ(q.rows(), reference.nodes.rows());
  EXPECT_LT((q - reference.nodes).cwiseAbs().maxCoeff(), 1e-6);
  // The jet forces are the generalized forces at the interior nodes (f_{i-1} at node i).
  const Eigen::VectorXd fx = s.result.solution.column("/jointset/tx_joint/tx/generalized_force");
  const Eigen::VectorXd fy = s.result.solution.column("/jointset/ty_joint/ty/generalized_force");
  for (int i = 1; i + 1 < q.rows(); ++i) {
    EXPECT_NEAR(fx[i], reference.forces(i - 1, 0), 1e-5) << "node " << i;
    EXPECT_NEAR(fy[i], reference.forces(i - 1, 1), 1e-5) << "node " << i;
  }
}

TEST(ParticleSetups, A_MatchesTheDenseKktSolutionOfTheSameDiscreteProblem) {
  const SolvedParticle s = solveSetup("particle_A.xml");
  expectMatchesReference(s, test::solveParticleByKkt(test::ParticleProblem{}));
}

TEST(ParticleSetups, B_MatchesAnIndependentBarrierSolutionWithTheThrustLimit) {
  const SolvedParticle s = solveSetup("particle_B.xml");
  expectMatchesReference(s, test::solveParticleByBarrier(test::particleProblemB()));
  // The limit is active somewhere and never exceeded.
  const Eigen::VectorXd fx = s.result.solution.column("/jointset/tx_joint/tx/generalized_force");
  const Eigen::VectorXd fy = s.result.solution.column("/jointset/ty_joint/ty/generalized_force");
  double largest = 0;
  for (int i = 1; i + 1 < fx.size(); ++i) largest = std::max(largest, std::hypot(fx[i], fy[i]));
  EXPECT_LE(largest, 11 + 1e-6);
  EXPECT_GT(largest, 11 - 1e-4);
}

TEST(ParticleSetups, C_MatchesTheKktSolutionWithTheViaPoint) {
  const SolvedParticle s = solveSetup("particle_C.xml");
  expectMatchesReference(s, test::solveParticleByKkt(test::particleProblemC()));
  const Eigen::MatrixXd q = nodes(s.result.solution);
  EXPECT_NEAR(q(10, 0), 0.5, 1e-9);
  EXPECT_NEAR(q(10, 1), 0.5, 1e-9);
}

TEST(ParticleSetups, SummarySaysSuccessWithTheObjectiveBreakdown) {
  const SolvedParticle s = solveSetup("particle_A.xml");
  std::ifstream in(std::filesystem::path(s.folder) / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["status"], "Solve_Succeeded");
  EXPECT_TRUE(summary["success"].get<bool>());
  EXPECT_NEAR(summary["objective_breakdown"]["fuel"].get<double>(), summary["objective"].get<double>(), 1e-12);
  EXPECT_EQ(summary["num_variables"].get<int>(), 42);  // 21 nodes x 2 coordinates
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(s.folder) / "solution.sto"));
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(s.folder) / "history.csv"));
}

TEST(ParticleSetups, A_ApproachesTheContinuousOptimumAsTheMeshRefines) {
  test::ParticleProblem continuous;
  const double optimum = test::particleContinuousOptimum(continuous);  // 75.177...
  double previousError = std::numeric_limits<double>::infinity();
  for (int n : {20, 40, 80, 160}) {
    const SolvedParticle s = solveSetup("particle_A.xml", n);
    ASSERT_TRUE(s.result.solver.success) << "n = " << n;
    const double error = std::abs(s.result.solver.objective - optimum);
    // First order: the error halves when the mesh does.
    EXPECT_LT(error, 0.6 * previousError) << "n = " << n;
    previousError = error;
  }
  EXPECT_LT(previousError / optimum, 3e-3);
}

}  // namespace
}  // namespace spacetime
