// luxo_jump on other meshes: its takeoff and touchdown are phase boundaries of the mesh whatever
// num_intervals says, so on 40 and 50 intervals (knots every 0.03 and 0.024 s, neither through
// 0.4 or 0.8 s) nothing warns and the feet stay on their ground points through both stances; and
// the unactuated residual between the points falls with the mesh as a discretization error does.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "Core/Model/Model.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Tests/Support/ToolRuns.h"

namespace spacetime {
namespace {

SpacetimeTool::Result solveLuxoJump(const std::vector<std::pair<std::string, std::string>>& edits,
                                    const std::string& name) {
  const auto folder = test::freshTestFolder("spacetime_luxo_mesh", name);
  const auto file = folder / "setup.xml";
  std::ofstream(file) << test::editedSetup("luxo_jump", edits);
  auto tool = readSetup(file.string(), test::builtinRegistry());
  return tool->run((folder / "results").string());
}

std::pair<std::string, std::string> intervals(int N) {
  return {"<num_intervals>60<", "<num_intervals>" + std::to_string(N) + "<"};
}

TEST(LuxoJumpMesh, OnFortyAndFiftyIntervalsTheFeetStayOnTheirGroundPoints) {
  const auto model = Model::load(std::string(SPACETIME_SOURCE_DIR) + "/Models/luxo.osim");
  auto data = model->createData();
  const int n = model->numCoordinates();
  for (int N : {40, 50}) {
    SCOPED_TRACE("num_intervals " + std::to_string(N));
    const SpacetimeTool::Result r = solveLuxoJump({intervals(N)}, "n" + std::to_string(N));
    ASSERT_EQ(r.solver.status, "Solve_Succeeded");
    EXPECT_TRUE(r.warnings.empty());
    const Trajectory& s = r.solution;
    int checked = 0;
    for (int row = 0; row < s.numRows(); ++row) {
      const double t = s.times()[row];
      const bool first = t <= 0.4 + 1e-9, second = t >= 0.8 - 1e-9;
      if (!first && !second) continue;
      Eigen::VectorXd q(n);
      for (int i = 0; i < n; ++i) q[i] = s.value(row, s.columnIndex(model->coordinates()[i].path + "/value"));
      const double heelX = first ? -0.1 : 0.3, toeX = first ? 0.1 : 0.5;
      const Eigen::Vector3d heel = model->markerPosition(*data, q, model->markerIndex("heel"));
      const Eigen::Vector3d toe = model->markerPosition(*data, q, model->markerIndex("toe"));
      EXPECT_NEAR(heel.x(), heelX, 1e-4) << "t = " << t;
      EXPECT_NEAR(toe.x(), toeX, 1e-4) << "t = " << t;
      EXPECT_NEAR(heel.y(), 0, 1e-4) << "t = " << t;
      EXPECT_NEAR(toe.y(), 0, 1e-4) << "t = " << t;
      ++checked;
    }
    EXPECT_GT(checked, 2 * N / 3);
  }
}

TEST(LuxoJumpMesh, TheResidualBetweenThePointsFallsAtLeastThreefoldWhenTheMeshIsHalved) {
  // With the force zero at takeoff and touchdown, both meshes find the same kind of motion.
  const std::pair<std::string, std::string> soft{"<friction_coefficient>0.8</friction_coefficient>",
                                                  "<friction_coefficient>0.8</friction_coefficient>\n"
                                                  "            <zero_force_at_transitions>true</zero_force_at_transitions>"};
  const std::pair<std::string, std::string> softLanding{
      "<friction_coefficient>0.8</friction_coefficient>\n        </ContactPhase>\n        <NonPenetration",
      "<friction_coefficient>0.8</friction_coefficient>\n            <zero_force_at_transitions>true</zero_force_at_transitions>\n"
      "        </ContactPhase>\n        <NonPenetration"};
  const SpacetimeTool::Result coarse = solveLuxoJump({soft, softLanding, test::withoutMeshRefinement()}, "coarse");
  const SpacetimeTool::Result fine = solveLuxoJump({soft, softLanding, test::withoutMeshRefinement(), intervals(120)}, "fine");
  ASSERT_EQ(coarse.solver.status, "Solve_Succeeded");
  ASSERT_EQ(fine.solver.status, "Solve_Succeeded");
  std::cout << "[ residual ] 60 intervals: " << coarse.soundness.maxUnactuatedResidual << " N, 120: "
            << fine.soundness.maxUnactuatedResidual << " N\n";
  EXPECT_LE(fine.soundness.maxUnactuatedResidual, coarse.soundness.maxUnactuatedResidual / 3);
}

}  // namespace
}  // namespace spacetime
