#pragma once
/// @file Reads the subset of OpenSim 4 `.osim` model files that spacetime supports into a
/// ModelDescription.
///
/// Supported: Model (gravity, Ground), BodySet/Body (mass, mass_center, inertia about the mass
/// center), JointSet with PinJoint, SliderJoint, PlanarJoint, BallJoint, FreeJoint, WeldJoint
/// (BallJoint and FreeJoint: OpenSim's coordinates, body-fixed X-Y-Z angles then translations in
/// the parent frame, but speeds that are their derivatives; see JointType; frames: owned
/// PhysicalOffsetFrames, translation + body-fixed XYZ orientation; sockets as relative or
/// absolute component paths), Coordinate (default_value, range, clamped; the like ignored;
/// locked or prescribed rejected), MarkerSet/Marker, ForceSet/CoordinateActuator (coordinate,
/// optimal_force, min_control, max_control).
///
/// Skipped with one info line: visual-only elements (geometry, appearance, wrap objects, visual
/// preferences), entries of ControllerSet and ProbeSet (spacetime finds its own controls and
/// measures nothing), disabled CoordinateActuators (appliesForce false).
///
/// Rejected with an InputError naming file, line and element: every other physics (muscles and
/// other forces, constraints, contact geometry, other joint types, extra components), unknown
/// elements, unparsable numbers, wrong counts, references to frames, bodies or coordinates that
/// do not exist, duplicate names.
#include <string>

#include "Core/Model/ModelDescription.h"

namespace spacetime {

/// Reads an OpenSim 4 model file (OpenSimDocument Version >= 40000).
/// @param path the .osim file; error messages name it as given.
/// @return the description, its `skipped` list filled, joints and coordinates in file order.
/// @throws Error if the file does not exist or cannot be read; InputError (file, line, element
///   path, message) for malformed XML or anything outside the supported subset.
ModelDescription readOsim(const std::string& path);

}  // namespace spacetime
