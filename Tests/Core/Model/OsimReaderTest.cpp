// Specification of the .osim reader: what it reads, what it skips (with one note), and what it
// rejects, always naming the file, the line and the element.
#include "Core/Model/OsimReader.h"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"
#include "Core/Model/Model.h"
#include "Tests/Core/Model/ModelTestSupport.h"

namespace spacetime {
namespace {

using namespace test;

/// A valid one-pendulum model to derive malformed variants from.
std::string validBodies() { return osimBody("link1"); }
std::string validJoints() {
  return osimJoint("PinJoint", "shoulder", "/ground", "/bodyset/link1",
                   osimCoordinate("q1", "<default_value>0.5</default_value>\n<range>-1 2</range>\n"),
                   "0 0 0", "-1 0 0");
}
std::string validForces() {
  return "<CoordinateActuator name=\"tau1\">\n<coordinate>q1</coordinate>\n"
         "<optimal_force>50</optimal_force>\n<min_control>-2</min_control>\n"
         "<max_control>3</max_control>\n</CoordinateActuator>\n";
}
std::string validMarkers() {
  return "<Marker name=\"tip\">\n<socket_parent_frame>/bodyset/link1</socket_parent_frame>\n"
         "<location>0 0 0</location>\n</Marker>\n";
}

/// Loads `text` from a temporary file and expects an InputError located at the line of
/// `lineNeedle` whose message contains `messagePart`.
void expectInputError(const std::string& fileName, const std::string& text,
                      const std::string& lineNeedle, const std::string& messagePart) {
  const std::string path = writeTempFile(fileName, text);
  const int line = lineOf(text, lineNeedle);
  ASSERT_GT(line, 0) << "test bug: '" << lineNeedle << "' is not in the text";
  try {
    Model::load(path);
    FAIL() << "expected an InputError for " << fileName;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), line) << what;
    EXPECT_NE(what.find(path + ":" + std::to_string(line) + ":"), std::string::npos) << what;
    EXPECT_NE(what.find(messagePart), std::string::npos) << what;
  }
}

TEST(OsimReader, ReadsCoordinatesActuatorsMarkersAndGravity) {
  const std::string path =
      writeTempFile("valid.osim", osimDocument(validBodies(), validJoints(), validForces(), validMarkers(), "0 0 -3"));
  const ModelDescription d = readOsim(path);
  EXPECT_EQ(d.name, "test_model");
  EXPECT_EQ(d.file, path);
  EXPECT_EQ(d.gravity, Eigen::Vector3d(0, 0, -3));
  ASSERT_EQ(d.bodies.size(), 1u);
  EXPECT_EQ(d.bodies[0].name, "link1");
  EXPECT_EQ(d.bodies[0].mass, 1);
  ASSERT_EQ(d.joints.size(), 1u);
  const JointDescription& j = d.joints[0];
  EXPECT_EQ(j.type, JointType::Pin);
  EXPECT_EQ(j.parent.body, "ground");
  EXPECT_EQ(j.child.body, "link1");
  EXPECT_EQ(j.child.translation, Eigen::Vector3d(-1, 0, 0));
  ASSERT_EQ(j.coordinates.size(), 1u);
  const CoordinateInfo& c = j.coordinates[0];
  EXPECT_EQ(c.name, "q1");
  EXPECT_EQ(c.joint, "shoulder");
  EXPECT_EQ(c.path, "/jointset/shoulder/q1");
  EXPECT_EQ(c.defaultValue, 0.5);
  EXPECT_EQ(c.rangeMin, -1);
  EXPECT_EQ(c.rangeMax, 2);
  EXPECT_TRUE(c.rotational);
  EXPECT_TRUE(c.actuated);
  EXPECT_EQ(c.actuator, "tau1");
  EXPECT_EQ(c.optimalForce, 50);
  EXPECT_EQ(c.minControl, -2);
  EXPECT_EQ(c.maxControl, 3);
  ASSERT_EQ(d.markers.size(), 1u);
  EXPECT_EQ(d.markers[0].info.name, "tip");
  EXPECT_EQ(d.markers[0].info.body, "link1");
  EXPECT_TRUE(d.skipped.empty());
}

