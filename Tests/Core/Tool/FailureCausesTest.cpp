// Specification of what the tool says after a failed solve (Core/Tool/FailureCauses.cpp and
// SpacetimeTool's explainFailure), run as a user runs it: the shipped setups edited the way a
// newcomer edits them, the message printed and the exit code.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "Tests/Support/Expectations.h"
#include "Tests/Support/ToolRuns.h"

namespace spacetime {
namespace {
namespace fs = std::filesystem;

using test::kSource;
using test::kTool;

/// The shipped setup `name` with each (from, to) replaced, written into a fresh folder (the model
/// path made absolute), and the tool run on it.
test::ToolRun runEdited(const std::string& name, const std::map<std::string, std::string>& edits, fs::path& folder) {
  folder = test::freshTestFolder("spacetime_failurecauses", name);
  std::string text = test::readText(kSource + "/Setups/" + name + ".xml");
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("no '" + from + "' in " + name);
    text.replace(at, from.size(), to);
  };
  replace("../Models/", kSource + "/Models/");
  for (const auto& [from, to] : edits) replace(from, to);
  std::ofstream(folder / "setup.xml") << text;
  return test::runTool(kTool, test::quoted((folder / "setup.xml").string()) + " --results-dir " +
                                  test::quoted((folder / "results").string()));
}

TEST(FailureCauses, ACartForceTooWeakToSwingThePoleUpIsNamedFirstWithWhenItIsHeld) {
  fs::path folder;
  const auto run = runEdited("cartpole_swingup", {{"<lower>-20</lower>", "<lower>-2</lower>"},
                                                  {"<upper>20</upper>", "<upper>2</upper>"}},
                             folder);
  EXPECT_EQ(run.exitCode, 1) << run.err;
  EXPECT_CONTAINS(run.out, "likely causes, physical first:\n  1. GeneralizedForceBounds 'force_limit': x generalized "
                           "force is held at its lower bound -2 at ");
  EXPECT_CONTAINS(run.out, "its upper bound 2 at ");
  EXPECT_CONTAINS(run.out, "the task may need more than this limit allows");
  // The violations name the coordinate and the interval's times, not indices.
  EXPECT_CONTAINS(run.out, "HermiteSimpsonCollocation 'mesh' on t = ");
  EXPECT_CONTAINS(run.out, "Simpson defect of q (from dq/ds) of theta");
  EXPECT_EQ(run.out.find("coordinate 1 on interval"), std::string::npos) << run.out;
  EXPECT_CONTAINS(run.out, "what to try:\n");
  EXPECT_CONTAINS(run.out, "a finer mesh: HermiteSimpsonCollocation 'mesh' has 50 intervals");
  const auto summary = nlohmann::json::parse(test::readText(folder / "results" / "summary.json"));
  ASSERT_TRUE(summary.contains("likely_causes"));
  EXPECT_NE(summary["likely_causes"][0].get<std::string>().find("force_limit"), std::string::npos);
  EXPECT_FALSE(summary["what_to_try"].empty());
  fs::remove_all(folder);
}

TEST(FailureCauses, AMinimumTimeSwingUpWithTooShortATimeRangeNamesTheFinalTimeAtItsBound) {
  // |tau| <= 5 N m needs 2.39 s; the final time may reach 2 s only.
  fs::path folder;
  const auto run = runEdited("pendulum_swingup",
                             {{"<time_range>0 1</time_range>",
                               "<time_range>0 2</time_range><final_time_bounds>0.5 2</final_time_bounds>"},
                              {"<Effort name=\"effort\"/>", "<FinalTime name=\"time\"/>"},
                              {"<lower>-100</lower>", "<lower>-5</lower>"},
                              {"<upper>100</upper>", "<upper>5</upper>"}},
                             folder);
  EXPECT_EQ(run.exitCode, 1) << run.err;
  EXPECT_CONTAINS(run.out, "  1. the final time is at its upper bound 2: the task may need it beyond that bound");
  EXPECT_CONTAINS(run.out, "GeneralizedForceBounds 'torque_limit': q generalized force is held at");
  EXPECT_CONTAINS(run.out, "a wider <final_time_bounds>");
  fs::remove_all(folder);
}

TEST(FailureCauses, ASolveStoppedAtItsIterationLimitSuggestsMoreIterations) {
  fs::path folder;
  const auto run = runEdited("cartpole_swingup",
                             {{"<IpoptSolver name=\"ipopt\">", "<IpoptSolver name=\"ipopt\"><max_iterations>5</max_iterations>"}},
                             folder);
  EXPECT_EQ(run.exitCode, 1) << run.err;
  EXPECT_CONTAINS(run.out, "more iterations: IpoptSolver 'ipopt' stopped at <max_iterations>5</max_iterations>");
  fs::remove_all(folder);
}

TEST(FailureCauses, ViolationsWithinTheSolversToleranceAreLeftOut) {
  // A solve stopped early: every violation listed exceeds the tolerance (1e-8 relative to the
  // bound), none is rounding-level padding.
  fs::path folder;
  const auto run = runEdited("cartpole_swingup",
                             {{"<IpoptSolver name=\"ipopt\">", "<IpoptSolver name=\"ipopt\"><max_iterations>3</max_iterations>"}},
                             folder);
  EXPECT_EQ(run.exitCode, 1) << run.err;
  const auto summary = nlohmann::json::parse(test::readText(folder / "results" / "summary.json"));
  ASSERT_FALSE(summary["worst_violations"].empty());
  for (const auto& v : summary["worst_violations"]) EXPECT_GT(v["violation"].get<double>(), 1e-8) << v.dump();
  fs::remove_all(folder);
}

TEST(FailureCauses, APoseInDegreesIsAnInputErrorThatAsksForRadians) {
  fs::path folder;
  const auto run = runEdited("pendulum_swingup", {{"<values>1.5707963267948966</values>", "<values>90</values>"}},
                             folder);
  EXPECT_EQ(run.exitCode, 2) << run.out;
  EXPECT_CONTAINS(run.err, "setup.xml:");
  EXPECT_CONTAINS(run.err, "PoseAtTime[name=upright_at_rest]/values: value 90 of coordinate 'q' is outside its range");
  EXPECT_CONTAINS(run.err, "did you mean radians? 90 degrees is 1.5708 rad");
  EXPECT_FALSE(fs::exists(folder / "results" / "summary.json"));
  fs::remove_all(folder);
}

TEST(FailureCauses, ABoundOutsideTheModelsRangeIsAnInputError) {
  // The hinge's range in cartpole.osim is +-2 pi: a bound written in degrees lies outside it.
  fs::path folder;
  const auto run = runEdited("cartpole_swingup",
                             {{"<CoordinateBounds name=\"rail\">\n            <coordinates>x</coordinates>\n"
                               "            <lower>-1</lower>\n            <upper>1</upper>",
                               "<CoordinateBounds name=\"rail\">\n            <coordinates>theta</coordinates>\n"
                               "            <lower>-180</lower>\n            <upper>180</upper>"}},
                             folder);
  EXPECT_EQ(run.exitCode, 2) << run.out;
  EXPECT_CONTAINS(run.err, "CoordinateBounds[name=rail]/lower: lower bound -180 of coordinate 'theta' is outside its range");
  fs::remove_all(folder);
}

}  // namespace
}  // namespace spacetime
