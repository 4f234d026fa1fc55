// Specification: mesh continuation (SpacetimeTool's mesh_continuation). Coarser meshes are solved
// first, each from the previous solution (motion and contact forces), then the setup's own mesh;
// the final answer is the direct solve's (the same optimum), each stage is reported, and bad
// stage lists are input errors at their element.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "Core/Common/Error.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"

namespace spacetime {
namespace {

std::filesystem::path continuationFolder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("spacetime_continuation_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

std::string setup(const std::string& name) { return std::string(SPACETIME_SOURCE_DIR) + "/Setups/" + name + ".xml"; }

TEST(MeshContinuation, CoarseThenFineReachesTheDirectSolvesOptimumAndReportsEachStage) {
  auto direct = readSetup(setup("pendulum_swingup"), test::builtinRegistry());
  const SpacetimeTool::Result once = direct->run(continuationFolder("direct").string());
  ASSERT_EQ(once.solver.status, "Solve_Succeeded");
  EXPECT_TRUE(once.continuation.empty());

  auto staged = readSetup(setup("pendulum_swingup"), test::builtinRegistry());
  staged->mesh_continuation = std::vector<int>{10, 25};
  const SpacetimeTool::Result r = staged->run(continuationFolder("staged").string());
  ASSERT_EQ(r.continuation.size(), 2u);
  EXPECT_EQ(r.continuation[0].meshSize, 10);
  EXPECT_EQ(r.continuation[1].meshSize, 25);
  for (const auto& stage : r.continuation) EXPECT_TRUE(stage.solver.success) << stage.solver.status;
  ASSERT_EQ(r.solver.status, "Solve_Succeeded");
  EXPECT_EQ(staged->parameterization->meshSize(), 50);  // the setup's own mesh, restored
  EXPECT_NEAR(r.solver.objective, once.solver.objective, 1e-6 * std::abs(once.solver.objective));
  // The final solve starts from the coarse solution, far closer to feasible than the generated
  // guess (Ipopt starts each solve with its barrier again, so iterations need not drop).
  ASSERT_FALSE(r.solver.history.empty());
  ASSERT_FALSE(once.solver.history.empty());
  EXPECT_LT(r.solver.history.front().primalInfeasibility, 0.1 * once.solver.history.front().primalInfeasibility);
  std::cout << "[ continuation ] direct " << once.solver.iterations << " iterations; stages "
            << r.continuation[0].solver.iterations << " + " << r.continuation[1].solver.iterations << " + "
            << r.solver.iterations << "; initial infeasibility " << once.solver.history.front().primalInfeasibility
            << " direct, " << r.solver.history.front().primalInfeasibility << " after the stages\n";
}

TEST(MeshContinuation, StagesMustBeIncreasingAndCoarserThanTheMesh) {
  for (const std::vector<int>& bad : {std::vector<int>{25, 10}, std::vector<int>{0}, std::vector<int>{50}}) {
    auto tool = readSetup(setup("pendulum_swingup"), test::builtinRegistry());
    tool->mesh_continuation = bad;
    EXPECT_THROW(tool->validate(), InputError) << bad.front();
  }
}

TEST(MeshContinuation, AFineMeshIsFirstSolvedOnFourfoldCoarserMeshesFromCoarseMesh) {
  auto tool = readSetup(setup("double_pendulum_swingup"), test::builtinRegistry());
  EXPECT_EQ(tool->coarse_mesh, 25);
  EXPECT_TRUE(tool->continuationMeshes().empty());  // 50 intervals: fewer than 4 times 25
  tool->parameterization->setMeshSize(100);
  EXPECT_EQ(tool->continuationMeshes(), (std::vector<int>{25}));
  tool->parameterization->setMeshSize(800);
  EXPECT_EQ(tool->continuationMeshes(), (std::vector<int>{25, 100, 400}));
  tool->coarse_mesh = 10;
  EXPECT_EQ(tool->continuationMeshes(), (std::vector<int>{10, 40, 160, 640}));
  tool->mesh_continuation = std::vector<int>{200};  // the user's stages replace the chosen ones
  EXPECT_EQ(tool->continuationMeshes(), (std::vector<int>{200}));
  tool->mesh_continuation = std::vector<int>{};
  tool->coarse_mesh = 0;
  EXPECT_TRUE(tool->continuationMeshes().empty());
  tool->coarse_mesh = -1;
  EXPECT_THROW(tool->validate(), InputError);
}

TEST(MeshContinuation, AGivenInitialGuessIsTheStartSoNoCoarseMeshIsSolvedFirst) {
  auto tool = readSetup(setup("double_pendulum_swingup"), test::builtinRegistry());
  tool->parameterization->setMeshSize(200);
  ASSERT_FALSE(tool->continuationMeshes().empty());
  tool->initial_guess.set("anything.sto");
  EXPECT_TRUE(tool->continuationMeshes().empty());
}

TEST(MeshContinuation, AfterAChosenCoarseStageFailsTheSetupsMeshStartsFromItsOwnGuess) {
  // 20 iterations stop the 25-interval solve (it needs 31); the 200-interval solve then starts
  // where the direct solve does, not from the unfinished coarse motion.
  auto limited = [] {
    auto tool = readSetup(setup("double_pendulum_swingup"), test::builtinRegistry());
    tool->parameterization->setMeshSize(200);
    dynamic_cast<Property<int>&>(*tool->solver->findProperty("max_iterations")) = 20;
    return tool;
  };
  auto staged = limited();
  const SpacetimeTool::Result r = staged->run(continuationFolder("failed_stage").string());
  ASSERT_EQ(r.continuation.size(), 1u);  // the later stage is not run
  EXPECT_FALSE(r.continuation[0].solver.success);
  auto direct = limited();
  direct->coarse_mesh = 0;
  const SpacetimeTool::Result once = direct->run(continuationFolder("failed_direct").string());
  ASSERT_FALSE(r.solver.history.empty());
  ASSERT_FALSE(once.solver.history.empty());
  EXPECT_EQ(r.solver.history.front().primalInfeasibility, once.solver.history.front().primalInfeasibility);
  EXPECT_EQ(r.solver.history.front().objective, once.solver.history.front().objective);
}

// Solved directly on 200 intervals from the generated guess, the double pendulum ends at the
// other local optimum (589.10) at an acceptable level only; the coarse-to-fine default reaches the
// coarse meshes' optimum, the one the 50-interval setup finds (542.50), in few iterations in all.
TEST(MeshContinuation, TheDoublePendulumOnAFineMeshReachesTheCoarseMeshesOptimumByDefault) {
  auto coarse = readSetup(setup("double_pendulum_swingup"), test::builtinRegistry());
  const SpacetimeTool::Result onFifty = coarse->run(continuationFolder("fifty").string());
  ASSERT_EQ(onFifty.solver.status, "Solve_Succeeded");

  auto fine = readSetup(setup("double_pendulum_swingup"), test::builtinRegistry());
  fine->parameterization->setMeshSize(200);
  const SpacetimeTool::Result r = fine->run(continuationFolder("fine").string());
  ASSERT_EQ(r.continuation.size(), 2u);
  EXPECT_EQ(r.continuation[0].meshSize, 25);
  EXPECT_EQ(r.continuation[1].meshSize, 100);
  ASSERT_EQ(r.solver.status, "Solve_Succeeded");
  EXPECT_NEAR(r.solver.objective, onFifty.solver.objective, 1e-4 * onFifty.solver.objective);
  int total = r.solver.iterations;
  for (const auto& stage : r.continuation) total += stage.solver.iterations;
  EXPECT_LE(total, 60);

  auto direct = readSetup(setup("double_pendulum_swingup"), test::builtinRegistry());
  direct->parameterization->setMeshSize(200);
  direct->coarse_mesh = 0;
  const SpacetimeTool::Result once = direct->run(continuationFolder("direct").string());
  EXPECT_TRUE(once.continuation.empty());
  EXPECT_GT(once.solver.objective, r.solver.objective + 1);
  std::cout << "[ continuation ] 200 intervals: by default " << total << " iterations in all, objective "
            << r.solver.objective << "; directly " << once.solver.iterations << " iterations, " << once.solver.status
            << ", objective " << once.solver.objective << "\n";
}

}  // namespace
}  // namespace spacetime