TEST(OsimReader, AbsentOptionalValuesTakeDefaults) {
  const std::string joints =
      osimJoint("SliderJoint", "slide", "/ground", "/bodyset/link1", osimCoordinate("x"));
  const std::string forces = "<CoordinateActuator name=\"push\">\n<coordinate>x</coordinate>\n</CoordinateActuator>\n";
  const std::string text =
      "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40600\">\n<Model name=\"m\">\n"
      "<BodySet><objects>" + osimBody("link1") + "</objects></BodySet>\n"
      "<JointSet><objects>" + joints + "</objects></JointSet>\n"
      "<ForceSet><objects>" + forces + "</objects></ForceSet>\n</Model>\n</OpenSimDocument>\n";
  const ModelDescription d = readOsim(writeTempFile("defaults.osim", text));
  // OpenSim's default gravity when the file gives none.
  EXPECT_EQ(d.gravity, Eigen::Vector3d(0, -9.80665, 0));
  const CoordinateInfo& c = d.joints[0].coordinates[0];
  EXPECT_FALSE(c.rotational);
  EXPECT_EQ(c.defaultValue, 0);
  EXPECT_EQ(c.rangeMin, -INFINITY);
  EXPECT_EQ(c.rangeMax, INFINITY);
  EXPECT_TRUE(c.actuated);
  EXPECT_EQ(c.optimalForce, 1);
  EXPECT_EQ(c.minControl, -INFINITY);
  EXPECT_EQ(c.maxControl, INFINITY);
}

TEST(OsimReader, UnactuatedCoordinatesStayUnactuated) {
  const ModelDescription d =
      readOsim(writeTempFile("unactuated.osim", osimDocument(validBodies(), validJoints())));
  EXPECT_FALSE(d.joints[0].coordinates[0].actuated);
  EXPECT_EQ(d.joints[0].coordinates[0].actuator, "");
}

TEST(OsimReader, SkipsVisualOnlyElementsAndListsThem) {
  const std::string body =
      "<Body name=\"link1\">\n<FrameGeometry name=\"frame_geometry\">\n<socket_frame>..</socket_frame>\n"
      "</FrameGeometry>\n<attached_geometry>\n<Mesh name=\"m\"><mesh_file>arm.vtp</mesh_file></Mesh>\n"
      "</attached_geometry>\n<WrapObjectSet><objects /></WrapObjectSet>\n<mass>1</mass>\n</Body>\n";
  const std::string controllers =
      "<ControllerSet name=\"controllerset\"><objects>\n<PrescribedController name=\"pc\" />\n"
      "</objects></ControllerSet>\n";
  const ModelDescription d = readOsim(writeTempFile(
      "visual.osim", osimDocument(body, validJoints(), "", "", "0 -9.81 0", controllers)));
  const std::string skipped = joinNames(d.skipped);
  EXPECT_NE(skipped.find("FrameGeometry"), std::string::npos) << skipped;
  EXPECT_NE(skipped.find("attached_geometry"), std::string::npos) << skipped;
  EXPECT_NE(skipped.find("WrapObjectSet"), std::string::npos) << skipped;
  EXPECT_NE(skipped.find("PrescribedController 'pc'"), std::string::npos) << skipped;
}

