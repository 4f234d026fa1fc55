// Specification of Ctrl-C and SIGTERM during `spacetime-tool SETUP`, sent to a real child process
// while it solves: the solve stops at the end of its iteration, the results are written with status
// Interrupted, the tool exits 130; a second Ctrl-C quits at once and leaves the folder as it was.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "Tests/Support/ToolRuns.h"

namespace spacetime {
namespace {
namespace fs = std::filesystem;
using test::filesIn;
using test::kTool;
using test::readText;

/// The tool running as a child process, its standard output and error in files.
struct Child {
  pid_t pid = -1;
  fs::path out, err;
};

/// Starts the tool with `args`.
Child startTool(const std::vector<std::string>& args, const fs::path& capture) {
  Child child{-1, capture / "out", capture / "err"};
  std::vector<std::string> command{kTool};
  command.insert(command.end(), args.begin(), args.end());
  child.pid = ::fork();
  if (child.pid == 0) {
    const int out = ::open(child.out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(child.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(err, STDERR_FILENO);
    std::vector<char*> argv;
    for (std::string& a : command) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return child;
}

/// Waits (up to a minute) until `file` holds `part` after the first `marker`; false if it never does.
bool waitForText(const fs::path& file, const std::string& part, const std::string& marker = "") {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string text = readText(file);
    const auto from = marker.empty() ? 0 : text.find(marker);
    if (from != std::string::npos && text.find(part, from) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

/// The child's wait status, once it has ended.
int waitFor(const Child& child) {
  int status = 0;
  ::waitpid(child.pid, &status, 0);
  return status;
}

/// luxo_jump (a solve of several seconds) written into `dir`, with or without its mesh refinement.
fs::path writeLuxoSetup(const fs::path& dir, bool meshRefinement) {
  std::vector<std::pair<std::string, std::string>> edits;
  if (!meshRefinement) edits.push_back(test::withoutMeshRefinement());
  const fs::path setup = dir / "luxo_jump.xml";
  std::ofstream(setup) << test::editedSetup("luxo_jump", edits);
  return setup;
}

nlohmann::json summaryIn(const fs::path& results) { return nlohmann::json::parse(readText(results / "summary.json")); }

TEST(ToolInterruption, ASigintDuringTheSolveWritesThatIterationWithStatusInterruptedAndExits130) {
  const fs::path dir = test::freshTestFolder("spacetime_interrupt", "run");
  const fs::path setup = writeLuxoSetup(dir, false), results = dir / "results";
  const Child child = startTool({setup.string(), "--results-dir", results.string()}, dir);
  ASSERT_TRUE(waitForText(child.err, "iter   10")) << readText(child.err);
  ::kill(child.pid, SIGINT);
  const int status = waitFor(child);
  ASSERT_TRUE(WIFEXITED(status)) << readText(child.err);
  EXPECT_EQ(WEXITSTATUS(status), 130) << readText(child.err);

  const nlohmann::json summary = summaryIn(results);
  EXPECT_EQ(summary["status"], "Interrupted");
  EXPECT_EQ(summary["success"], false);
  EXPECT_EQ(summary["interrupted"]["during"], "the solve");
  const int iteration = summary["interrupted"]["iteration"];
  EXPECT_GE(iteration, 10);
  EXPECT_EQ(summary["iterations"], iteration);
  EXPECT_EQ(summary["verification"]["enabled"], false);  // not run on a point that is not a solution
  EXPECT_EQ(test::lines(readText(results / "history.csv")).size(), static_cast<size_t>(iteration + 2));  // header, 0..k
  EXPECT_TRUE(fs::exists(results / "solution.sto"));
  EXPECT_FALSE(fs::exists(results / "verification.sto"));
  EXPECT_NE(readText(child.err).find("interrupted during the solve at iteration " + std::to_string(iteration)),
            std::string::npos)
      << readText(child.err);
  EXPECT_NE(readText(child.out).find("luxo_jump: Interrupted"), std::string::npos) << readText(child.out);

  // A second run into the same folder, Ctrl-C twice: it quits at once, the folder as it was.
  const std::map<std::string, std::string> before = filesIn(results);
  const Child again = startTool({setup.string(), "--results-dir", results.string()}, dir);
  ASSERT_TRUE(waitForText(again.err, "iter    5"));
  ::kill(again.pid, SIGINT);
  ASSERT_TRUE(waitForText(again.err, "interrupted: stopping"));
  ::kill(again.pid, SIGINT);
  const int quit = waitFor(again);
  EXPECT_TRUE(WIFSIGNALED(quit) && WTERMSIG(quit) == SIGINT) << readText(again.err);
  EXPECT_EQ(filesIn(results), before);
}

TEST(ToolInterruption, SigtermStopsTheSolveTheSameWay) {
  const fs::path dir = test::freshTestFolder("spacetime_interrupt", "run");
  const fs::path setup = writeLuxoSetup(dir, false), results = dir / "results";
  const Child child = startTool({setup.string(), "--results-dir", results.string()}, dir);
  ASSERT_TRUE(waitForText(child.err, "iter    5")) << readText(child.err);
  ::kill(child.pid, SIGTERM);
  const int status = waitFor(child);
  ASSERT_TRUE(WIFEXITED(status)) << readText(child.err);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(summaryIn(results)["status"], "Interrupted");
}

TEST(ToolInterruption, InAMeshRefinementRoundTheLastRoundThatFinishedIsKept) {
  const fs::path dir = test::freshTestFolder("spacetime_interrupt", "run");
  const fs::path setup = writeLuxoSetup(dir, true), results = dir / "results";
  const Child child = startTool({setup.string(), "--results-dir", results.string()}, dir);
  ASSERT_TRUE(waitForText(child.err, "iter    5", "mesh refinement round 0")) << readText(child.err);
  ::kill(child.pid, SIGINT);
  const int status = waitFor(child);
  ASSERT_TRUE(WIFEXITED(status)) << readText(child.err);
  EXPECT_EQ(WEXITSTATUS(status), 130) << readText(child.err);
  const nlohmann::json summary = summaryIn(results);
  EXPECT_EQ(summary["status"], "Interrupted");
  EXPECT_EQ(summary["mesh_refinement_status"], "interrupted");
  EXPECT_EQ(summary["interrupted"]["kept"], "the last solve that finished");
  const auto& rounds = summary["mesh_refinement"];
  ASSERT_EQ(rounds.size(), 2u);
  EXPECT_EQ(rounds[0]["status"], "Solve_Succeeded");
  EXPECT_EQ(rounds[1]["status"], "Interrupted");
  EXPECT_EQ(summary["interrupted"]["during"], "mesh refinement on " + std::to_string(int(rounds[1]["intervals"])) +
                                                  " intervals");
  EXPECT_EQ(summary["num_variables"].get<int>() > 0, true);
}

// The replay runs after the solve has finished: Ctrl-C then stops the replay at its next step and
// keeps the solve, written whole, without a verification.sto (the replay said nothing of the rest).
TEST(ToolInterruption, ASigintDuringTheReplayKeepsTheFinishedSolveWithoutAVerificationAndExits130) {
  const fs::path dir = test::freshTestFolder("spacetime_interrupt", "replay");
  const fs::path setup = dir / "luxo_jump.xml", results = dir / "results";
  // A fine output step makes the replay last seconds, long after the signal arrives.
  std::ofstream(setup) << test::editedSetup(
      "luxo_jump", {test::withoutMeshRefinement(),
                    {"<solver>", "<verifier><ForwardDynamicsVerifier name=\"slow\"><output_step>1e-5</output_step>"
                                 "</ForwardDynamicsVerifier></verifier>\n    <solver>"}});
  const Child child = startTool({setup.string(), "--results-dir", results.string()}, dir);
  ASSERT_TRUE(waitForText(child.err, "verification: the forward-dynamics replay")) << readText(child.err);
  const auto signalled = std::chrono::steady_clock::now();
  ::kill(child.pid, SIGINT);
  const int status = waitFor(child);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
  ASSERT_TRUE(WIFEXITED(status)) << readText(child.err);
  EXPECT_EQ(WEXITSTATUS(status), 130) << readText(child.err);
  EXPECT_LT(seconds, 10) << "the replay ran on after the signal";
  const nlohmann::json summary = summaryIn(results);
  EXPECT_EQ(summary["status"], "Interrupted");
  EXPECT_EQ(summary["interrupted"]["kept"], "the last solve that finished");
  const std::string during = summary["interrupted"]["during"];
  EXPECT_EQ(during.rfind("the verifier's replay (at t = ", 0), 0u) << during;
  EXPECT_GT(summary["iterations"].get<int>(), 0);
  EXPECT_TRUE(fs::exists(results / "solution.sto"));
  EXPECT_FALSE(fs::exists(results / "verification.sto"));
  EXPECT_NE(readText(child.err).find("interrupted during the verifier's replay"), std::string::npos)
      << readText(child.err);
}

}  // namespace
}  // namespace spacetime
