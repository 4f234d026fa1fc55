#pragma once
/// @file The structure of a model, computed once from its ModelDescription: every structural
/// check (names, mass properties, one joint per body, a tree rooted at ground, markers on known
/// bodies) and the joint order, each joint split into its one-degree-of-freedom axes. Model
/// builds both its Simbody system (SimbodySystem.h) and its RigidBodyTree (TreeDynamics.h) from
/// this one structure, so the two cannot disagree on what they accept or on the order of bodies
/// and coordinates.
#include <vector>

#include "Core/Model/Model.h"
#include "Core/Model/ModelDescription.h"

namespace spacetime {

/// One degree of freedom of a joint: its coordinate moves along or about `axis` of the frame the
/// joint's previous axes left (the parent joint frame F for the first one). The numbering is
/// TreeNode::axis's: 0, 1, 2 = rotation about x, y, z; 3, 4, 5 = translation along x, y, z.
struct JointAxis {
  int coordinate = 0;  ///< index in coordinate order
  int axis = 0;
};

/// A joint in build order, with the indices both builds need.
struct OrderedJoint {
  int joint = 0;            ///< index into ModelDescription::joints
  int parentBody = -1;      ///< index into ModelDescription::bodies; -1 for ground
  int childBody = 0;        ///< index into ModelDescription::bodies
  int firstCoordinate = 0;  ///< its first coordinate in coordinate order
  /// Its chain of one-dof axes from F to the child joint frame M (jointAxes); empty for a weld.
  std::vector<JointAxis> axes;
};

/// The checked structure of a ModelDescription. Coordinate order is the file's joint order,
/// each joint's coordinates in the joint's order; body order is the file's BodySet order.
struct ModelTopology {
  /// Every joint once, parents before children: repeated passes over the file's joint order,
  /// each taking every joint whose parent body is ground or already taken.
  std::vector<OrderedJoint> joints;
  std::vector<int> markerBody;              ///< per marker: its body's index; -1 for ground
  std::vector<CoordinateInfo> coordinates;  ///< coordinate order

  int numCoordinates() const { return static_cast<int>(coordinates.size()); }
};

/// Checks a description's structure and computes its joint order.
/// @param description a model as a reader filled it.
/// @throws InputError at the file and line of the offending element for: a body named ground,
///   duplicate body, marker or coordinate names; a mass or inertia that is not finite, a negative
///   mass, a massless body with inertia, an inertia that is not positive semi-definite or
///   violates the triangle inequality; a joint naming an unknown body, with ground as its child,
///   connecting a body to itself, with the wrong number of coordinates for its type; a body that
///   is the child of two joints (a loop) or of none; joints not connected to ground; a marker on
///   an unknown body.
ModelTopology modelTopology(const ModelDescription& description);

/// The chain of one-dof axes a joint of type `type` splits into, whose first coordinate has
/// index `firstCoordinate` (ModelDescription.h gives each type's coordinates): Pin: rotation
/// about z; Slider: translation along x; Planar: translation along F's x then y, then rotation
/// about z; Ball: rotation about x, then the rotated y, then the twice-rotated z; Free:
/// translation along F's x, y, z, then the Ball's three rotations; Weld: none.
std::vector<JointAxis> jointAxes(JointType type, int firstCoordinate);

}  // namespace spacetime
