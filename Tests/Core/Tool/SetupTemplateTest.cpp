// Specification of the setups a newcomer starts from (Core/Tool/SetupTemplate.cpp), run as a user
// runs them: `print-xml SpacetimeTool` names every required element, and `spacetime-tool new`
// writes a setup that solves and verifies as written, for an .osim model with a floating base
// on contact and for a URDF arm.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "Tests/Support/Expectations.h"
#include "Tests/Support/ToolRuns.h"

namespace spacetime {
namespace {
namespace fs = std::filesystem;

using test::kSource;
using test::kTool;
using test::runTool;

TEST(SetupTemplate, PrintXmlOfSpacetimeToolNamesEveryRequiredElement) {
  const test::ToolRun run = runTool("print-xml SpacetimeTool");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  for (const char* element : {"<model_file>", "<time_range>", "<parameterization>", "<HermiteSimpsonCollocation",
                              "<objectives>", "<Effort", "<solver>", "<IpoptSolver", "<verifier>",
                              "<ForwardDynamicsVerifier"})
    EXPECT_CONTAINS(run.out, element);
}

TEST(SetupTemplate, APrintedTemplateWithAModelRuns) {
  // The template as printed, with only the model and a task filled in, solves.
  const fs::path dir = test::freshTestFolder("spacetime_setuptemplate", "printed");
  std::string text = runTool("print-xml SpacetimeTool").out;
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("<model_file></model_file>", "<model_file>" + kSource + "/Models/pendulum.osim</model_file>");
  replace("<constraints/>",
          "<constraints><PoseAtTime name=\"up\"><time>end</time><coordinates>q</coordinates>"
          "<values>0.5</values><speeds>0</speeds></PoseAtTime></constraints>");
  std::ofstream(dir / "printed.xml") << text;
  const test::ToolRun run = runTool(test::quoted((dir / "printed.xml").string()) + " --results-dir " +
                                    test::quoted((dir / "results").string()));
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  fs::remove_all(dir);
}

/// `spacetime-tool new` for `model` into a fresh folder, then the written setup run as written.
void newSetupSolves(const std::string& model, const std::string& expectInSetup) {
  const fs::path dir = test::freshTestFolder("spacetime_setuptemplate", model);
  const fs::path setup = dir / "setups" / "mine.xml";
  const test::ToolRun made =
      runTool("new " + test::quoted(setup.string()) + " --model " + test::quoted(kSource + "/Models/" + model));
  ASSERT_EQ(made.exitCode, 0) << made.err;
  EXPECT_CONTAINS(made.out, "wrote ");
  const std::string text = test::readText(setup);
  EXPECT_CONTAINS(text, "<model_file>../../");  // relative to the setup's own folder
  EXPECT_CONTAINS(text, expectInSetup);
  const test::ToolRun solved = runTool(test::quoted(setup.string()));
  EXPECT_EQ(solved.exitCode, 0) << solved.out << solved.err;
  const auto summary = nlohmann::json::parse(test::readText(dir / "setups" / "results" / "mine" / "summary.json"));
  EXPECT_EQ(summary["status"], "Solve_Succeeded");
  EXPECT_TRUE(summary["verification"]["passed"].get<bool>());

  // A second `new` onto the same file is refused unless told to.
  const test::ToolRun again =
      runTool("new " + test::quoted(setup.string()) + " --model " + test::quoted(kSource + "/Models/" + model));
  EXPECT_EQ(again.exitCode, 2);
  EXPECT_CONTAINS(again.err, "exists; give --force to overwrite it");
  EXPECT_EQ(test::readText(setup), text);
  fs::remove_all(dir);
}

TEST(SetupTemplate, NewOnLuxoWritesAStanceOnItsFeetThatSolves) {
  newSetupSolves("luxo.osim", "<ContactPhase name=\"stance\">\n            <markers>heel toe</markers>");
}

TEST(SetupTemplate, NewOnThePandaUrdfWritesAReachThatSolves) { newSetupSolves("panda_arm.urdf", "panda_joint1"); }

TEST(SetupTemplate, NewOnAMissingModelIsBadInput) {
  const fs::path dir = test::freshTestFolder("spacetime_setuptemplate", "missing");
  const test::ToolRun run = runTool("new " + test::quoted((dir / "x.xml").string()) + " --model nowhere.osim");
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_CONTAINS(run.err, "nowhere.osim");
  EXPECT_FALSE(fs::exists(dir / "x.xml"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace spacetime
