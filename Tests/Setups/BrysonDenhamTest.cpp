// Setups/bryson_denham.xml end to end through the tool: a state constraint with a touching arc,
// whose junctions (t = 3l and 1 - 3l, where dF/dt jumps) no halving of the mesh puts on a knot.
// Mesh refinement on the kinematic defect clusters the intervals there and reaches the analytic
// optimum 8/(9l) to a part in a million; the given mesh alone does not.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "Core/Problem/TrajectoryParameterization.h"
#include "Core/Tool/MeshRefinement.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Tests/Support/ToolRuns.h"

namespace spacetime {
namespace {

constexpr double kWall = 0.111111111111111;  // the setup's l
const double kOptimum = 8 / (9 * kWall);

struct Solved {
  SpacetimeTool::Result result;
  std::vector<double> knots;  // the final mesh, in seconds (time range [0, 1])
};

/// Setups/bryson_denham.xml with the edits, solved in a fresh folder.
Solved solve(const std::vector<std::pair<std::string, std::string>>& edits) {
  const auto dir = test::freshTestFolder("spacetime_bryson_denham", "run");
  const auto path = dir / "bryson_denham.xml";
  std::ofstream(path) << test::editedSetup("bryson_denham", edits);
  auto tool = readSetup(path.string(), test::builtinRegistry());
  Solved run{tool->run((dir / "results").string()), tool->parameterization->meshKnots()};
  return run;
}

/// The length of the interval of `knots` that holds t.
double intervalAt(const std::vector<double>& knots, double t) {
  const auto right = std::upper_bound(knots.begin(), knots.end(), t);
  return *right - *(right - 1);
}

TEST(BrysonDenhamSetup, RefinementReachesTheAnalyticOptimumToAPartInAMillion) {
  const Solved run = solve({});
  const SpacetimeTool::Result& r = run.result;
  ASSERT_EQ(r.solver.status, "Solve_Succeeded");
  EXPECT_EQ(r.refinement.status, "converged");
  EXPECT_LE(std::abs(r.solver.objective - kOptimum) / kOptimum, 1e-6) << r.solver.objective;
  EXPECT_TRUE(r.verification.passed) << verificationSummaryLine(r.verification);
  // Converged as the rounds show it: the last two optima agree to a part in a million too.
  const auto& rounds = r.refinement.rounds;
  ASSERT_GE(rounds.size(), 2u);
  EXPECT_LE(std::abs(rounds.back().objective - rounds[rounds.size() - 2].objective) / kOptimum, 1e-6);
  EXPECT_DOUBLE_EQ(rounds.back().objective, r.solver.objective);
}

TEST(BrysonDenhamSetup, SoDoOtherWallsAndOtherGivenMeshes) {
  for (const char* wall : {"0.1", "0.15"})
    for (const char* intervals : {"10", "25"}) {
      SCOPED_TRACE(std::string("l = ") + wall + ", " + intervals + " intervals");
      const Solved run = solve({{"<num_intervals>16</num_intervals>", std::string("<num_intervals>") + intervals + "</num_intervals>"},
                             {"<upper>0.111111111111111</upper>", std::string("<upper>") + wall + "</upper>"}});
      const double optimum = 8 / (9 * std::stod(wall));
      ASSERT_EQ(run.result.solver.status, "Solve_Succeeded");
      EXPECT_EQ(run.result.refinement.status, "converged");
      EXPECT_LE(std::abs(run.result.solver.objective - optimum) / optimum, 1e-6) << run.result.solver.objective;
    }
}

TEST(BrysonDenhamSetup, TheRefinedIntervalsClusterAtTheArcsJunctions) {
  const Solved run = solve({});
  ASSERT_EQ(run.result.refinement.status, "converged");
  const double given = 1.0 / 16;
  const double atJunction = std::max(intervalAt(run.knots, 1.0 / 3), intervalAt(run.knots, 2.0 / 3));
  EXPECT_LE(atJunction, given / 8);  // halved at least three times there
  // Away from the junctions the motion is a cubic or at rest: the given intervals stay.
  for (double t : {0.1, 0.5, 0.9}) EXPECT_EQ(intervalAt(run.knots, t), given) << "t = " << t;
}

TEST(BrysonDenhamSetup, TheGivenMeshAloneMissesTheOptimumByMoreThanThat) {
  const Solved run = solve({{"<defect_tolerance>1e-4</defect_tolerance>",
                          "<defect_tolerance>1e-4</defect_tolerance><max_rounds>0</max_rounds>"}});
  ASSERT_EQ(run.result.solver.status, "Solve_Succeeded");
  EXPECT_EQ(run.result.refinement.status, "max_rounds");
  EXPECT_GT(std::abs(run.result.solver.objective - kOptimum) / kOptimum, 1e-5) << run.result.solver.objective;
  EXPECT_GT(run.result.refinement.rounds[0].maxDefect, 1e-4);  // the defect says so
}

}  // namespace
}  // namespace spacetime
