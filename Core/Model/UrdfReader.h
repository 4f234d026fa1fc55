#pragma once
/// @file Reads URDF robot descriptions into the same ModelDescription the .osim reader fills, so a
/// setup may name either kind of file and gets the same Model API.
///
/// urdfdom (ROS's reference parser) reads the values; tinyxml2 reads the same file again for what
/// urdfdom does not keep: the file order of links and joints (the coordinate order) and the line
/// of every element, so that errors name file and line, and for strictness (urdfdom silently
/// ignores unknown elements and attributes, e.g. a misspelt <inertial>, which would make a link
/// massless).
///
/// How URDF maps to the description:
/// - The root link (the one link that is no joint's child) is the ground frame: the base is
///   fixed, as in Pinocchio's buildModelFromUrdf without a root joint. Its inertial cannot move
///   and is ignored (noted in the info line when it has mass). Every other link is a body, in
///   file order, named after the link; a link without <inertial> is massless (the URDF rule).
/// - <inertial>: mass, mass center = origin xyz, inertia about the mass center given in the
///   frame rotated by origin rpy, rotated into the link frame (I_link = R I R^T).
/// - Joints, in file order (= coordinate order), names kept. The joint frame J is <origin> in the
///   parent link; the child link's frame is J at q = 0. The axis (normalized; default 1 0 0) may
///   point anywhere: the description's joint frames are J rotated by the smallest rotation that
///   takes z (pins, planar) or x (sliders) onto the axis, so the motion is exactly the URDF's.
///   - revolute, continuous -> Pin, one rotational coordinate named after the joint;
///   - prismatic -> Slider, one translational coordinate named after the joint;
///   - planar (motion in the plane normal to the axis) -> Planar, coordinates <joint>_rz
///     (rotation about the axis), <joint>_tx, <joint>_ty (translations along x and y of the
///     parent-side joint frame: J turned so that its z is the axis, J itself for axis z, as
///     Pinocchio, which ignores a planar axis, always has it);
///   - floating -> Free (the axis is ignored, as URDF says), coordinates <joint>_rx, <joint>_ry,
///     <joint>_rz (body-fixed X-Y-Z Euler angles of the child link in J) and <joint>_tx,
///     <joint>_ty, <joint>_tz (its origin in J): OpenSim's FreeJoint coordinates, with q' = u
///     (see JointType). Pinocchio's own floating joint is a free flyer (quaternion, body-frame
///     velocity); the cross-check compares with its composite joint of a 3D translation and
///     revolutes about x, y, z, which is the same joint;
///   - fixed -> Weld.
/// - <limit lower upper> of revolute and prismatic joints -> the coordinate's range (a limit with
///   neither attribute leaves the range unbounded: URDF's default of 0 0 would lock the joint);
///   continuous, planar and floating joints have no range (position limits on planar and
///   floating joints are an InputError). Default values are 0, clamped into the range.
/// - Actuation: a movable joint whose <limit effort> is > 0 is actuated: each of its coordinates
///   gets a CoordinateActuator named <coordinate>_actuator with optimal_force 1 and controls in
///   [-effort, effort] (so GeneralizedForceBounds defaults to |tau| <= effort). A joint without
///   an effort limit, or with effort 0, is passive (unactuated); they are listed in the info line.
/// - Gravity: (0, 0, -9.81) m/s^2 (URDF has none; ROS and Pinocchio use z up, 9.81).
/// - Markers: URDF has none; every link's frame origin is a marker named after the link (on
///   ground for the root link), for MarkerAtTime and the like.
///
/// Skipped with one info line: <visual>, <collision>, <material> and the other geometry-only
/// children of <link> (pybullet's <contact> coefficients, <collision_checking>,
/// <self_collision_checking>, <self_filter>: spacetime has no contact with geometry), joint
/// velocity limits (not enforced), <dynamics> with zero damping and friction, the root link's
/// inertial, position limits written on continuous joints. The attribute dont_collapse on joints
/// is accepted (spacetime keeps every frame anyway).
///
/// Rejected with one InputError at the first offending element, naming every unsupported feature
/// in the file with its line (grouped, the first four of each kind, then a count): <mimic>, <transmission>, <gazebo>, <safety_controller>, <calibration>, <dynamics>
/// with non-zero damping or friction, <sensor>, <ros2_control>, and any other element or
/// attribute outside URDF's link and joint model, with a "did you mean" (urdfdom would ignore
/// them silently: a misspelt <inertial> would make a link massless, a misspelt xyz a zero offset).
/// Also InputErrors: malformed XML, a root element other than <robot>, missing or duplicate
/// names, links or joints that do not exist, a link that is the child of two joints, no or
/// several root links, bad numbers, a zero axis on a movable joint, a revolute or prismatic joint
/// without <limit>, lower > upper, a negative effort, a non-root link named "ground", and what
/// Model::build rejects (e.g. a massless link with inertia, inertia violating the triangle
/// inequality) at the link's line.
#include <string>

#include "Core/Model/ModelDescription.h"

namespace spacetime {

/// Gravity of URDF models (URDF files do not state it): -9.81 m/s^2 along z.
inline const Eigen::Vector3d kUrdfGravity(0, 0, -9.81);

/// Reads a URDF file (see the file comment for the mapping).
/// @param path the .urdf file; error messages name it as given.
/// @return the description, its `skipped` list filled, joints and coordinates in file order.
/// @throws Error if the file does not exist or cannot be read; InputError (file, line, element
///   path, message) for malformed XML, unsupported features or anything urdfdom rejects.
ModelDescription readUrdf(const std::string& path);

}  // namespace spacetime