TEST(OsimReader, OffsetFramesComposeTranslationAndBodyFixedXYZOrientation) {
  // A marker on a joint's offset frame: its location is mapped into the body frame through the
  // frame's pose, R = Rx(a) Ry(b) Rz(c) (OpenSim's body-fixed x-y-z sequence).
  const std::string joints = osimJoint("WeldJoint", "weld", "/ground", "/bodyset/link1", "",
                                       "0 0 0", "1 2 3", "0 0 0", "0.3 -0.5 0.7");
  const std::string markers =
      "<Marker name=\"m\">\n<socket_parent_frame>/jointset/weld/child_offset</socket_parent_frame>\n"
      "<location>0.1 0.2 0.3</location>\n</Marker>\n";
  const ModelDescription d =
      readOsim(writeTempFile("frames.osim", osimDocument(validBodies(), joints, "", markers)));
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  EXPECT_LT((d.joints[0].child.rotation - R).cwiseAbs().maxCoeff(), 1e-15);
  ASSERT_EQ(d.markers.size(), 1u);
  EXPECT_EQ(d.markers[0].info.body, "link1");
  const Eigen::Vector3d expected = Eigen::Vector3d(1, 2, 3) + R * Eigen::Vector3d(0.1, 0.2, 0.3);
  EXPECT_LT((d.markers[0].info.location - expected).norm(), 1e-15);
}

TEST(OsimReader, OffsetFramesMaySitOnOtherOffsetFrames) {
  // Frame "extra" hangs off the joint's child frame (a relative path from /jointset/weld/extra);
  // a marker on it ends up on the child body through both offsets.
  std::string joints = osimJoint("WeldJoint", "weld", "/ground", "/bodyset/link1", "", "0 0 0", "1 0 0",
                                 "0 0 0", "0 0 1.5707963267948966");
  joints.insert(joints.find("</frames>"),
                "<PhysicalOffsetFrame name=\"extra\">\n<socket_parent>../child_offset</socket_parent>\n"
                "<translation>0 0 2</translation>\n<orientation>0 0 0</orientation>\n</PhysicalOffsetFrame>\n");
  const std::string markers =
      "<Marker name=\"m\">\n<socket_parent_frame>/jointset/weld/extra</socket_parent_frame>\n"
      "<location>1 0 0</location>\n</Marker>\n";
  const ModelDescription d =
      readOsim(writeTempFile("frame_on_frame.osim", osimDocument(validBodies(), joints, "", markers)));
  ASSERT_EQ(d.markers.size(), 1u);
  EXPECT_EQ(d.markers[0].info.body, "link1");
  // child frame: origin (1, 0, 0), axes turned 90 deg about z; extra: 2 along that frame's z.
  EXPECT_LT((d.markers[0].info.location - Eigen::Vector3d(1, 1, 2)).norm(), 1e-15);
}

TEST(OsimReader, SocketPathsMayBeRelativeOrAbsolute) {
  // socket_parent_frame relative to the joint ("parent_offset"), absolute ("/jointset/..."), or
  // straight to a body ("/bodyset/link1"), and ".." steps.
  std::string joints = osimJoint("PinJoint", "shoulder", "/ground", "../../../bodyset/link1", osimCoordinate("q1"));
  const auto replace = [](std::string s, const std::string& a, const std::string& b) {
    return s.replace(s.find(a), a.size(), b);
  };
  joints = replace(joints, "<socket_parent_frame>parent_offset", "<socket_parent_frame>/jointset/shoulder/parent_offset");
  joints = replace(joints, "<socket_child_frame>child_offset", "<socket_child_frame>./child_offset");
  const ModelDescription d = readOsim(writeTempFile("paths.osim", osimDocument(validBodies(), joints)));
  EXPECT_EQ(d.joints[0].parent.body, "ground");
  EXPECT_EQ(d.joints[0].child.body, "link1");
}

// ---------- malformed models: each error names the file and the line ----------

TEST(OsimReaderErrors, UnknownJointType) {
  const std::string joints = osimJoint("UniversalJoint", "u", "/ground", "/bodyset/link1", osimCoordinate("a"));
  expectInputError("unknown_joint.osim", osimDocument(validBodies(), joints), "<UniversalJoint",
                   "unsupported joint type <UniversalJoint>");
}

