// A variant's setup: its values in the setup, its model values in a copy of the model, its
// multi-start guess written beside its results; and the pendulum's known answer to a mass sweep.
#include "Core/Study/StudyVariantSetup.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "Core/Component/ComponentPath.h"
#include "Tests/Core/Study/StudyTestSupport.h"
#include "Tests/Support/BuiltinRegistry.h"
#include "Tests/Support/Expectations.h"

namespace spacetime {
namespace {

using test::builtinRegistry;

TEST(StudyVariantSetup, AVariantsSetupHoldsItsValuesAndItsResultsFolder) {
  const auto study = readStudy(test::writeStudyFile("  <sweeps><Sweep name=\"u\"><path>constraints/torque_limit/upper</path>"
                                                    "<values>80; 90</values></Sweep></sweeps>\n"),
                               builtinRegistry());
  const std::string folder = test::freshTestFolder("spacetime_study", "variant").string();
  const auto tool = variantSetup(*study, study->variants()[1], builtinRegistry(), folder);
  const auto* bounds = componentAt(*tool, "constraints/torque_limit");
  ASSERT_NE(bounds, nullptr);
  EXPECT_EQ(dynamic_cast<const Property<std::vector<double>>*>(bounds->findProperty("upper"))->get(),
            std::vector<double>{90});
  EXPECT_EQ(tool->resolvedResultsDirectory(), folder);
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(folder) / "model.osim"));  // no model value
}

TEST(StudyVariantSetup, TheObjectiveOfThePendulumGrowsWithTheSquareOfItsMass) {
  // tau = m (l^2 q'' + g l cos q): the optimal motion does not depend on m, its effort is m^2 times.
  const auto study = readStudy(test::writeStudyFile("  <sweeps><Sweep name=\"m\"><path>model:bodyset/link/mass</path>"
                                                    "<values>1; 2</values></Sweep></sweeps>\n"),
                               builtinRegistry());
  std::vector<double> objectives;
  for (const StudyVariant& v : study->variants()) {
    const std::string folder = test::freshTestFolder("spacetime_study", v.name).string();
    auto tool = variantSetup(*study, v, builtinRegistry(), folder);
    EXPECT_EQ(std::filesystem::exists(std::filesystem::path(folder) / "model.osim"), true);
    objectives.push_back(tool->run().solver.objective);
  }
  EXPECT_NEAR(objectives[1] / objectives[0], 4.0, 1e-6);
}

TEST(StudyVariantSetup, AMultiStartVariantStartsFromItsOwnGuessFile) {
  const auto study = readStudy(
      test::writeStudyFile("  <multi_start><MultiStart name=\"m\"><starts>2</starts></MultiStart></multi_start>\n"),
      builtinRegistry());
  const std::string folder = test::freshTestFolder("spacetime_study", "start").string();
  const auto tool = variantSetup(*study, study->variants()[1], builtinRegistry(), folder);
  EXPECT_EQ(tool->initial_guess.resolved(), (std::filesystem::path(folder) / "initial_guess.sto").string());
  EXPECT_TRUE(std::filesystem::is_regular_file(tool->initial_guess.resolved()));
}

}  // namespace
}  // namespace spacetime
