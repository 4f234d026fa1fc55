// Specification: the physical law is part of every setup. A coordinate no actuator drives feels
// no generalized force unless the setup says `unactuated_dynamics` false; listing
// UnactuatedDynamics changes nothing; saying both is an input error at the property. And what a
// user should know before trusting a solve (a contact boundary inside a mesh interval) is a
// warning in the result and in summary.json.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "Core/Common/Error.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Tests/Support/ToolRuns.h"

namespace spacetime {
namespace {

std::filesystem::path toolFolder(const std::string& name) { return test::freshTestFolder("spacetime_tool", name); }

std::string sourceDir() { return SPACETIME_SOURCE_DIR; }

/// luxo_jump's setup text, edited (test::editedSetup).
std::string editedLuxoJump(const std::vector<std::pair<std::string, std::string>>& edits) {
  return test::editedSetup("luxo_jump", edits);
}

std::unique_ptr<SpacetimeTool> setupFromText(const std::string& text, const std::string& name) {
  const std::filesystem::path file = toolFolder(name) / "setup.xml";
  std::ofstream(file) << text;
  return readSetup(file.string(), test::builtinRegistry());
}

/// luxo_jump's constraints with the law listed first, as a setup may still do.
const std::pair<std::string, std::string> kListTheLaw{"<constraints>",
                                                      "<constraints>\n        <UnactuatedDynamics name=\"physics\"/>"};

TEST(SpacetimeTool, TheLawHoldsByDefaultAsIfTheSetupListedIt) {
  // One solve on the shipped mesh each (refinement rounds would only repeat the comparison).
  const std::pair<std::string, std::string> oneMesh{"<MeshRefinement name=\"error_control\"/>",
                                                    "<MeshRefinement name=\"error_control\"> <max_rounds>0</max_rounds> </MeshRefinement>"};
  auto listed = setupFromText(editedLuxoJump({kListTheLaw, oneMesh}), "listed");
  auto unlisted = setupFromText(editedLuxoJump({oneMesh}), "unlisted");
  ASSERT_EQ(listed->constraints.items().size(), unlisted->constraints.items().size() + 1);
  const SpacetimeTool::Result a = listed->run(toolFolder("listed_results").string());
  const SpacetimeTool::Result b = unlisted->run(toolFolder("unlisted_results").string());
  ASSERT_TRUE(a.solver.success) << a.solver.status;
  // The same rows in the same place (the default law comes first): the same solve.
  EXPECT_EQ(b.numConstraints, a.numConstraints);
  EXPECT_EQ(b.solver.iterations, a.solver.iterations);
  EXPECT_EQ(b.solver.objective, a.solver.objective);
  EXPECT_LT(b.soundness.maxUnactuatedResidual, 0.5 * 16.7);  // a third of the lamp's weight
}

/// luxo_jump solved for one iteration as shipped and with `property` set false (its problems'
/// sizes are what matter).
std::pair<SpacetimeTool::Result, SpacetimeTool::Result> oneIterationWithAndWithout(const std::string& property) {
  const std::pair<std::string, std::string> oneIteration{"<max_iterations>500</max_iterations>",
                                                          "<max_iterations>1</max_iterations>"};
  auto with = setupFromText(editedLuxoJump({oneIteration}), property + "_with");
  auto without = setupFromText(
      editedLuxoJump({{"<constraints>", "<" + property + ">false</" + property + ">\n    <constraints>"}, oneIteration}),
      property + "_without");
  return {with->run(toolFolder(property + "_with_results").string()),
          without->run(toolFolder(property + "_without_results").string())};
}

TEST(SpacetimeTool, UnactuatedDynamicsFalseDropsTheLawsRows) {
  const auto [a, b] = oneIterationWithAndWithout("unactuated_dynamics");
  // Three unactuated base coordinates, one row each at every evaluation point (Hermite-Simpson on
  // 60 intervals in three phases: 121 points, and a second node at each of the two boundaries).
  EXPECT_EQ(a.numConstraints - b.numConstraints, 3 * 123);
}

TEST(SpacetimeTool, TheModelsClampedRangesBoundTheMotionUnlessCoordinateRangesIsFalse) {
  const auto [a, b] = oneIterationWithAndWithout("coordinate_ranges");
  // luxo.osim clamps its three hinges (not the floating base): one row each at each of the 123
  // evaluation points.
  EXPECT_EQ(a.numConstraints - b.numConstraints, 3 * 123);
  EXPECT_TRUE(a.refinement.rounds.empty());  // a failed solve is not refined
}

TEST(SpacetimeTool, UnactuatedDynamicsFalseWithTheLawListedIsAnErrorAtTheProperty) {
  const std::string text =
      editedLuxoJump({kListTheLaw, {"<constraints>", "<unactuated_dynamics>false</unactuated_dynamics>\n    <constraints>"}});
  try {
    setupFromText(text, "contradiction");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("setup.xml"), std::string::npos) << message;
    EXPECT_NE(message.find("unactuated_dynamics"), std::string::npos) << message;
    EXPECT_NE(message.find("'physics'"), std::string::npos) << message;
  }
}

TEST(SpacetimeTool, AContactBoundaryInsideAMeshIntervalIsAWarningInTheSummary) {
  const std::pair<std::string, std::string> oneIteration{"<max_iterations>500</max_iterations>",
                                                          "<max_iterations>1</max_iterations>"};
  // 40 Bezier segments (a scheme without phases) on [0, 1.2] s: knots every 0.03 s, so takeoff
  // (0.4 s) and touchdown (0.8 s) fall inside intervals.
  const std::pair<std::string, std::string> bezier{
      "<HermiteSimpsonCollocation name=\"mesh\">\n            <num_intervals>60</num_intervals>\n        "
      "</HermiteSimpsonCollocation>",
      "<CubicBezier name=\"mesh\"><num_segments>40</num_segments></CubicBezier>"};
  auto coarse = setupFromText(editedLuxoJump({oneIteration, bezier, test::withoutMeshRefinement()}), "coarse");
  const SpacetimeTool::Result r = coarse->run(toolFolder("coarse_results").string());
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_NE(r.warnings[0].find("'takeoff'"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("[0.39, 0.42] s"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[1].find("'landing'"), std::string::npos) << r.warnings[1];
  EXPECT_NE(r.warnings[1].find("[0.78, 0.81] s"), std::string::npos) << r.warnings[1];
  EXPECT_NE(test::readText(r.resultsDirectory + "/summary.json").find("inside the mesh interval [0.78, 0.81] s"), std::string::npos);

  auto shipped = setupFromText(editedLuxoJump({oneIteration}), "shipped");
  EXPECT_TRUE(shipped->run(toolFolder("shipped_results").string()).warnings.empty());
  // Hermite-Simpson on the same 40 intervals makes the boundaries knots of its phases: no warning.
  auto phases = setupFromText(editedLuxoJump({oneIteration, {"<num_intervals>60<", "<num_intervals>40<"}}), "phases");
  EXPECT_TRUE(phases->run(toolFolder("phases_results").string()).warnings.empty());
}

}  // namespace
}  // namespace spacetime

namespace spacetime {
namespace {

TEST(SpacetimeTool, ActuatorForceVariablesStateTheCartPoleAnotherWayWithTheSameOptimumAndMotion) {
  // The cart-pole: its cart driven (a force variable and a definition row at each point), its
  // pole passive (the law's rows, unchanged).
  const std::pair<std::string, std::string> forceVariables{
      "<constraints>", "<actuator_force_variables>true</actuator_force_variables>\n    <constraints>"};
  auto implicit = setupFromText(test::editedSetup("cartpole_swingup", {}), "implicit");
  auto lifted = setupFromText(test::editedSetup("cartpole_swingup", {forceVariables}), "force_variables");
  ASSERT_TRUE(lifted->actuator_force_variables);
  const SpacetimeTool::Result a = implicit->run(toolFolder("implicit_results").string());
  const SpacetimeTool::Result b = lifted->run(toolFolder("force_variables_results").string());
  ASSERT_TRUE(a.solver.success) << a.solver.status;
  ASSERT_TRUE(b.solver.success) << b.solver.status;
  EXPECT_GT(b.numVariables, a.numVariables);
  EXPECT_EQ(b.numConstraints - a.numConstraints, b.numVariables - a.numVariables);  // a row per variable
  EXPECT_NEAR(b.solver.objective, a.solver.objective, 1e-6 * a.solver.objective);
  // The same motion, and the same forces written for it (inverse dynamics of that motion).
  for (const std::string column : {"/jointset/hinge/theta/value", "/jointset/rail/x/generalized_force"}) {
    ASSERT_TRUE(b.solution.hasColumn(column)) << column;
    EXPECT_LT((b.solution.column(column) - a.solution.column(column)).cwiseAbs().maxCoeff(),
              1e-4 * std::max(1.0, a.solution.column(column).cwiseAbs().maxCoeff()))
        << column;
  }
  ASSERT_TRUE(b.verified);
  EXPECT_TRUE(b.verification.passed) << (b.verification.problems.empty() ? "" : b.verification.problems.front());
}

}  // namespace
}  // namespace spacetime