TEST(OsimReader, FreeAndBallJointsHaveTheirCoordinatesInOpenSimsOrder) {
  // FreeJoint: rx ry rz (rotational) then tx ty tz; BallJoint: three rotations.
  const std::string joints =
      osimJoint("FreeJoint", "free", "/ground", "/bodyset/link1",
                osimCoordinate("rx") + osimCoordinate("ry") + osimCoordinate("rz", "<default_value>0.3</default_value>\n") +
                    osimCoordinate("tx") + osimCoordinate("ty") + osimCoordinate("tz")) +
      osimJoint("BallJoint", "ball", "/bodyset/link1", "/bodyset/link2",
                osimCoordinate("b1") + osimCoordinate("b2") + osimCoordinate("b3"));
  const ModelDescription d =
      readOsim(writeTempFile("free_ball.osim", osimDocument(validBodies() + osimBody("link2"), joints)));
  ASSERT_EQ(d.joints.size(), 2u);
  EXPECT_EQ(d.joints[0].type, JointType::Free);
  EXPECT_EQ(d.joints[1].type, JointType::Ball);
  std::vector<std::string> names;
  std::vector<bool> rotational;
  for (const auto& j : d.joints)
    for (const auto& c : j.coordinates) {
      names.push_back(c.name);
      rotational.push_back(c.rotational);
    }
  EXPECT_EQ(names, (std::vector<std::string>{"rx", "ry", "rz", "tx", "ty", "tz", "b1", "b2", "b3"}));
  EXPECT_EQ(rotational, (std::vector<bool>{true, true, true, false, false, false, true, true, true}));
  EXPECT_EQ(d.joints[0].coordinates[2].defaultValue, 0.3);
  const auto model = Model::build(d);
  EXPECT_EQ(model->numCoordinates(), 9);
}

TEST(OsimReaderErrors, FreeAndBallJointsNeedAllTheirCoordinates) {
  for (const std::string type : {"FreeJoint", "BallJoint"}) {
    const std::string joints = osimJoint(type, "j", "/ground", "/bodyset/link1", osimCoordinate("a") + osimCoordinate("b"));
    expectInputError(type + ".osim", osimDocument(validBodies(), joints), "<coordinates>",
                     type + " 'j' needs " + (type == "FreeJoint" ? "6" : "3") + " Coordinates in <coordinates>, found 2");
  }
}

TEST(OsimReaderErrors, Muscle) {
  const std::string forces =
      validForces() + "<Millard2012EquilibriumMuscle name=\"biceps\">\n</Millard2012EquilibriumMuscle>\n";
  expectInputError("muscle.osim", osimDocument(validBodies(), validJoints(), forces),
                   "<Millard2012EquilibriumMuscle", "muscles are not supported (Millard2012EquilibriumMuscle 'biceps')");
}

TEST(OsimReaderErrors, OtherForceTypes) {
  const std::string forces = "<HuntCrossleyForce name=\"contact\">\n</HuntCrossleyForce>\n";
  expectInputError("contact_force.osim", osimDocument(validBodies(), validJoints(), forces),
                   "<HuntCrossleyForce", "force type <HuntCrossleyForce> is not supported");
}

TEST(OsimReaderErrors, ConstraintsAndContactGeometry) {
  const std::string constraints =
      "<ConstraintSet name=\"constraintset\"><objects>\n<WeldConstraint name=\"w\" />\n</objects></ConstraintSet>\n";
  expectInputError("constraint.osim", osimDocument(validBodies(), validJoints(), "", "", "0 -9.81 0", constraints),
                   "<WeldConstraint", "constraints are not supported (WeldConstraint 'w')");
  const std::string contact =
      "<ContactGeometrySet name=\"contactgeometryset\"><objects>\n<ContactHalfSpace name=\"floor\" />\n"
      "</objects></ContactGeometrySet>\n";
  expectInputError("contact_geometry.osim", osimDocument(validBodies(), validJoints(), "", "", "0 -9.81 0", contact),
                   "<ContactHalfSpace", "contact geometries are not supported");
}

