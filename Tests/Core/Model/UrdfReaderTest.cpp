// Specification of the URDF reader (Core/Model/UrdfReader.h): what a URDF becomes (bodies, joints,
// frames, coordinates, ranges, actuators, markers), that the URDF double pendulum has exactly the
// .osim one's dynamics, that joint axes in any direction move the links as URDF says, and that
// every unsupported feature is reported by name, file and line.
#include "Core/Model/UrdfReader.h"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "Core/Common/Error.h"
#include "Core/Model/Model.h"
#include "Core/Model/ModelDescription.h"
#include "Tests/Core/Model/ModelTestSupport.h"
#include "Tests/Support/TrajectoryTestHelpers.h"

namespace spacetime {
namespace {

using test::lineOf;
using test::randomVector;
using test::mixedDifference;
using test::shippedModel;
using test::writeTempFile;

const std::string kFeatures = std::string(SPACETIME_SOURCE_DIR) + "/Tests/Core/Model/data/urdf_features.urdf";

/// URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rpy(double r, double p, double y) {
  return (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

const std::string kInertial =
    "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>";

/// A robot document from its body text.
std::string robot(const std::string& body, const std::string& name = "r") {
  return "<?xml version=\"1.0\"?>\n<robot name=\"" + name + "\">\n" + body + "</robot>\n";
}

std::string link(const std::string& name, bool massive = true) {
  return "<link name=\"" + name + "\">" + (massive ? kInertial : "") + "</link>\n";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& extra = "") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\">\n<parent link=\"" + parent + "\"/>\n<child link=\"" +
         child + "\"/>\n" + extra + "</joint>\n";
}

const std::string kLimit = "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/>\n";

/// Loads `text` as a URDF and returns the InputError it must raise.
InputError loadError(const std::string& file, const std::string& text) {
  const std::string path = writeTempFile(file, text);
  try {
    Model::load(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    return e;
  }
  ADD_FAILURE() << file << " loaded without error";
  return InputError(path, 0, "", "");
}

TEST(UrdfReader, DoublePendulumUrdfHasExactlyTheOsimDynamics) {
  const auto osim = Model::load(shippedModel("double_pendulum.osim"));
  const auto urdf = Model::load(shippedModel("double_pendulum.urdf"));
  ASSERT_EQ(urdf->numCoordinates(), 2);
  EXPECT_EQ(urdf->coordinates()[0].name, "shoulder");
  EXPECT_EQ(urdf->coordinates()[1].name, "elbow");
  auto a = osim->createData();
  auto b = urdf->createData();
  std::mt19937 rng(11);
  double worstTau = 0, worstM = 0, worstQdd = 0, worstTip = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 2, M_PI), qd = randomVector(rng, 2, 5), qdd = randomVector(rng, 2, 20);
    Eigen::VectorXd tauA, tauB, qddA, qddB;
    Eigen::MatrixXd MA, MB;
    osim->inverseDynamics(*a, q, qd, qdd, {}, tauA);
    urdf->inverseDynamics(*b, q, qd, qdd, {}, tauB);
    osim->massMatrix(*a, q, MA);
    urdf->massMatrix(*b, q, MB);
    worstTau = std::max(worstTau, mixedDifference(tauB, tauA));
    worstM = std::max(worstM, mixedDifference(MB, MA));
    osim->forwardDynamics(*a, q, qd, tauA, {}, qddA);
    urdf->forwardDynamics(*b, q, qd, tauA, {}, qddB);
    worstQdd = std::max(worstQdd, mixedDifference(qddB, qddA));
    // The .osim swings in the x-y plane, the URDF in x-z (z up).
    const Eigen::Vector3d tipA = osim->markerPosition(*a, q, osim->markerIndex("tip"));
    const Eigen::Vector3d tipB = urdf->markerPosition(*b, q, urdf->markerIndex("tip"));
    worstTip = std::max(worstTip, (Eigen::Vector3d(tipA[0], 0, tipA[1]) - tipB).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worstTau, 1e-12);
  EXPECT_LT(worstM, 1e-12);
  EXPECT_LT(worstQdd, 1e-10);
  EXPECT_LT(worstTip, 1e-12);
  std::printf("double_pendulum.urdf vs .osim, 200 states: tau %.1e, M %.1e, forward dynamics %.1e, tip %.1e\n",
              worstTau, worstM, worstQdd, worstTip);
}

TEST(UrdfReader, DescribesBodiesJointsCoordinatesActuatorsAndMarkersInFileOrder) {
  const ModelDescription d = readUrdf(kFeatures);
  EXPECT_EQ(d.name, "urdf_features");
  EXPECT_EQ(d.file, kFeatures);
  EXPECT_EQ(d.gravity, Eigen::Vector3d(0, 0, -9.81));
  // The root link "base" is ground; the others are bodies in file order.
  std::vector<std::string> bodies;
  for (const auto& b : d.bodies) bodies.push_back(b.name);
  EXPECT_EQ(bodies, (std::vector<std::string>{"upper", "slider", "wheel", "weight", "plunger", "tool", "carriage", "bob"}));
  std::vector<std::string> joints;
  std::vector<JointType> types;
  for (const auto& j : d.joints) {
    joints.push_back(j.name);
    types.push_back(j.type);
  }
  EXPECT_EQ(joints, (std::vector<std::string>{"skew_slide", "shoulder", "spin", "weight_mount", "retract", "tool_mount",
                                              "cart", "pendulum"}));
  EXPECT_EQ(types, (std::vector<JointType>{JointType::Slider, JointType::Pin, JointType::Pin, JointType::Weld,
                                           JointType::Slider, JointType::Weld, JointType::Planar, JointType::Pin}));
  EXPECT_EQ(d.joints[1].parent.body, kGroundName);  // shoulder hangs on the root link
  EXPECT_EQ(d.joints[1].child.body, "upper");
  // Line numbers and element paths for errors.
  const std::string text = test::readText(kFeatures);
  EXPECT_EQ(d.joints[1].where.line, lineOf(text, "<joint name=\"shoulder\""));
  EXPECT_EQ(d.joints[1].where.elementPath, "robot[name=urdf_features]/joint[name=shoulder]");
  EXPECT_EQ(d.bodies[0].where.line, lineOf(text, "<link name=\"upper\""));

  const auto model = Model::build(d);
  const auto& c = model->coordinates();
  std::vector<std::string> names;
  for (const auto& x : c) names.push_back(x.name);
  EXPECT_EQ(names, (std::vector<std::string>{"skew_slide", "shoulder", "spin", "retract", "cart_rz", "cart_tx",
                                             "cart_ty", "pendulum"}));
  EXPECT_EQ(c[0].path, "/jointset/skew_slide/skew_slide");
  EXPECT_EQ(c[4].path, "/jointset/cart/cart_rz");
  EXPECT_FALSE(c[0].rotational);
  EXPECT_TRUE(c[1].rotational);
  EXPECT_TRUE(c[4].rotational);
  EXPECT_FALSE(c[5].rotational);
  EXPECT_FALSE(c[6].rotational);
  // Ranges: limits of revolute and prismatic joints; none for continuous and planar; one side only.
  EXPECT_EQ(c[0].rangeMin, -0.3);
  EXPECT_EQ(c[0].rangeMax, 0.4);
  EXPECT_EQ(c[1].rangeMin, -2);
  EXPECT_EQ(c[1].rangeMax, 2.5);
  EXPECT_TRUE(std::isinf(c[2].rangeMin) && std::isinf(c[2].rangeMax));
  EXPECT_EQ(c[3].rangeMin, -0.1);
  EXPECT_TRUE(std::isinf(c[3].rangeMax));
  for (int k = 4; k < 7; ++k) EXPECT_TRUE(std::isinf(c[k].rangeMin) && std::isinf(c[k].rangeMax)) << c[k].name;
  // Actuators: effort limit > 0; "pendulum" (effort 0) is passive.
  const std::vector<double> efforts = {50, 80, 5, 20, 30, 30, 30};
  for (int k = 0; k < 7; ++k) {
    SCOPED_TRACE(c[k].name);
    EXPECT_TRUE(c[k].actuated);
    EXPECT_EQ(c[k].actuator, c[k].name + "_actuator");
    EXPECT_EQ(c[k].optimalForce, 1);
    EXPECT_EQ(c[k].minControl, -efforts[k]);
    EXPECT_EQ(c[k].maxControl, efforts[k]);
  }
  EXPECT_FALSE(c[7].actuated);
  EXPECT_EQ(c[7].actuator, "");
  // One marker per link at its origin, the root's on ground.
  ASSERT_EQ(model->markers().size(), 9u);
  EXPECT_EQ(model->markers()[0].name, "base");
  EXPECT_EQ(model->markers()[0].body, kGroundName);
  EXPECT_EQ(model->markers()[1].name, "upper");
  EXPECT_EQ(model->markers()[1].body, "upper");
  EXPECT_EQ(model->markers()[1].location, Eigen::Vector3d::Zero());
  // Skipped with the info line.
  std::string skipped;
  for (const auto& s : d.skipped) skipped += s + "; ";
  for (const char* part : {"<material>", "<visual>", "<collision>", "root link 'base'", "velocity limits",
                           "passive): pendulum"})
    EXPECT_NE(skipped.find(part), std::string::npos) << part << " in " << skipped;
}

TEST(UrdfReader, InertialOriginAndRotationGiveTheMassCenterAndTheInertiaInTheLinkFrame) {
  const ModelDescription d = readUrdf(kFeatures);
  const BodyDescription& upper = d.bodies[0];
  EXPECT_EQ(upper.mass, 2.5);
  EXPECT_EQ(upper.massCenter, Eigen::Vector3d(0.02, 0.01, 0.15));
  Eigen::Matrix3d I;
  I << 0.04, 0.002, -0.001, 0.002, 0.05, 0.003, -0.001, 0.003, 0.02;
  const Eigen::Matrix3d R = rpy(0.3, -0.2, 0.5);
  const Eigen::Matrix3d expected = R * I * R.transpose();
  const auto& J = upper.inertia;  // Ixx Iyy Izz Ixy Ixz Iyz
  EXPECT_NEAR(J[0], expected(0, 0), 1e-15);
  EXPECT_NEAR(J[1], expected(1, 1), 1e-15);
  EXPECT_NEAR(J[2], expected(2, 2), 1e-15);
  EXPECT_NEAR(J[3], expected(0, 1), 1e-15);
  EXPECT_NEAR(J[4], expected(0, 2), 1e-15);
  EXPECT_NEAR(J[5], expected(1, 2), 1e-15);
  // A link without <inertial> is massless.
  EXPECT_EQ(d.bodies[5].name, "tool");
  EXPECT_EQ(d.bodies[5].mass, 0);
}

TEST(UrdfReader, JointAxesInAnyDirectionMoveTheChildAsUrdfSays) {
  // A revolute joint about a skew axis, a prismatic joint along another, each with an rpy origin;
  // the fixed "probe" links sit at known offsets.
  const Eigen::Vector3d revoluteAxis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const Eigen::Vector3d slideAxis = Eigen::Vector3d(-1, 2, 0.5).normalized();
  const std::string text = robot(
      link("base") + link("arm") + link("probe", false) + link("carriage") + link("probe2", false) +
      joint("hinge", "revolute", "base", "arm",
            "<origin xyz=\"0.1 0.2 0.3\" rpy=\"0.4 -0.3 0.2\"/>\n<axis xyz=\"0.3 -0.5 0.8\"/>\n" + kLimit) +
      joint("probe_mount", "fixed", "arm", "probe", "<origin xyz=\"0.5 -0.2 0.1\"/>\n") +
      joint("slide", "prismatic", "base", "carriage",
            "<origin xyz=\"-0.2 0 0.1\" rpy=\"0 0.5 1\"/>\n<axis xyz=\"-1 2 0.5\"/>\n" + kLimit) +
      joint("probe2_mount", "fixed", "carriage", "probe2", "<origin xyz=\"0.1 0.1 0\"/>\n"));
  const auto model = Model::load(writeTempFile("axes.urdf", text));
  auto data = model->createData();
  for (double angle : {-0.9, 0.0, 0.35, 1.0}) {
    Eigen::VectorXd q(2);
    q << angle, 0.7 * angle;
    const Eigen::Vector3d probe = model->markerPosition(*data, q, model->markerIndex("probe"));
    const Eigen::Vector3d expected = Eigen::Vector3d(0.1, 0.2, 0.3) +
                                     rpy(0.4, -0.3, 0.2) * Eigen::AngleAxisd(angle, revoluteAxis).toRotationMatrix() *
                                         Eigen::Vector3d(0.5, -0.2, 0.1);
    EXPECT_LT((probe - expected).norm(), 1e-14) << angle;
    const Eigen::Vector3d probe2 = model->markerPosition(*data, q, model->markerIndex("probe2"));
    const Eigen::Vector3d expected2 =
        Eigen::Vector3d(-0.2, 0, 0.1) + rpy(0, 0.5, 1) * (0.7 * angle * slideAxis + Eigen::Vector3d(0.1, 0.1, 0));
    EXPECT_LT((probe2 - expected2).norm(), 1e-14) << angle;
  }
}

TEST(UrdfReader, PlanarJointsMoveInThePlaneNormalToTheirAxis) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0, 1, 1).normalized();
  const std::string text =
      robot(link("base") + link("puck") + link("probe", false) +
            joint("slide", "planar", "base", "puck", "<origin xyz=\"1 0 0\"/>\n<axis xyz=\"0 1 1\"/>\n") +
            joint("probe_mount", "fixed", "puck", "probe", "<origin xyz=\"0.3 0.1 -0.2\"/>\n"));
  const auto model = Model::load(writeTempFile("planar.urdf", text));
  ASSERT_EQ(model->numCoordinates(), 3);
  EXPECT_EQ(model->coordinates()[0].name, "slide_rz");
  EXPECT_FALSE(model->coordinates()[0].actuated);  // no <limit effort>: passive
  auto data = model->createData();
  const int probe = model->markerIndex("probe");
  const Eigen::Vector3d origin(1, 0, 0), offset(0.3, 0.1, -0.2);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 3, 2);
    const Eigen::Vector3d p = model->markerPosition(*data, q, probe);
    // Rotation about the axis by q[0], then a translation in the plane (no component along the axis).
    const Eigen::Vector3d rotated = Eigen::AngleAxisd(q[0], axis) * offset;
    const Eigen::Vector3d translation = p - origin - rotated;
    EXPECT_NEAR(translation.dot(axis), 0, 1e-14);
    EXPECT_NEAR(translation.norm(), std::hypot(q[1], q[2]), 1e-14);
  }
}

