// Specification of `spacetime-tool convert IN OUT.osim`, run as a separate process as a user runs
// it: a URDF becomes an .osim (exit 0, one line saying what was written and checked); bad input
// is one located error line (exit 2) and writes nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "Core/Model/Model.h"
#include "Tests/Support/TrajectoryTestHelpers.h"

namespace spacetime {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exitCode = -1;
  std::string out, err;
};

fs::path conversionFolder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir =
      fs::temp_directory_path() / ("spacetime_convertcli_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

CliRun convert(const fs::path& folder, const std::string& in, const std::string& out) {
  const std::string command = "'" + std::string(SPACETIME_TOOL_PATH) + "' convert '" + in + "' '" + out + "' >'" +
                              (folder / "stdout").string() + "' 2>'" + (folder / "stderr").string() + "'";
  const int status = std::system(command.c_str());
  CliRun r;
  if (status != -1 && WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  r.out = test::readText((folder / "stdout").string());
  r.err = test::readText((folder / "stderr").string());
  return r;
}

TEST(ConvertCli, WritesTheOsimAndSaysWhatItChecked) {
  const fs::path folder = conversionFolder();
  const std::string out = (folder / "panda.osim").string();
  const CliRun r = convert(folder, std::string(SPACETIME_SOURCE_DIR) + "/Models/panda_arm.urdf", out);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + out + ": model 'panda_arm', 10 bodies, 10 joints, 7 coordinates, 7 actuators, "
                       "11 markers; read back with the same dynamics at 20 random states"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.err.find("skipped the inertial of root link 'panda_link0'"), std::string::npos) << r.err;
  EXPECT_EQ(Model::load(out)->numCoordinates(), 7);
  fs::remove_all(folder);
}

TEST(ConvertCli, BadInputIsOneLocatedErrorAndWritesNothing) {
  const fs::path folder = conversionFolder();
  const fs::path urdf = folder / "gripper.urdf";
  std::ofstream(urdf) << "<robot name=\"g\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n"
                         "<joint name=\"finger\" type=\"prismatic\">\n<parent link=\"a\"/>\n<child link=\"b\"/>\n"
                         "<limit lower=\"0\" upper=\"0.04\" effort=\"20\" velocity=\"0.2\"/>\n"
                         "<mimic joint=\"other\"/>\n</joint>\n</robot>\n";
  const std::string out = (folder / "gripper.osim").string();
  const CliRun r = convert(folder, urdf.string(), out);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find(urdf.string() + ":8: error: unsupported URDF features"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("<mimic> in joint 'finger' (line 8)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  const CliRun notOsim = convert(folder, std::string(SPACETIME_SOURCE_DIR) + "/Models/double_pendulum.urdf",
                              (folder / "x.xml").string());
  EXPECT_EQ(notOsim.exitCode, 2);
  EXPECT_NE(notOsim.err.find("must end in .osim"), std::string::npos) << notOsim.err;
  fs::remove_all(folder);
}

}  // namespace
}  // namespace spacetime
