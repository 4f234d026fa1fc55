#pragma once
/// @file What the tests that run `spacetime-tool` as a process share: fresh folders, reading the
/// files it wrote, and one run with its exit code and output.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace spacetime::test {

/// The build's spacetime-tool, and the source tree.
inline const std::string kTool = SPACETIME_TOOL_PATH;
inline const std::string kSource = SPACETIME_SOURCE_DIR;

/// A file's whole text ("" when it cannot be read).
inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `s` in single quotes, for a shell command line.
inline std::string quoted(const std::string& s) { return "'" + s + "'"; }

/// The lines of `text`, without their line ends.
inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

/// A fresh, empty folder `what` of the running test, named after `prefix`, the test and the process
/// (tests may run in parallel processes).
inline std::filesystem::path freshTestFolder(const std::string& prefix, const std::string& what) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    (prefix + "_" + std::string(info->name()) + "_" + std::to_string(::getpid())) /
                                    what;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// One run of the tool.
struct ToolRun {
  int exitCode = -1;  ///< -1: killed by a signal
  std::string out, err;
  /// The lines of stderr that are not log lines ("[info] ...", "[warning] ...").
  std::vector<std::string> errorLines() const {
    std::vector<std::string> out;
    for (const auto& line : lines(err))
      if (line.rfind("[", 0) != 0) out.push_back(line);
    return out;
  }
};

/// Every file in `dir` with its contents (to see that a folder is as it was).
inline std::map<std::string, std::string> filesIn(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files[e.path().filename().string()] = readText(e.path());
  return files;
}

/// A shipped setup's text (Setups/<name>.xml), its model path made absolute, with each pair's
/// first text replaced by its second (a test fails for one that is not there).
inline std::string editedSetup(const std::string& name, const std::vector<std::pair<std::string, std::string>>& edits) {
  const std::string source = SPACETIME_SOURCE_DIR;
  std::string s = readText(source + "/Setups/" + name + ".xml");
  auto replace = [&s](const std::string& a, const std::string& b) {
    const auto at = s.find(a);
    EXPECT_NE(at, std::string::npos) << a;
    if (at != std::string::npos) s.replace(at, a.size(), b);
  };
  replace("../Models/", source + "/Models/");
  for (const auto& [from, to] : edits) replace(from, to);
  return s;
}

/// The edit (for editedSetup) that takes the Luxo setups' mesh refinement out: their given mesh alone.
inline std::pair<std::string, std::string> withoutMeshRefinement() {
  return {"    <mesh_refinement>\n"
          "        <!-- Its default tolerances: the law's residual between the points at most 0.1% of the weight, the kinematic defect 1%. -->\n"
          "        <MeshRefinement name=\"error_control\"/>\n"
          "    </mesh_refinement>\n",
          ""};
}

/// Runs the tool at `tool` with `args` (already quoted as needed), capturing stdout and stderr in
/// a fresh folder of the running test.
inline ToolRun runTool(const std::string& tool, const std::string& args) {
  static int count = 0;
  const std::filesystem::path dir = freshTestFolder("spacetime_toolrun", "capture" + std::to_string(count++));
  const std::string command =
      quoted(tool) + " " + args + " >" + quoted((dir / "out").string()) + " 2>" + quoted((dir / "err").string());
  const int status = std::system(command.c_str());
  ToolRun run;
  if (status != -1 && WIFEXITED(status)) run.exitCode = WEXITSTATUS(status);
  run.out = readText(dir / "out");
  run.err = readText(dir / "err");
  return run;
}

/// Runs the build's tool with `args`.
inline ToolRun runTool(const std::string& args) { return runTool(kTool, args); }

}  // namespace spacetime::test
