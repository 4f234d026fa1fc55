// Specification of the .osim writer and `convert` (Core/Model/OsimWriter.h): every model spacetime
// reads (URDF and .osim) written as .osim reads back with the same coordinates, actuators,
// markers and dynamics; the file is written atomically; names OpenSim cannot take are renamed
// and reported; what OpenSim's tree builder refuses is warned about. (That OpenSim 4.6 itself
// loads the files with the same dynamics is Tests/CrossCheck/check_urdf_with_pinocchio.py's.)
#include "Core/Model/OsimWriter.h"

#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "Core/Common/Error.h"
#include "Core/Model/Model.h"
#include "Core/Model/ModelDescription.h"
#include "Core/Model/OsimReader.h"
#include "Tests/Core/Model/ModelTestSupport.h"
#include "Tests/Support/TrajectoryTestHelpers.h"

namespace spacetime {
namespace {

namespace fs = std::filesystem;
using test::randomVector;
using test::mixedDifference;

fs::path writtenModelsFolder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir =
      fs::temp_directory_path() / ("spacetime_osimwriter_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> everyModel() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(std::string(SPACETIME_SOURCE_DIR) + "/Models"))
    if (e.path().extension() == ".osim" || e.path().extension() == ".urdf") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const char* f : {"conventions.osim", "free_and_ball.osim", "solo12_floating.urdf", "urdf_features.urdf"})
    files.push_back(std::string(SPACETIME_SOURCE_DIR) + "/Tests/Core/Model/data/" + f);
  return files;
}

TEST(OsimWriter, EveryModelConvertedToOsimReadsBackWithTheSameModelAndDynamics) {
  const fs::path folder = writtenModelsFolder();
  std::mt19937 rng(3);
  for (const auto& file : everyModel()) {
    SCOPED_TRACE(file);
    const fs::path out = folder / (fs::path(file).stem().string() + ".osim");
    const ConversionReport report = convertToOsim(file, out.string());
    EXPECT_EQ(report.statesCompared, 20);
    EXPECT_LT(report.worstRelativeDifference, 1e-12);
    const auto original = Model::load(file);
    const auto converted = Model::build(readOsim(out.string()));
    EXPECT_EQ(converted->name(), original->name());
    EXPECT_EQ(converted->bodyNames(), original->bodyNames());
    EXPECT_EQ(converted->gravity(), original->gravity());
    const int n = original->numCoordinates();
    ASSERT_EQ(converted->numCoordinates(), n);
    EXPECT_EQ(report.numCoordinates, n);
    for (int k = 0; k < n; ++k) {
      const auto &a = original->coordinates()[k], &b = converted->coordinates()[k];
      SCOPED_TRACE(a.name);
      EXPECT_EQ(b.name, a.name);
      EXPECT_EQ(b.path, a.path);
      EXPECT_EQ(b.rotational, a.rotational);
      EXPECT_EQ(b.defaultValue, a.defaultValue);
      EXPECT_EQ(b.rangeMin, a.rangeMin);
      EXPECT_EQ(b.rangeMax, a.rangeMax);
      EXPECT_EQ(b.actuated, a.actuated);
      EXPECT_EQ(b.actuator, a.actuator);
      EXPECT_EQ(b.optimalForce, a.optimalForce);
      EXPECT_EQ(b.minControl, a.minControl);
      EXPECT_EQ(b.maxControl, a.maxControl);
    }
    ASSERT_EQ(converted->markers().size(), original->markers().size());
    for (size_t k = 0; k < original->markers().size(); ++k) {
      EXPECT_EQ(converted->markers()[k].name, original->markers()[k].name);
      EXPECT_EQ(converted->markers()[k].body, original->markers()[k].body);
    }
    auto a = original->createData();
    auto b = converted->createData();
    double worst = 0;
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::VectorXd q = randomVector(rng, n, M_PI), qd = randomVector(rng, n, 3), qdd = randomVector(rng, n, 10);
      Eigen::VectorXd tauA, tauB;
      Eigen::MatrixXd MA, MB;
      original->inverseDynamics(*a, q, qd, qdd, {}, tauA);
      converted->inverseDynamics(*b, q, qd, qdd, {}, tauB);
      original->massMatrix(*a, q, MA);
      converted->massMatrix(*b, q, MB);
      worst = std::max({worst, mixedDifference(tauB, tauA), mixedDifference(MB, MA)});
      for (size_t k = 0; k < original->markers().size(); ++k)
        worst = std::max(worst, (converted->markerPosition(*b, q, static_cast<int>(k)) -
                                 original->markerPosition(*a, q, static_cast<int>(k)))
                                    .cwiseAbs()
                                    .maxCoeff());
    }
    EXPECT_LT(worst, 1e-12);
    std::printf("  %-22s -> .osim: %d coordinates, 50 states, worst relative difference %.1e\n",
                fs::path(file).filename().c_str(), n, worst);
  }
  fs::remove_all(folder);
}

