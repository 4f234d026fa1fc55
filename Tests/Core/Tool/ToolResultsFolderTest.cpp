// Specification of the results folder's trouble as `spacetime-tool SETUP` meets it: a folder that
// cannot be written is refused before the solve (exit 2); a disk that fills during the writing
// leaves an earlier run's files as they were and names the file (exit 6).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "Tests/Support/Expectations.h"
#include "Tests/Support/ToolRuns.h"

namespace spacetime {
namespace {
namespace fs = std::filesystem;
using test::quoted;
using test::filesIn;
using test::readText;
using test::ToolRun;
using test::kTool;

/// particle_A's setup, its model path made absolute, written into `dir`.
fs::path writeParticleSetup(const fs::path& dir) {
  const fs::path setup = dir / "particle_A.xml";
  std::ofstream(setup) << test::editedSetup("particle_A", {});
  return setup;
}

TEST(ToolResultsFolder, AFolderThatCannotBeWrittenIsRefusedBeforeTheSolve) {
  const fs::path dir = test::freshTestFolder("spacetime_resultsfolder", "run");
  for (const fs::path& d : {dir.parent_path(), dir}) fs::permissions(d, fs::perms::all, fs::perm_options::add);
  const fs::path setup = writeParticleSetup(dir), readOnly = dir / "read_only";
  fs::create_directories(readOnly);
  fs::permissions(readOnly, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  // Root writes through permissions: run as nobody then, who meets them as any user does.
  const std::string asNobody = "--reuid=65534 --regid=65534 --clear-groups " + quoted(kTool) + " ";
  const std::string args = quoted(setup.string()) + " --results-dir " + quoted((readOnly / "results").string());
  const ToolRun run = ::geteuid() == 0 ? test::runTool("/usr/bin/setpriv", asNobody + args) : test::runTool(kTool, args);
  EXPECT_EQ(run.exitCode, 2) << run.err;
  EXPECT_CONTAINS(run.err, "error: cannot write into '" + (readOnly / "results").string() + "'");
  EXPECT_CONTAINS(run.err, "Permission denied");
  EXPECT_EQ(run.err.find("iter "), std::string::npos) << "the solve started: " << run.err;
}

TEST(ToolResultsFolder, ADiskThatFillsWhileWritingKeepsTheEarlierFilesAndNamesTheOneNotWritten) {
  const fs::path dir = test::freshTestFolder("spacetime_resultsfolder", "run");
  const fs::path setup = writeParticleSetup(dir), results = dir / "results";
  const std::string args = quoted(setup.string()) + " --log-level warn --results-dir " + quoted(results.string());
  ASSERT_EQ(test::runTool(kTool, args).exitCode, 0);
  const std::map<std::string, std::string> before = filesIn(results);
  // A file size limit stands for a full disk: a write past it fails (EFBIG, SIGXFSZ ignored).
  const fs::path script = dir / "limited.sh";
  std::ofstream(script) << "ulimit -f 2\ntrap '' XFSZ\nexec " << quoted(kTool) << " " << args << "\n";
  const ToolRun full = test::runTool("/bin/bash", quoted(script.string()));
  EXPECT_EQ(full.exitCode, 6) << full.err;
  EXPECT_CONTAINS(full.err, "error: the results could not be written: cannot write '" + results.string() + "/");
  EXPECT_CONTAINS(full.err, "an earlier run's files there are as they were");
  EXPECT_EQ(filesIn(results), before);
}

}  // namespace
}  // namespace spacetime
