// `spacetime-tool study`: a bad study file is refused with its file and line, exit 2, before
// any variant runs or any folder is made.
#include <gtest/gtest.h>

#include <filesystem>

#include "Tests/Core/Study/StudyTestSupport.h"
#include "Tests/Support/Expectations.h"

namespace spacetime {
namespace {

TEST(StudyCli, ABadStudyIsRefusedAtItsLineBeforeAnyVariantRuns) {
  const std::string study = test::writeStudyFile(
      "  <results_directory>out</results_directory>\n"
      "  <sweeps><Sweep name=\"u\"><path>solver/max_iterations</path><values>100; many</values></Sweep></sweeps>\n");
  const test::ToolRun run = test::runTool("study " + test::quoted(study));
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_CONTAINS(run.err, study + ":4: error:");
  EXPECT_CONTAINS(run.err, "the value 'many' for solver/max_iterations");
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(study).parent_path() / "out"));
}

TEST(StudyCli, AStudyFileThatIsNoStudyIsRefused) {
  const test::ToolRun run = test::runTool("study " + test::quoted(test::kSource + "/Setups/pendulum_swingup.xml"));
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_CONTAINS(run.err, "SpacetimeStudy");
}

}  // namespace
}  // namespace spacetime
