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
/// the motion needs (computed only when some term at this point depends on it).
struct PointState {
  double time;                ///< seconds
  const Eigen::VectorXd& q;   ///< coordinate values (rad or m)
  const Eigen::VectorXd& qd;  ///< coordinate speeds
  const Eigen::VectorXd& qdd; ///< coordinate accelerations
  const Eigen::VectorXd& tau; ///< generalized forces, one per coordinate
  const Model& model;
  ModelData& data;            ///< this thread's model workspace
};

/// Derivatives of a term's rows with respect to one point's inputs: each block is rows x n.
/// Terms treat tau as an input of its own; the chain through inverse dynamics is done for them.
struct PointJacobian {
  Eigen::MatrixXd q, qd, qdd, tau;
  void resize(int rows, int n) {
    q.setZero(rows, n);
    qd.setZero(rows, n);
    qdd.setZero(rows, n);
    tau.setZero(rows, n);
  }
};

/// Which local inputs each row can depend on (structural sparsity): rows x n per block.
struct PointSparsity {
  using Mask = Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>;
  Mask q, qd, qdd, tau;
  /// Every row depends on every input of the blocks marked true.
  void fill(int rows, int n, bool dq, bool dqd, bool dqdd, bool dtau) {
    q = Mask::Constant(rows, n, dq);
    qd = Mask::Constant(rows, n, dqd);
    qdd = Mask::Constant(rows, n, dqdd);
    tau = Mask::Constant(rows, n, dtau);
  }
  bool needsTau() const { return tau.size() > 0 && tau.any(); }
};

}  // namespace spacetime
