#pragma once
/// @file What a Model and a ModelData hold, shared by Model.cpp and the test access of
/// ModelTesting.cpp. Internal to Core/Model: nothing outside it includes this header.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Simbody.h>

#include "Core/Model/Model.h"
#include "Core/Model/SimbodySystem.h"
#include "Core/Model/TreeDynamics.h"
#include "Core/Model/TreeKinematics.h"

namespace spacetime {

/// Everything a query writes: one Simbody state, Simbody-side scratch and the tree's scratch,
/// sized once.
struct ModelData::Workspace {
  RigidBodyTreeData tree;  ///< inverseDynamics and massMatrix
  TreeKinematicsData kinematics;  ///< marker queries
  SimTK::State state;
  SimTK::Vector zeroMobilityForces;  ///< nu zeros (inverse dynamics applies no mobility forces)
  SimTK::Vector mobilityForces;      ///< nu, forward dynamics' tau in Simbody order
  SimTK::Vector udot;                ///< nu
  SimTK::Vector residual;            ///< nu
  SimTK::Vector_<SimTK::SpatialVec> bodyForces;  ///< one per mobilized body (incl. ground)
  SimTK::Vector_<SimTK::SpatialVec> A_GB;        ///< body accelerations (forward dynamics)
  SimTK::Matrix M;                   ///< nu x nu
};

/// The Simbody system, the rigid-body tree, and what the queries need of the description.
struct Model::Impl {
  std::string name, file;
  std::vector<CoordinateInfo> coordinates;
  std::vector<MarkerInfo> markers;
  std::vector<std::string> bodyNames;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();

  SimbodySystem simbody;  ///< forward dynamics, body poses, total mass
  RigidBodyTree tree;  ///< the same model for inverse dynamics, mass matrix and markers (TreeDynamics.h)
  std::vector<std::vector<int>> markerCoordinates;  ///< per marker: its ancestors' coordinates
  std::vector<bool> baseTranslation;                ///< per coordinate: see isBaseTranslation
  std::vector<std::vector<int>> markerTurningCoordinates;  ///< per marker: see there
};

/// Throws Error naming `query` ("Model::<query>: ...") if `v` has not `n` entries.
void checkSize(const Eigen::VectorXd& v, int n, const char* what, const char* query);

/// Throws Error naming `query` ("Model::<query>: ...") for a force on a marker the model does not
/// have (numMarkers of them).
void checkMarkerForces(const std::vector<MarkerForce>& forces, size_t numMarkers, const char* query);

/// inverseDynamics' argument checks: q, qd, qdd with n entries, marker forces on existing
/// markers. Throws Error otherwise.
void checkInverseDynamicsArguments(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                   const std::vector<MarkerForce>& forces, int n, size_t numMarkers);

}  // namespace spacetime
