#include "Core/Model/ModelTopology.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <Eigen/Eigenvalues>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"

namespace spacetime {

namespace {

/// What the checks share: the description, its body names and their indices.
struct Checker {
  const ModelDescription& d;
  std::map<std::string, int> bodyIndex;
  std::vector<std::string> frameOwners;  ///< body names and ground, for "did you mean"

  [[noreturn]] void fail(const ModelFileLocation& where, const std::string& message) const {
    throw InputError(d.file, where.line, where.elementPath, message);
  }
  bool knownBody(const std::string& name) const { return name == kGroundName || bodyIndex.count(name); }
  /// A known body's index, -1 for ground.
  int indexOf(const std::string& name) const { return name == kGroundName ? -1 : bodyIndex.at(name); }
};

/// Checks mass and inertia (about the mass center) the way physics requires: finite,
/// non-negative mass, a symmetric positive semi-definite inertia whose principal moments obey
/// the triangle inequality.
void checkMassProperties(const Checker& c, const BodyDescription& b) {
  auto fail = [&](const std::string& message) { c.fail(b.where, "body '" + b.name + "': " + message); };
  if (!std::isfinite(b.mass) || b.mass < 0) fail("mass must be finite and not negative");
  if (!b.massCenter.allFinite() || !b.inertia.allFinite()) fail("mass_center and inertia must be finite");
  if (b.mass == 0 && !b.inertia.isZero(0))
    fail("mass is zero but the inertia is not (a massless body has no rotational inertia)");
  const auto& I = b.inertia;
  Eigen::Matrix3d m;
  m << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
  const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).eigenvalues();
  const double tol = 1e-9 * std::max(1e-300, m.cwiseAbs().maxCoeff());
  if (p.minCoeff() < -tol) fail("inertia has a negative principal moment (not physical)");
  if (p[0] + p[1] < p[2] - tol)
    fail("inertia violates the triangle inequality (a principal moment exceeds the sum of the other two)");
}

/// Bodies: names, mass properties; fills the checker's name maps.
void checkBodies(Checker& c) {
  for (size_t i = 0; i < c.d.bodies.size(); ++i) {
    const auto& b = c.d.bodies[i];
    if (b.name == kGroundName) c.fail(b.where, "a body cannot be named 'ground'");
    if (!c.bodyIndex.emplace(b.name, static_cast<int>(i)).second)
      c.fail(b.where, "duplicate body name '" + b.name + "'");
    checkMassProperties(c, b);
    c.frameOwners.push_back(b.name);
  }
  c.frameOwners.push_back(kGroundName);
}

/// Each joint names known bodies and has its type's coordinates; each body is the child of
/// exactly one joint, never ground.
void checkJoints(const Checker& c) {
  const ModelDescription& d = c.d;
  std::vector<int> jointOfBody(d.bodies.size(), -1);
  for (size_t j = 0; j < d.joints.size(); ++j) {
    const auto& joint = d.joints[j];
    for (const BodyFrame* f : {&joint.parent, &joint.child})
      if (!c.knownBody(f->body))
        c.fail(joint.where, "joint '" + joint.name + "' refers to body '" + f->body + "', which does not exist" +
                                didYouMean(f->body, c.frameOwners));
    if (joint.child.body == kGroundName)
      c.fail(joint.where, "joint '" + joint.name + "' has ground as its child frame; ground must be the parent side");
    if (joint.child.body == joint.parent.body)
      c.fail(joint.where, "joint '" + joint.name + "' connects body '" + joint.child.body + "' to itself");
    if (static_cast<int>(joint.coordinates.size()) != numCoordinatesOf(joint.type))
      c.fail(joint.where, "joint '" + joint.name + "' has the wrong number of coordinates");
    int& owner = jointOfBody[c.bodyIndex.at(joint.child.body)];
    if (owner >= 0)
      c.fail(joint.where, "body '" + joint.child.body + "' is the child of both joint '" + d.joints[owner].name +
                              "' and joint '" + joint.name + "' (kinematic loops are not supported)");
    owner = static_cast<int>(j);
  }
  for (size_t i = 0; i < d.bodies.size(); ++i)
    if (jointOfBody[i] < 0)
      c.fail(d.bodies[i].where,
             "body '" + d.bodies[i].name + "' is not the child of any joint (every body needs one joint)");
}

/// The joints in topological order from ground (any file order); joints left over form loops
/// away from ground.
std::vector<OrderedJoint> orderJoints(const Checker& c) {
  const ModelDescription& d = c.d;
  std::vector<int> firstCoordinate(d.joints.size());
  int numCoordinates = 0;
  for (size_t j = 0; j < d.joints.size(); ++j) {
    firstCoordinate[j] = numCoordinates;
    numCoordinates += numCoordinatesOf(d.joints[j].type);
  }
  std::vector<OrderedJoint> order;
  std::vector<bool> placed(d.bodies.size(), false), taken(d.joints.size(), false);
  for (bool progress = true; progress;) {
    progress = false;
    for (size_t j = 0; j < d.joints.size(); ++j) {
      const JointDescription& joint = d.joints[j];
      const int parent = c.indexOf(joint.parent.body);
      if (taken[j] || (parent >= 0 && !placed[parent])) continue;
      OrderedJoint o;
      o.joint = static_cast<int>(j);
      o.parentBody = parent;
      o.childBody = c.indexOf(joint.child.body);
      o.firstCoordinate = firstCoordinate[j];
      o.axes = jointAxes(joint.type, o.firstCoordinate);
      order.push_back(std::move(o));
      placed[order.back().childBody] = true;
      taken[j] = true;
      progress = true;
    }
  }
  for (size_t j = 0; j < d.joints.size(); ++j)
    if (!taken[j])
      c.fail(d.joints[j].where, "joint '" + d.joints[j].name + "': its parent body '" + d.joints[j].parent.body +
                                    "' is not connected to ground");
  return order;
}

/// Markers on known bodies, with distinct names. Returns each marker's body index.
std::vector<int> checkMarkers(const Checker& c) {
  std::vector<int> markerBody;
  for (size_t i = 0; i < c.d.markers.size(); ++i) {
    const MarkerDescription& marker = c.d.markers[i];
    if (!c.knownBody(marker.info.body))
      c.fail(marker.where, "marker '" + marker.info.name + "' is on body '" + marker.info.body +
                               "', which does not exist" + didYouMean(marker.info.body, c.frameOwners));
    for (size_t k = 0; k < i; ++k)
      if (c.d.markers[k].info.name == marker.info.name)
        c.fail(marker.where, "duplicate marker name '" + marker.info.name + "'");
    markerBody.push_back(c.indexOf(marker.info.body));
  }
  return markerBody;
}

/// The coordinates in coordinate order, with distinct names (a repeated name is reported at
/// the joint that repeats it).
std::vector<CoordinateInfo> collectCoordinates(const Checker& c) {
  std::vector<CoordinateInfo> coordinates;
  for (const JointDescription& joint : c.d.joints)
    for (const CoordinateInfo& coordinate : joint.coordinates) {
      for (const CoordinateInfo& earlier : coordinates)
        if (earlier.name == coordinate.name)
          c.fail(joint.where, "duplicate coordinate name '" + coordinate.name + "' (joint '" + joint.name + "')");
      coordinates.push_back(coordinate);
    }
  return coordinates;
}

}  // namespace