TEST(OsimReaderErrors, BadNumber) {
  expectInputError("bad_number.osim", osimDocument(osimBody("link1", "1.0kg"), validJoints()), "<mass>",
                   "'1.0kg' is not a number");
}

TEST(OsimReaderErrors, GravityWithTwoNumbers) {
  expectInputError("gravity2.osim", osimDocument(validBodies(), validJoints(), "", "", "0 -9.81"), "<gravity>",
                   "expected 3 numbers, found 2");
}

TEST(OsimReaderErrors, InertiaWithFiveNumbers) {
  expectInputError("inertia5.osim", osimDocument(osimBody("link1", "1", "1 1 1 0 0"), validJoints()),
                   "<inertia>", "expected 6 numbers, found 5");
}

TEST(OsimReaderErrors, MissingParentFrame) {
  std::string joints = validJoints();
  joints.replace(joints.find("<socket_parent_frame>parent_offset"), 34, "<socket_parent_frame>parent_ofset");
  expectInputError("missing_parent.osim", osimDocument(validBodies(), joints), "<socket_parent_frame>",
                   "no frame 'parent_ofset' (resolved to '/jointset/shoulder/parent_ofset') (did you mean "
                   "'/jointset/shoulder/parent_offset'?)");
}

TEST(OsimReaderErrors, MissingParentFrameElement) {
  std::string joints = validJoints();
  const auto at = joints.find("<socket_parent_frame>");
  joints.erase(at, joints.find('\n', at) - at + 1);
  expectInputError("no_parent_element.osim", osimDocument(validBodies(), joints), "<PinJoint",
                   "PinJoint 'shoulder' has no <socket_parent_frame>");
}

TEST(OsimReaderErrors, FrameOnMissingBody) {
  const std::string joints = osimJoint("PinJoint", "shoulder", "/ground", "/bodyset/lnk1", osimCoordinate("q1"));
  expectInputError("missing_body.osim", osimDocument(validBodies(), joints), "/bodyset/lnk1",
                   "did you mean '/bodyset/link1'?");
}

TEST(OsimReaderErrors, UnknownElementSuggestsTheClosestName) {
  const std::string body = "<Body name=\"link1\">\n<mas>1</mas>\n</Body>\n";
  expectInputError("typo.osim", osimDocument(body, validJoints()), "<mas>",
                   "unknown element <mas> in <Body>");
  expectInputError("typo.osim", osimDocument(body, validJoints()), "<mas>", "did you mean 'mass'?");
}

TEST(OsimReaderErrors, ActuatorOnMissingCoordinate) {
  const std::string forces =
      "<CoordinateActuator name=\"tau1\">\n<coordinate>q11</coordinate>\n</CoordinateActuator>\n";
  expectInputError("missing_coordinate.osim", osimDocument(validBodies(), validJoints(), forces), "<coordinate>q11",
                   "no coordinate 'q11' (did you mean 'q1'?)");
}

TEST(OsimReaderErrors, LockedAndPrescribedCoordinates) {
  const std::string locked = osimJoint("PinJoint", "shoulder", "/ground", "/bodyset/link1",
                                       osimCoordinate("q1", "<locked>true</locked>\n"));
  expectInputError("locked.osim", osimDocument(validBodies(), locked), "<locked>", "locked coordinates are not supported");
  const std::string prescribed = osimJoint("PinJoint", "shoulder", "/ground", "/bodyset/link1",
                                           osimCoordinate("q1", "<prescribed>true</prescribed>\n"));
  expectInputError("prescribed.osim", osimDocument(validBodies(), prescribed), "<prescribed>",
                   "prescribed coordinates are not supported");
}

TEST(OsimReaderErrors, WrongNumberOfCoordinates) {
  const std::string joints = osimJoint("PlanarJoint", "p", "/ground", "/bodyset/link1", osimCoordinate("rz"));
  expectInputError("planar1.osim", osimDocument(validBodies(), joints), "<coordinates>",
                   "PlanarJoint 'p' needs 3 Coordinates in <coordinates>, found 1");
}