TEST(OsimWriter, WritesOpenSim4ElementsWithRoundTripNumbers) {
  const std::string text = osimText(readModelDescription(test::shippedModel("double_pendulum.urdf")), "a -- comment");
  for (const char* part :
       {"<OpenSimDocument Version=\"40000\">", "<Model name=\"double_pendulum\">", "<gravity>0 0 -9.81</gravity>",
        "<Ground name=\"ground\" />", "<PinJoint name=\"shoulder\">", "<WeldJoint name=\"tip_joint\">",
        "<Coordinate name=\"shoulder\">", "<range>-6.283185307179586 6.283185307179586</range>",
        "<clamped>false</clamped>", "<CoordinateActuator name=\"shoulder_actuator\">", "<min_control>-200</min_control>",
        "<socket_parent>/ground</socket_parent>", "<Marker name=\"tip\">", "<!-- a - - comment -->"})
    EXPECT_NE(text.find(part), std::string::npos) << part;
}

TEST(OsimWriter, FloatingAndBallJointsBecomeFreeAndBallJoints) {
  const std::string urdf = osimText(readModelDescription(std::string(SPACETIME_SOURCE_DIR) +
                                                         "/Tests/Core/Model/data/solo12_floating.urdf"));
  for (const char* part : {"<FreeJoint name=\"root_joint\">", "<Coordinate name=\"root_joint_rx\">",
                           "<Coordinate name=\"root_joint_tz\">"})
    EXPECT_NE(urdf.find(part), std::string::npos) << part;
  const std::string osim = osimText(readOsim(std::string(SPACETIME_SOURCE_DIR) + "/Tests/Core/Model/data/free_and_ball.osim"));
  for (const char* part : {"<FreeJoint name=\"base_joint\">", "<BallJoint name=\"shoulder\">"})
    EXPECT_NE(osim.find(part), std::string::npos) << part;
}

TEST(OsimWriter, ConvertWritesAtomicallyAndLeavesNothingBehindOnError) {
  const fs::path folder = writtenModelsFolder();
  const fs::path out = folder / "model.osim";
  std::ofstream(out) << "old contents";
  // A URDF spacetime rejects: OUT is untouched, no temporary file is left.
  const std::string bad = test::writeTempFile(
      "mimic.urdf", "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"continuous\">"
                    "<parent link=\"a\"/><child link=\"b\"/><mimic joint=\"j\"/></joint></robot>");
  EXPECT_THROW(convertToOsim(bad, out.string()), InputError);
  EXPECT_EQ(test::readText(out.string()), "old contents");
  // OUT must be an .osim; a missing folder is an Error.
  EXPECT_THROW(convertToOsim(test::shippedModel("double_pendulum.urdf"), (folder / "model.txt").string()), Error);
  EXPECT_THROW(convertToOsim(test::shippedModel("double_pendulum.urdf"), (folder / "no" / "model.osim").string()), Error);
  // A good one replaces OUT.
  convertToOsim(test::shippedModel("double_pendulum.urdf"), out.string());
  EXPECT_NE(test::readText(out.string()).find("<OpenSimDocument"), std::string::npos);
  int files = 0;
  for (const auto& e : fs::directory_iterator(folder)) files += e.is_regular_file();
  EXPECT_EQ(files, 1) << "temporary files left in " << folder;
  fs::remove_all(folder);
}

