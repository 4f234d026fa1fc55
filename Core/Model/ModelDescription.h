#pragma once
/// @file A format-neutral description of a model: what a model file says, with its file
/// locations, before any Simbody object exists. OsimReader and UrdfReader fill it;
/// Model builds the Simbody system from it and reports structural errors (loops, orphan
/// bodies, ...) at the file line the description carries.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "Core/Model/Model.h"

namespace spacetime {

/// Where a piece of the description came from, for error messages.
struct ModelFileLocation {
  int line = 0;             ///< 1-based line in the model file; 0 = unknown
  std::string elementPath;  ///< e.g. `OpenSimDocument/Model/BodySet/objects/Body[name=link1]`
};

/// The name the description uses for the ground (inertial) frame.
inline const char* const kGroundName = "ground";

/// A rigid body. Its inertia is about its mass center, expressed in the body frame.
struct BodyDescription {
  std::string name;
  double mass = 0;
  Eigen::Vector3d massCenter = Eigen::Vector3d::Zero();
  /// Ixx Iyy Izz Ixy Ixz Iyz about the mass center (OpenSim's order).
  Eigen::Matrix<double, 6, 1> inertia = Eigen::Matrix<double, 6, 1>::Zero();
  ModelFileLocation where;
};

/// A frame fixed on a body (or on ground): its pose in the body frame.
struct BodyFrame {
  std::string body;  ///< a body name, or kGroundName
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();      ///< origin, in the body frame
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();     ///< R_BF: frame axes in the body frame
};

/// The joint kinds spacetime builds. Their mobilities, in coordinate order (F: the parent joint
/// frame, M: the child joint frame, which coincide at q = 0):
/// Pin: rotation about the common z axis of the two joint frames;
/// Slider: translation along the common x axis;
/// Planar: rotation about z, then translation along x and y of the parent joint frame;
/// Ball: body-fixed X-Y-Z Euler angles (rx, ry, rz) of M in F: R_FM = Rx(rx) Ry(ry) Rz(rz), i.e.
///   rotation about F's x, then about the once-rotated y, then about the twice-rotated z;
/// Free: the Ball's three angles, then the translation (tx, ty, tz) of M's origin in F:
///   X_FM = ((tx, ty, tz) in F, Rx(rx) Ry(ry) Rz(rz));
/// Weld: none.
/// Every coordinate's time derivative is its generalized speed (q' = u), so tau is the force
/// dual to q'. Ball and Free have the coordinates of OpenSim's BallJoint and FreeJoint (OpenSim
/// builds those with Euler angles), but not their speeds: OpenSim's speeds for the three angles
/// are the angular velocity of M in F, expressed in F (Simbody's Ball and Free mobilizers), which
/// equals (rx', ry', rz') only at zero angles. Simbody's Gimbal and Bushing mobilizers have
/// exactly our coordinates and speeds, and Model builds those. The angles are singular
/// (gimbal lock) at ry = +-pi/2, where the mass matrix is singular.
enum class JointType { Pin, Slider, Planar, Ball, Free, Weld };

/// Number of coordinates of a joint type (1, 1, 3, 3, 6, 0).
inline int numCoordinatesOf(JointType type) {
  switch (type) {
    case JointType::Pin: return 1;
    case JointType::Slider: return 1;
    case JointType::Planar: return 3;
    case JointType::Ball: return 3;
    case JointType::Free: return 6;
    case JointType::Weld: return 0;
  }
  return 0;
}

/// Whether coordinate `i` of a joint of type `type` is an angle (else a length).
inline bool isRotationalCoordinate(JointType type, int i) {
  switch (type) {
    case JointType::Pin: return true;
    case JointType::Planar: return i == 0;
    case JointType::Ball: return true;
    case JointType::Free: return i < 3;
    case JointType::Slider:
    case JointType::Weld: return false;
  }
  return false;
}

/// A joint connecting the parent frame (on the parent body) to the child frame (on the child
/// body). The coordinates are in the joint's own order and already carry their actuation.
struct JointDescription {
  std::string name;
  JointType type = JointType::Weld;
  BodyFrame parent;
  BodyFrame child;
  std::vector<CoordinateInfo> coordinates;
  ModelFileLocation where;
};

/// A marker: a point fixed on a body, with the file location it came from.
struct MarkerDescription {
  MarkerInfo info;
  ModelFileLocation where;
};

/// Everything a model file says that spacetime uses.
struct ModelDescription {
  std::string name;
  std::string file;  ///< the path the model was read from
  Eigen::Vector3d gravity = Eigen::Vector3d(0, -9.80665, 0);
  std::vector<BodyDescription> bodies;  ///< file order, ground excluded
  std::vector<JointDescription> joints;  ///< file order (= coordinate order)
  std::vector<MarkerDescription> markers;
  /// Human-readable list of what the reader skipped (visual-only elements and the like), for
  /// the one info line per model. Empty when nothing was skipped.
  std::vector<std::string> skipped;
};

/// Reads a model file into a description, chosen by extension (case-insensitive): ".osim"
/// (readOsim) or ".urdf" (readUrdf). Other kinds throw InputError "unsupported model file kind".
/// Model::load is readModelDescription + Model::build.
ModelDescription readModelDescription(const std::string& path);

}  // namespace spacetime
