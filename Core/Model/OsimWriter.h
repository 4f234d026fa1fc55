#pragma once
/// @file Writes a ModelDescription as an OpenSim 4 model file (`spacetime-tool convert`), so that a
/// URDF robot opens in OpenSim with the same dynamics.
///
/// What is written: Model (name, gravity, Ground "ground"); a Body per body (mass, mass_center,
/// inertia about the mass center); per joint a PinJoint, SliderJoint, PlanarJoint or WeldJoint
/// with two PhysicalOffsetFrames (`<body>_offset` on the parent and child sides: translation and
/// body-fixed XYZ orientation, the description's joint frames; Ball and Free become BallJoint and
/// FreeJoint) and its Coordinates (default_value,
/// range when finite on either side, clamped as the coordinate is); a CoordinateActuator per actuated coordinate
/// (optimal_force, min_control, max_control); a Marker per marker. Numbers are written with the
/// shortest text that reads back to the same double.
///
/// BallJoint and FreeJoint have our coordinates (OpenSim builds them with body-fixed X-Y-Z Euler
/// angles, translations in the parent frame), so poses, trajectories of values and the physics
/// are the same; but OpenSim's speeds for their three angles are the angular velocity w of the
/// child frame in the parent frame, expressed in the parent frame, where ours are the angles'
/// derivatives: w = W(q) q' with W = [e_x, Rx(rx) e_y, Rx(rx) Ry(ry) e_z], so OpenSim's
/// accelerations are W q'' + W' q', its generalized forces for the angles tau_OpenSim satisfy
/// tau = W^T tau_OpenSim and its mass matrix M = W^T M_OpenSim W (the translations map one to
/// one). Tests/CrossCheck maps them that way. A CustomJoint would match speeds too, but a
/// FreeJoint is what OpenSim users expect for a floating base.
#include <string>
#include <vector>

namespace spacetime {

struct ModelDescription;  // ModelDescription.h

/// The text of an OpenSim 4 model file (OpenSimDocument Version 40000) for a description.
/// `comment` (may be empty) becomes an XML comment at the top.
std::string osimText(const ModelDescription& description, const std::string& comment = "");

/// Writes osimText() to `path` atomically (writeFileAtomically). Throws Error if it cannot.
void writeOsim(const ModelDescription& description, const std::string& path, const std::string& comment = "");

/// What convertToOsim checked.
struct ConversionReport {
  std::string modelName;
  int numBodies = 0, numJoints = 0, numCoordinates = 0, numActuators = 0, numMarkers = 0;
  int statesCompared = 0;       ///< random states at which the written file was compared
  double worstRelativeDifference = 0;  ///< of inverse dynamics and mass matrix there
  std::vector<std::string> skipped;    ///< what the reader of `in` skipped
  /// Things OpenSim may refuse although spacetime accepts them (see openSimWarnings()).
  std::vector<std::string> warnings;
};

/// What OpenSim 4 may refuse in a description spacetime builds. OpenSim grows its multibody tree
/// with a heuristic (Simbody's MultibodyGraphMaker) that fails on a massless body moved by a
/// joint with degrees of freedom none of whose child bodies has mass: the last of a chain of
/// massless links (URDF's way to compose a ball joint from revolutes, e.g. a1 a2 -> b with a1
/// and a2 massless fails at a1), or a massless body at the end of a branch ("terminal massless
/// body"). spacetime's own Simbody system has no such rule. One message per such body.
std::vector<std::string> openSimWarnings(const ModelDescription& description);

/// `spacetime-tool convert IN OUT.osim`: reads any model file Model::load reads, builds it (so
/// only models spacetime accepts are written), makes names valid for OpenSim (the characters
/// \ * + / and white space become '_'; listed in the report's warnings), writes the .osim to a
/// temporary file, reads that
/// back with the .osim reader and checks that inverse dynamics and the mass matrix agree with
/// the original's at 20 random states (relative 1e-10), then writes OUT atomically. The report's
/// `warnings` hold openSimWarnings() (the file is written anyway: it is the same model). Throws
/// InputError for what Model::load rejects in IN, Error if OUT does not end in ".osim", cannot be
/// written, or (a bug) the check fails.
ConversionReport convertToOsim(const std::string& in, const std::string& out);

}  // namespace spacetime
