#pragma once
#include "Core/Problem/Constraint.h"

namespace spacetime {

/// The physical law for a model with passive coordinates: tau_i = 0 at every evaluation point
/// for every coordinate that no actuator drives (a floating base, a free joint, a passive
/// hinge). Actuated coordinates may take any tau; this says the others must move by gravity,
/// inertia and (later) contact alone (Witkin and Kass 1988, section 2: f = 0 where nothing
/// pushes). One row per unactuated coordinate, in coordinate order; each depends only on its
/// own tau_i (linear in tau). A model with no unactuated coordinate gives zero rows.
///
/// Properties: none (besides `name`).
class UnactuatedDynamics : public PathConstraint {
 public:
  std::string typeName() const override { return "UnactuatedDynamics"; }

  void initialize(const ProblemInfo& info) override;
  int numRows() const override { return static_cast<int>(indices_.size()); }
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const override;
  void jacobian(const PointState& point, PointJacobian& jacobian) const override;
  /// Zero: linear in tau.
  void hessian(const PointState& point, const Eigen::VectorXd& multipliers, Eigen::MatrixXd& hessian) const override;
  void sparsity(int numCoordinates, PointSparsity& sparsity) const override;
  std::string rowName(int row) const override;

 private:
  std::vector<int> indices_;
  std::vector<std::string> names_;
};

}  // namespace spacetime