TEST(OsimWriter, NamesOpenSimCannotTakeAreRenamedAndReported) {
  const fs::path folder = writtenModelsFolder();
  const std::string urdf = test::writeTempFile(
      "names.urdf",
      "<robot name=\"r\"><link name=\"base\"/>"
      "<link name=\"arm/upper\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" "
      "iyz=\"0\" izz=\"0.1\"/></inertial></link>"
      "<link name=\"arm_upper\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" "
      "iyz=\"0\" izz=\"0.1\"/></inertial></link>"
      "<joint name=\"hip joint\" type=\"continuous\"><parent link=\"base\"/><child link=\"arm/upper\"/>"
      "<limit effort=\"3\" velocity=\"1\"/></joint>"
      "<joint name=\"knee\" type=\"continuous\"><parent link=\"arm/upper\"/><child link=\"arm_upper\"/></joint>"
      "</robot>");
  const auto report = convertToOsim(urdf, (folder / "names.osim").string());
  ASSERT_FALSE(report.warnings.empty());
  const std::string& w = report.warnings[0];
  EXPECT_NE(w.find("body 'arm/upper' -> 'arm_upper'"), std::string::npos) << w;
  EXPECT_NE(w.find("joint 'hip joint' -> 'hip_joint'"), std::string::npos) << w;
  EXPECT_NE(w.find("body 'arm_upper' -> 'arm_upper_2'"), std::string::npos) << w;  // now taken
  EXPECT_NE(w.find("marker 'arm/upper' -> 'arm_upper'"), std::string::npos) << w;
  const auto converted = Model::build(readOsim((folder / "names.osim").string()));
  EXPECT_EQ(converted->coordinates()[0].name, "hip_joint");
  EXPECT_EQ(converted->coordinates()[0].actuator, "hip_joint_actuator");
  EXPECT_EQ(converted->bodyNames(), (std::vector<std::string>{"arm_upper", "arm_upper_2"}));
  fs::remove_all(folder);
}

TEST(OsimWriter, WarnsAboutMasslessBodiesOpenSimsTreeBuilderRefuses) {
  // base -> a (massless) -> b (massless) -> c: OpenSim 4.6 refuses it ("terminal massless body
  // /bodyset/a"); a massless link on a weld, or followed by a massive one, is fine.
  const std::string inertial =
      "<inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial>";
  auto revolute = [](const std::string& name, const std::string& parent, const std::string& child) {
    return "<joint name=\"" + name + "\" type=\"continuous\"><parent link=\"" + parent + "\"/><child link=\"" + child +
           "\"/></joint>";
  };
  const std::string urdf = test::writeTempFile(
      "massless_chain.urdf", "<robot name=\"r\"><link name=\"base\"/><link name=\"a\"/><link name=\"b\"/><link name=\"c\">" +
                                 inertial + "</link><link name=\"tool\"/>" + revolute("j1", "base", "a") +
                                 revolute("j2", "a", "b") + revolute("j3", "b", "c") +
                                 "<joint name=\"mount\" type=\"fixed\"><parent link=\"c\"/><child link=\"tool\"/></joint></robot>");
  const auto warnings = openSimWarnings(readModelDescription(urdf));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("body 'a' is massless, moved by joint 'j1'"), std::string::npos) << warnings[0];
  EXPECT_TRUE(openSimWarnings(readModelDescription(test::shippedModel("panda_arm.urdf"))).empty());
}

}  // namespace
}  // namespace spacetime