std::vector<JointAxis> jointAxes(JointType type, int k) {
  switch (type) {
    case JointType::Pin: return {{k, 2}};
    case JointType::Slider: return {{k, 3}};
    // Simbody's Planar: X_FM = (Rz(rz), (tx, ty, 0) in F).
    case JointType::Planar: return {{k + 1, 3}, {k + 2, 4}, {k, 2}};
    // Simbody's Gimbal: R_FM = Rx(rx) Ry(ry) Rz(rz), each angle about the axis the previous left.
    case JointType::Ball: return {{k, 0}, {k + 1, 1}, {k + 2, 2}};
    // Simbody's Bushing: M's origin along F's axes (coordinates 3 to 5), then the Ball's turns.
    case JointType::Free: return {{k + 3, 3}, {k + 4, 4}, {k + 5, 5}, {k, 0}, {k + 1, 1}, {k + 2, 2}};
    case JointType::Weld: return {};
  }
  return {};
}

ModelTopology modelTopology(const ModelDescription& description) {
  Checker checker{description, {}, {}};
  checkBodies(checker);
  ModelTopology topology;
  checkJoints(checker);
  topology.joints = orderJoints(checker);
  topology.markerBody = checkMarkers(checker);
  topology.coordinates = collectCoordinates(checker);
  return topology;
}

}  // namespace spacetime
