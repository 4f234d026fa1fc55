// Specification of ModelTopology: the joint order (parents first, the file's order among the
// joints ready in a pass), each joint's one-dof axes, and every structural error as an
// InputError at the element it concerns, for descriptions written here.
#include "Core/Model/ModelTopology.h"

#include <string>

#include <gtest/gtest.h>

#include "Core/Common/Error.h"

namespace spacetime {
namespace {

BodyDescription body(const std::string& name, int line) {
  BodyDescription b;
  b.name = name;
  b.mass = 1;
  b.inertia << 0.1, 0.1, 0.1, 0, 0, 0;
  b.where.line = line;
  return b;
}

JointDescription joint(const std::string& name, JointType type, const std::string& parent,
                       const std::string& child, int line) {
  JointDescription j;
  j.name = name;
  j.type = type;
  j.parent.body = parent;
  j.child.body = child;
  for (int i = 0; i < numCoordinatesOf(type); ++i) {
    CoordinateInfo c;
    c.name = name + "_" + std::to_string(i);
    j.coordinates.push_back(c);
  }
  j.where.line = line;
  return j;
}

/// Three bodies a, b, c in a chain from ground, the joints listed child first: c's pin, a's free
/// joint, b's planar joint.
ModelDescription chainListedBackwards() {
  ModelDescription d;
  d.file = "chain.osim";
  d.bodies = {body("a", 1), body("b", 2), body("c", 3)};
  d.joints = {joint("c_joint", JointType::Pin, "b", "c", 10), joint("a_joint", JointType::Free, kGroundName, "a", 20),
              joint("b_joint", JointType::Planar, "a", "b", 30)};
  MarkerDescription onGround, onC;
  onGround.info.name = "origin";
  onGround.info.body = kGroundName;
  onC.info.name = "tip";
  onC.info.body = "c";
  d.markers = {onGround, onC};
  return d;
}

/// The message of the InputError modelTopology throws, after checking its line.
std::string structuralError(const ModelDescription& d, int expectedLine) {
  try {
    modelTopology(d);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), d.file);
    EXPECT_EQ(e.line(), expectedLine) << e.what();
    return e.message();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

TEST(ModelTopology, OrdersJointsParentsFirstAndKeepsTheFileOrderForCoordinates) {
  const ModelDescription d = chainListedBackwards();
  const ModelTopology t = modelTopology(d);
  ASSERT_EQ(t.joints.size(), 3u);
  // The first pass takes a's joint (on ground), then b's (a is placed now); the second c's.
  EXPECT_EQ(t.joints[0].joint, 1);
  EXPECT_EQ(t.joints[1].joint, 2);
  EXPECT_EQ(t.joints[2].joint, 0);
  EXPECT_EQ(t.joints[0].parentBody, -1);
  EXPECT_EQ(t.joints[1].parentBody, 0);
  EXPECT_EQ(t.joints[2].parentBody, 1);
  EXPECT_EQ(t.joints[2].childBody, 2);
  // Coordinates follow the file's joint order: c's pin (1), a's free joint (6), b's planar (3).
  EXPECT_EQ(t.joints[2].firstCoordinate, 0);
  EXPECT_EQ(t.joints[0].firstCoordinate, 1);
  EXPECT_EQ(t.joints[1].firstCoordinate, 7);
  ASSERT_EQ(t.numCoordinates(), 10);
  EXPECT_EQ(t.coordinates[0].name, "c_joint_0");
  EXPECT_EQ(t.coordinates[1].name, "a_joint_0");
  EXPECT_EQ(t.coordinates[9].name, "b_joint_2");
  EXPECT_EQ(t.markerBody, (std::vector<int>{-1, 2}));
}

TEST(ModelTopology, SplitsEachJointIntoOneDofAxesFromTheParentFrame) {
  auto pairs = [](const std::vector<JointAxis>& axes) {
    std::vector<std::pair<int, int>> out;
    for (const JointAxis& a : axes) out.emplace_back(a.coordinate, a.axis);
    return out;
  };
  using P = std::vector<std::pair<int, int>>;
  EXPECT_EQ(pairs(jointAxes(JointType::Pin, 4)), (P{{4, 2}}));
  EXPECT_EQ(pairs(jointAxes(JointType::Slider, 4)), (P{{4, 3}}));
  EXPECT_EQ(pairs(jointAxes(JointType::Planar, 4)), (P{{5, 3}, {6, 4}, {4, 2}}));
  EXPECT_EQ(pairs(jointAxes(JointType::Ball, 4)), (P{{4, 0}, {5, 1}, {6, 2}}));
  EXPECT_EQ(pairs(jointAxes(JointType::Free, 4)), (P{{7, 3}, {8, 4}, {9, 5}, {4, 0}, {5, 1}, {6, 2}}));
  EXPECT_TRUE(jointAxes(JointType::Weld, 4).empty());
  for (JointType type : {JointType::Pin, JointType::Slider, JointType::Planar, JointType::Ball, JointType::Free,
                         JointType::Weld})
    EXPECT_EQ(static_cast<int>(jointAxes(type, 0).size()), numCoordinatesOf(type));
}

TEST(ModelTopology, ReportsALoopAtTheSecondJoint) {
  ModelDescription d = chainListedBackwards();
  d.joints.push_back(joint("again", JointType::Pin, kGroundName, "b", 40));
  EXPECT_NE(structuralError(d, 40).find("body 'b' is the child of both joint 'b_joint' and joint 'again'"),
            std::string::npos);
}

TEST(ModelTopology, ReportsJointsNotConnectedToGroundAtTheFirstOfThem) {
  ModelDescription d = chainListedBackwards();
  d.joints[1].parent.body = "c";  // a hangs from c, which hangs from b, which hangs from a
  EXPECT_NE(structuralError(d, 10).find("joint 'c_joint': its parent body 'b' is not connected to ground"),
            std::string::npos);
}

TEST(ModelTopology, ReportsUnknownBodiesWithASuggestion) {
  ModelDescription d = chainListedBackwards();
  d.joints[0].parent.body = "bb";
  EXPECT_NE(structuralError(d, 10).find("refers to body 'bb', which does not exist (did you mean 'b'?)"),
            std::string::npos);
  d = chainListedBackwards();
  d.markers[1].where.line = 50;
  d.markers[1].info.body = "cc";
  EXPECT_NE(structuralError(d, 50).find("marker 'tip' is on body 'cc', which does not exist"), std::string::npos);
}

TEST(ModelTopology, ReportsABodyWithoutJointAndBadMassProperties) {
  ModelDescription d = chainListedBackwards();
  d.bodies.push_back(body("lonely", 4));
  EXPECT_NE(structuralError(d, 4).find("body 'lonely' is not the child of any joint"), std::string::npos);
  d = chainListedBackwards();
  d.bodies[1].mass = -1;
  EXPECT_NE(structuralError(d, 2).find("body 'b': mass must be finite and not negative"), std::string::npos);
  d = chainListedBackwards();
  d.bodies[2].inertia << 1, 1, 3, 0, 0, 0;
  EXPECT_NE(structuralError(d, 3).find("triangle inequality"), std::string::npos);
}

TEST(ModelTopology, ReportsAJointWithTheWrongNumberOfCoordinates) {
  ModelDescription d = chainListedBackwards();
  d.joints[2].coordinates.pop_back();
  EXPECT_NE(structuralError(d, 30).find("joint 'b_joint' has the wrong number of coordinates"), std::string::npos);
}

TEST(ModelTopology, ReportsADuplicateCoordinateNameAtTheJointThatRepeatsIt) {
  ModelDescription d = chainListedBackwards();
  d.joints[2].coordinates[1].name = "a_joint_3";
  EXPECT_NE(structuralError(d, 30).find("duplicate coordinate name 'a_joint_3' (joint 'b_joint')"), std::string::npos);
}

}  // namespace
}  // namespace spacetime
