#pragma once
/// @file What objectives and constraints see at one point of the motion, and the shape of their
/// local derivatives.
///
/// Every nonlinear term in spacetime is a function of one point's (q, q', q'', tau): that is what
/// makes the derivatives cheap (design.md, "Derivatives"). A term gives its value and its
/// derivatives with respect to those local inputs; SpacetimeProblem chains them through inverse
/// dynamics and the parameterization's linear maps to the decision variables.
#include <Eigen/Dense>

namespace spacetime {

class Model;
class ModelData;

/// The motion at one time. `tau` is the inverse dynamics of (q, qd, qdd): the generalized forces
/// the motion needs (computed only when some term at this point depends on it). Where the
/// transcription makes the actuated coordinates' generalized forces variables of their own
/// (TranscriptionOptions::actuatorForceVariables), `tau` holds those variables there, and
/// `inverseDynamics` the forces the motion needs, which rows of the transcription hold them to.
struct PointState {
  double time;                ///< seconds
  const Eigen::VectorXd& q;   ///< coordinate values (rad or m)
  const Eigen::VectorXd& qd;  ///< coordinate speeds
  const Eigen::VectorXd& qdd; ///< coordinate accelerations
  const Eigen::VectorXd& tau; ///< generalized forces, one per coordinate
  const Model& model;
  ModelData& data;            ///< this thread's model workspace
  /// Inverse dynamics where `tau` holds force variables; nullptr where `tau` is inverse dynamics.
  const Eigen::VectorXd* inverseDynamics = nullptr;
};

/// Derivatives of a term's rows with respect to one point's inputs: each block is rows x n.
/// Terms treat tau as an input of its own; the chain through inverse dynamics is done for them.
struct PointJacobian {
  Eigen::MatrixXd q, qd, qdd, tau;
  /// Rows x n with respect to PointState::inverseDynamics; empty for a term that does not read it.
  Eigen::MatrixXd inverseDynamics;
  void resize(int rows, int n) {
    q.setZero(rows, n);
    qd.setZero(rows, n);
    qdd.setZero(rows, n);
    tau.setZero(rows, n);
    inverseDynamics.resize(0, 0);
  }
};

/// Which local inputs each row can depend on (structural sparsity): rows x n per block.
struct PointSparsity {
  using Mask = Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>;
  Mask q, qd, qdd, tau;
  /// Rows x n, the dependence on PointState::inverseDynamics; empty for a term that does not read it.
  Mask inverseDynamics;
  /// Every row depends on every input of the blocks marked true (and none on inverseDynamics).
  void fill(int rows, int n, bool dq, bool dqd, bool dqdd, bool dtau) {
    q = Mask::Constant(rows, n, dq);
    qd = Mask::Constant(rows, n, dqd);
    qdd = Mask::Constant(rows, n, dqdd);
    tau = Mask::Constant(rows, n, dtau);
    inverseDynamics.resize(0, 0);
  }
  bool needsTau() const {
    return (tau.size() > 0 && tau.any()) || (inverseDynamics.size() > 0 && inverseDynamics.any());
  }
};

}  // namespace spacetime
