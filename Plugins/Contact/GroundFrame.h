#pragma once
/// @file The ground plane's frame, shared by the contact and height rows: the model's up
/// direction and two tangents along the plane.
#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "Core/Common/Text.h"

namespace spacetime {

/// An orthonormal frame of the ground, as the columns of a matrix: column 0 the first tangent,
/// column 1 up (Model::up(), the normal of the ground plane), column 2 the second tangent. The
/// first tangent is the first of the axes x, y, z whose projection onto the plane is at least 1/2
/// long, that projection normalized; the second is up x first tangent, its sign chosen so that
/// its largest component is positive. So up = +y gives the tangents x and z (OpenSim's frame), up
/// = +z gives x and y (a URDF's), both exactly, and the rows along them are the coordinates
/// themselves. Throws nothing; `up` must be a unit vector.
inline Eigen::Matrix3d groundFrame(const Eigen::Vector3d& up) {
  Eigen::Vector3d first = Eigen::Vector3d::UnitX();
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
    const Eigen::Vector3d projection = e - e.dot(up) * up;
    if (projection.norm() >= 0.5) {
      first = projection / projection.norm();
      break;
    }
  }
  Eigen::Vector3d second = up.cross(first);
  Eigen::Index largest = 0;
  second.cwiseAbs().maxCoeff(&largest);
  if (second[largest] < 0) second = -second;
  Eigen::Matrix3d frame;
  frame << first, up, second;
  return frame;
}

/// A direction's name in diagnostics: "x", "y", "z" (or "-x", ...) for a coordinate axis, else
/// its components, e.g. "(0.6, 0.8, 0)".
inline std::string directionName(const Eigen::Vector3d& d) {
  for (int axis = 0; axis < 3; ++axis) {
    const std::string name(1, "xyz"[axis]);
    if (d == Eigen::Vector3d::Unit(axis)) return name;
    if (d == -Eigen::Vector3d::Unit(axis)) return "-" + name;
  }
  return "(" + formatDouble(d.x()) + ", " + formatDouble(d.y()) + ", " + formatDouble(d.z()) + ")";
}

}  // namespace spacetime