TEST(UrdfReader, FloatingJointsHaveOpenSimsFreeJointCoordinatesInTheJointFrame) {
  // The root link "world" is ground; the base floats in the frame J of the joint's <origin>.
  const std::string text =
      robot("<link name=\"world\"/>\n" + link("base") + link("arm") +
            joint("root", "floating", "world", "base",
                  "<origin xyz=\"0.1 0.2 0.3\" rpy=\"0.3 -0.2 0.5\"/>\n<axis xyz=\"0 0 0\"/>\n") +
            joint("elbow", "revolute", "base", "arm", "<origin xyz=\"0.4 0 0\"/>\n" + kLimit));
  const ModelDescription d = readUrdf(writeTempFile("floating.urdf", text));
  ASSERT_EQ(d.joints.size(), 2u);
  EXPECT_EQ(d.joints[0].type, JointType::Free);
  EXPECT_EQ(d.joints[0].parent.body, kGroundName);
  std::vector<std::string> names;
  for (const auto& c : d.joints[0].coordinates) {
    names.push_back(c.name);
    EXPECT_EQ(c.rangeMin, -INFINITY) << c.name;
    EXPECT_EQ(c.rangeMax, INFINITY) << c.name;
    EXPECT_FALSE(c.actuated) << c.name;  // no <limit effort>: a passive floating base
    EXPECT_EQ(c.rotational, names.size() <= 3) << c.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"root_rx", "root_ry", "root_rz", "root_tx", "root_ty", "root_tz"}));
  const auto model = Model::build(d);
  auto data = model->createData();
  const Eigen::Matrix3d R_J = rpy(0.3, -0.2, 0.5);
  std::mt19937 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 7, 1.5);
    Eigen::Vector3d p;
    Eigen::Matrix3d R;
    model->bodyPose(*data, q, 0, p, R);
    // Body-fixed X-Y-Z angles, then the translation along J's axes.
    const Eigen::Matrix3d expectedR = R_J * (Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitX()) *
                                             Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitY()) *
                                             Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitZ()))
                                                .toRotationMatrix();
    EXPECT_LT((R - expectedR).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((p - (Eigen::Vector3d(0.1, 0.2, 0.3) + R_J * q.segment<3>(3))).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(UrdfReader, FloatingJointsHaveNoPositionLimits) {
  const std::string text = robot("<link name=\"world\"/>\n" + link("base") +
                                 joint("root", "floating", "world", "base", kLimit));
  const InputError e = loadError("floating_limits.urdf", text);
  EXPECT_EQ(e.line(), lineOf(text, "<limit"));
  EXPECT_NE(e.message().find("floating joint 'root': position limits are not defined for floating joints"),
            std::string::npos)
      << e.what();
}

TEST(UrdfReader, DefaultValuesAreZeroClampedIntoTheRange) {
  const auto model = Model::load(shippedModel("panda_arm.urdf"));
  const auto& c = model->coordinates();
  EXPECT_EQ(c[0].defaultValue, 0);
  EXPECT_EQ(c[3].name, "panda_joint4");
  EXPECT_EQ(c[3].rangeMax, -0.0698);
  EXPECT_EQ(c[3].defaultValue, -0.0698);
}

TEST(UrdfReader, ModelLoadChoosesTheReaderByExtension) {
  const std::string text = robot(link("base") + link("arm") + joint("hinge", "continuous", "base", "arm"));
  EXPECT_EQ(Model::load(writeTempFile("upper_case.URDF", text))->numCoordinates(), 1);
  try {
    Model::load(writeTempFile("robot.xml", text));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("unsupported model file kind '.xml' (supported: .osim, .urdf)"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Model::load("/nonexistent/robot.urdf"), Error);
}

TEST(UrdfReader, EveryUnsupportedFeatureIsNamedWithItsLineInOneError) {
  const std::string body =
      link("base") + link("a") + link("b") + link("c") + link("d") +
      joint("j1", "revolute", "base", "a",
            kLimit + "<dynamics damping=\"0.5\" friction=\"0\"/>\n<safety_controller soft_lower_limit=\"-1\" "
                     "soft_upper_limit=\"1\" k_position=\"10\" k_velocity=\"1\"/>\n") +
      joint("j2", "revolute", "a", "b", kLimit + "<mimic joint=\"j1\" multiplier=\"1\"/>\n<calibration rising=\"0\"/>\n") +
      joint("j3", "continuous", "b", "c", "<mimic joint=\"j1\"/>\n") + joint("j4", "fixed", "c", "d", "<dynamics damping=\"0\"/>\n") +
      "<transmission name=\"t1\"><type>transmission_interface/SimpleTransmission</type></transmission>\n"
      "<gazebo reference=\"a\"><mu1>0.2</mu1></gazebo>\n";
  const std::string text = robot(body);
  const InputError e = loadError("unsupported.urdf", text);
  // At the first one (the <dynamics> of j1), naming all of them with their lines.
  EXPECT_EQ(e.line(), lineOf(text, "<dynamics damping=\"0.5\""));
  const std::string m = e.message();
  for (const auto& [what, needle] : std::vector<std::pair<std::string, std::string>>{
           {"<dynamics> with damping or friction in joint 'j1'", "<dynamics damping=\"0.5\""},
           {"<safety_controller> in joint 'j1'", "<safety_controller"},
           {"<mimic> in joint 'j2'", "<mimic"},
           {"<calibration> in joint 'j2'", "<calibration"},
           {"<mimic> in joint 'j3'", "<mimic joint=\"j1\"/>"},
           {"<transmission> 't1'", "<transmission"},
           {"<gazebo>", "<gazebo"}})
    EXPECT_NE(m.find(what + " (line " + std::to_string(lineOf(text, needle)) + ")"), std::string::npos)
        << what << "\n" << m;
  EXPECT_NE(m.find("[7 in all]"), std::string::npos) << m;
  // A <dynamics> with zero damping and friction is fine (j4): not listed.
  EXPECT_EQ(m.find("joint 'j4'"), std::string::npos) << m;
}

TEST(UrdfReader, UnknownElementsAndAttributesAreReportedWithADidYouMean) {
  {
    const std::string text = robot("<link name=\"base\"/>\n<link name=\"a\"><intertial><mass value=\"1\"/></intertial></link>\n" +
                                   joint("j", "continuous", "base", "a"));
    const InputError e = loadError("typo_element.urdf", text);
    EXPECT_EQ(e.line(), lineOf(text, "<intertial>"));
    EXPECT_NE(e.message().find("<intertial> in link 'a' (did you mean 'inertial'?)"), std::string::npos) << e.what();
  }
  {
    const std::string text = robot(link("base") + link("a") +
                                   joint("j", "continuous", "base", "a", "<origin xzy=\"1 0 0\"/>\n"));
    const InputError e = loadError("typo_attribute.urdf", text);
    EXPECT_EQ(e.line(), lineOf(text, "<origin xzy"));
    EXPECT_NE(e.message().find("'xzy' on <origin> in joint 'j' (did you mean 'xyz'?)"), std::string::npos) << e.what();
  }
  {
    const std::string text = robot(link("base") + link("a") + joint("j", "revolut", "base", "a"));
    const InputError e = loadError("typo_type.urdf", text);
    EXPECT_NE(e.message().find("unknown joint type 'revolut'"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("did you mean 'revolute'"), std::string::npos) << e.what();
  }
}

TEST(UrdfReader, StructuralAndNumericErrorsNameFileAndLine) {
  struct Case {
    std::string name, text, needle, message;
    int lineAfterNeedle = 0;  ///< the error is this many lines after the needle's
  };
  const std::string two = link("base") + link("a");
  const std::vector<Case> cases = {
      {"malformed", "<robot name=\"r\">\n<link name=\"a\">\n</robot>\n", "<link", "malformed XML"},
      {"not_robot", "<?xml version=\"1.0\"?>\n<model name=\"r\"/>\n", "<model", "root element <robot>"},
      {"no_name", "<?xml version=\"1.0\"?>\n<robot>\n<link name=\"a\"/>\n</robot>\n", "<robot>", "needs a name"},
      {"unknown_link", robot(two + joint("j", "continuous", "base", "arm")), "<child link=\"arm\"",
       "names link 'arm', which does not exist"},
      {"two_roots", robot(two + link("b") + joint("j", "continuous", "base", "a")), "<link name=\"b\"",
       "one root link; links base, b are no joint's child"},
      {"two_parents", robot(two + link("b") + joint("j", "continuous", "base", "a") + joint("k", "continuous", "b", "a")),
       "<parent link=\"b\"/>\n<child", "is the child of both joint 'j' and joint 'k'", 1},
      {"zero_axis", robot(two + joint("j", "revolute", "base", "a", "<axis xyz=\"0 0 0\"/>\n" + kLimit)), "<axis",
       "the axis of revolute joint 'j' is zero"},
      {"no_limit", robot(two + joint("j", "revolute", "base", "a")), "<joint name=\"j\"", "has no <limit>"},
      {"reversed_limit",
       robot(two + joint("j", "prismatic", "base", "a", "<limit lower=\"1\" upper=\"0\" effort=\"1\" velocity=\"1\"/>\n")),
       "<limit", "lower limit is larger than upper limit"},
      {"negative_effort",
       robot(two + joint("j", "continuous", "base", "a", "<limit effort=\"-1\" velocity=\"1\"/>\n")), "<limit",
       "effort limit of joint 'j' is negative"},
      {"bad_number", robot(two + joint("j", "continuous", "base", "a", "<origin xyz=\"1.0.0 0 0\"/>\n")), "<origin",
       "'1.0.0' is not a finite number"},
      {"duplicate_link", robot(two + link("a") + joint("j", "continuous", "base", "a")), "</link>\n<joint",
       "duplicate link name 'a'"},
      {"ground_link", robot(link("base") + link("ground") + joint("j", "continuous", "base", "ground")),
       "<link name=\"ground\"", "cannot be named 'ground'"},
      {"massless_with_inertia",
       robot(link("base") +
             "<link name=\"a\"><inertial><mass value=\"0\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" "
             "izz=\"1\"/></inertial></link>\n" +
             joint("j", "continuous", "base", "a")),
       "<link name=\"a\"", "mass is zero but the inertia is not"},
      {"no_mass", robot(link("base") + "<link name=\"a\"><inertial><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" "
                                       "iyz=\"0\" izz=\"1\"/></inertial></link>\n" + joint("j", "continuous", "base", "a")),
       "<inertial><inertia", "has no <mass>"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const InputError e = loadError(c.name + ".urdf", c.text);
    EXPECT_EQ(e.line(), lineOf(c.text, c.needle) + c.lineAfterNeedle) << e.what();
    EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
  }
}

TEST(UrdfReader, FixedJointsMayCarryAZeroAxisAndZeroDynamics) {
  const std::string text = robot(link("base") + link("a") + link("b") +
                                 joint("j", "continuous", "base", "a", "<limit effort=\"2\" velocity=\"1\"/>\n") +
                                 joint("glue", "fixed", "a", "b", "<axis xyz=\"0 0 0\"/>\n<dynamics damping=\"0\" friction=\"0\"/>\n"));
  const auto model = Model::load(writeTempFile("fixed_zero_axis.urdf", text));
  EXPECT_EQ(model->numCoordinates(), 1);
}

}  // namespace
}  // namespace spacetime
