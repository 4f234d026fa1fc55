#pragma once
/// @file Test-only access to a Model's Simbody side, for the tests that cross-check the
/// rigid-body tree against Simbody. Not part of the public API: only Tests/ include it, and
/// nothing in Core, Plugins, the tools or the bindings may.
#include <vector>

#include <Eigen/Core>

#include "Core/Model/Model.h"

namespace SimTK {
class MultibodySystem;
}

namespace spacetime {

/// The Simbody internals of a Model (a friend of Model).
struct ModelTesting {
  /// The Simbody system (realized to Topology; its default state holds the default values).
  /// Its q and u are in Simbody's order, not coordinate order (see simbodyQIndex).
  static const SimTK::MultibodySystem& system(const Model& model);
  /// Index into the system's State::getQ() (and getU(), since q' = u) of coordinate `k`.
  /// @throws Error if `k` is out of range.
  static int simbodyQIndex(const Model& model, int k);
  /// Inverse dynamics by Simbody's calcResidualForceIgnoringConstraints, gravity and the marker
  /// forces entering as applied body forces: the reference Model::inverseDynamics is tested
  /// against, with its arguments, checks and results; far slower, so never for production.
  static void simbodyInverseDynamics(const Model& model, ModelData& data, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                     const std::vector<MarkerForce>& forces, Eigen::VectorXd& tau);
  /// The mass matrix by Simbody's calcM, in coordinate order: Model::massMatrix's reference.
  static void simbodyMassMatrix(const Model& model, ModelData& data, const Eigen::VectorXd& q, Eigen::MatrixXd& M);
};

}  // namespace spacetime