TEST(OsimReaderErrors, JointWithGroundAsChild) {
  const std::string joints = osimJoint("PinJoint", "backwards", "/bodyset/link1", "/ground", osimCoordinate("q1"));
  expectInputError("ground_child.osim", osimDocument(validBodies(), joints), "<PinJoint",
                   "has ground as its child frame");
}

TEST(OsimReaderErrors, BodyReachedByTwoJointsIsALoop) {
  const std::string joints =
      validJoints() + osimJoint("PinJoint", "second", "/ground", "/bodyset/link1", osimCoordinate("q2"));
  expectInputError("loop.osim", osimDocument(validBodies(), joints), "<PinJoint name=\"second\"",
                   "body 'link1' is the child of both joint 'shoulder' and joint 'second' (kinematic loops");
}

TEST(OsimReaderErrors, BodyWithoutJoint) {
  expectInputError("orphan.osim", osimDocument(validBodies() + osimBody("lonely"), validJoints()),
                   "<Body name=\"lonely\"", "body 'lonely' is not the child of any joint");
}

TEST(OsimReaderErrors, BodiesNotConnectedToGround) {
  const std::string joints =
      osimJoint("PinJoint", "a", "/bodyset/link2", "/bodyset/link1", osimCoordinate("q1")) +
      osimJoint("PinJoint", "b", "/bodyset/link1", "/bodyset/link2", osimCoordinate("q2"));
  expectInputError("floating.osim", osimDocument(validBodies() + osimBody("link2"), joints),
                   "<PinJoint name=\"a\"", "is not connected to ground");
}

TEST(OsimReaderErrors, UnphysicalInertia) {
  expectInputError("inertia.osim", osimDocument(osimBody("link1", "1", "1 1 3 0 0 0"), validJoints()),
                   "<Body name=\"link1\"", "triangle inequality");
}

TEST(OsimReaderErrors, DuplicateNames) {
  const std::string joints =
      validJoints() + osimJoint("PinJoint", "elbow", "/bodyset/link1", "/bodyset/link2", osimCoordinate("q1"));
  expectInputError("duplicate.osim", osimDocument(validBodies() + osimBody("link2"), joints),
                   "<Coordinate name=\"q1\">\n</Coordinate>", "duplicate coordinate name 'q1'");
}

TEST(OsimReaderErrors, MalformedXml) {
  const std::string text = "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n<Model>\n</OpenSimDocument>\n";
  const std::string path = writeTempFile("malformed.osim", text);
  try {
    Model::load(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("malformed XML"), std::string::npos) << e.what();
    EXPECT_GT(e.line(), 0);
  }
}

TEST(OsimReaderErrors, OpenSim3FilesAreRejected) {
  std::string text = osimDocument(validBodies(), validJoints());
  text.replace(text.find("40000"), 5, "30000");
  expectInputError("opensim3.osim", text, "<OpenSimDocument", "OpenSim 3 file");
}

TEST(ModelLoad, MissingFileThrowsErrorNamingIt) {
  const std::string path = "/nonexistent/folder/no_such_model.osim";
  try {
    Model::load(path);
    FAIL() << "expected Error";
  } catch (const InputError& e) {
    FAIL() << "a missing file is an Error, not an InputError: " << e.what();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(ModelLoad, OtherFileKindsAreRejected) {
  try {
    Model::load("robot.sdf");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.sdf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unsupported model file kind"), std::string::npos) << e.what();
  }
}

TEST(ModelLoad, EveryShippedModelLoads) {
  for (const std::string name :
       {"particle.osim", "double_pendulum.osim", "pendulum.osim", "sliding_mass.osim", "block.osim",
        "double_pendulum.urdf", "panda_arm.urdf"}) {
    EXPECT_NO_THROW(Model::load(shippedModel(name))) << name;
  }
}

}  // namespace
}  // namespace spacetime
