#pragma once
/// @file The Simbody side of a Model: a MultibodySystem with one mobilized body per joint, built
/// in a ModelTopology's joint order, and the maps between coordinate order and Simbody's q and u.
/// Internal to Core/Model: Model.cpp builds and queries it, so that Model.h needs no Simbody
/// header.
#include <vector>

#include <Eigen/Core>
#include <Simbody.h>

namespace spacetime {

struct MarkerForce;
struct ModelDescription;
struct ModelTopology;

inline SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return SimTK::Vec3(v[0], v[1], v[2]); }

/// The Simbody system of a model. Not copyable or movable: its subsystems refer to `system`.
struct SimbodySystem {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::Force::Gravity gravityForce;

  std::vector<SimTK::MobilizedBodyIndex> bodyMobod;    ///< per body, file order
  std::vector<SimTK::MobilizedBodyIndex> markerMobod;  ///< per marker
  std::vector<SimTK::Vec3> markerStation;              ///< per marker, in its body frame
  std::vector<int> qIndex;  ///< coordinate k -> index into State::getQ() and State::getU()
  std::vector<int> uIndex;  ///< coordinate k -> index among the matter subsystem's mobilities
  SimTK::State defaultState;  ///< realized to Model, coordinates at their default values
};

/// Builds the system in place: gravity, then one mobilized body per joint in the topology's
/// order (Pin, Slider, Planar, Gimbal for Ball, Bushing for Free, Weld: the mobilizers whose q
/// are our coordinates and whose u are their derivatives, ModelDescription.h), realized to
/// Model with the coordinates at their default values.
/// @param description the model; @param topology modelTopology(description).
/// @param out a freshly constructed system.
/// @throws InputError (at the file) when Simbody rejects the model or gives a joint other
///   mobilities than its coordinates.
void buildSimbodySystem(const ModelDescription& description, const ModelTopology& topology, SimbodySystem& out);

/// Writes q (coordinate order) into a state of the system (Simbody order); `qIndex` is
/// SimbodySystem::qIndex.
void setQ(SimTK::State& s, const std::vector<int>& qIndex, const Eigen::VectorXd& q);
/// Writes qd = u (coordinate order) into a state of the system, as setQ does q.
void setU(SimTK::State& s, const std::vector<int>& qIndex, const Eigen::VectorXd& qd);

/// The applied body forces Simbody's dynamics operators take: gravity's at `s` (realized to
/// Velocity at least) plus each marker force at its marker's station.
void appliedBodyForces(const SimbodySystem& system, const SimTK::State& s, const std::vector<MarkerForce>& forces,
                       SimTK::Vector_<SimTK::SpatialVec>& bodyForces);

}  // namespace spacetime
