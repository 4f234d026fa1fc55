#pragma once
#include "Core/Problem/Constraint.h"

namespace spacetime {

/// Bounds on the generalized forces of chosen coordinates at every evaluation point:
/// lower_i <= tau_i <= upper_i (actuator saturation; e.g. |F| <= 50 N gives the bang-bang
/// minimum-time motion). By default the bounds are the coordinate's CoordinateActuator limits,
/// min_control * optimal_force and max_control * optimal_force (OpenSim's tau = optimal_force *
/// control), where finite. One row per coordinate with at least one finite bound (no finite
/// bound at all is an InputError: the constraint would do nothing). Linear in tau.
///
/// Properties:
/// - `coordinates`: which coordinates (names or paths); empty: every actuated one.
/// - `lower`, `upper`: bounds (N or N m), one per coordinate each; empty: from the actuator
///   (a side may be -inf / inf; a coordinate without actuator then needs them given).
class GeneralizedForceBounds : public PathConstraint {
 public:
  std::string typeName() const override { return "GeneralizedForceBounds"; }
  Property<std::vector<std::string>> coordinates{
      this, "coordinates", {}, "Coordinates whose generalized force is bounded; empty: every actuated one."};
  Property<std::vector<double>> lower{
      this, "lower", {}, "Lower bound per coordinate (N or N m); empty: min_control * optimal_force."};
  Property<std::vector<double>> upper{
      this, "upper", {}, "Upper bound per coordinate (N or N m); empty: max_control * optimal_force."};

  void initialize(const ProblemInfo& info) override;
  int numRows() const override { return static_cast<int>(rows_.size()); }
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const override;
  void jacobian(const PointState& point, PointJacobian& jacobian) const override;
  /// Zero: linear in tau.
  void hessian(const PointState& point, const Eigen::VectorXd& multipliers, Eigen::MatrixXd& hessian) const override;
  void sparsity(int numCoordinates, PointSparsity& sparsity) const override;
  std::string rowName(int row) const override;

 private:
  struct Row {
    int coordinate;
    double lower, upper;
    std::string name;
  };
  std::vector<Row> rows_;
};

}  // namespace spacetime
