#pragma once
#include "Core/Problem/Constraint.h"

namespace spacetime {

/// The magnitude of the generalized forces of chosen coordinates is at most `max_magnitude` at
/// every evaluation point: a jet of limited thrust that can point anywhere (the spacetime
/// particle's problem B). Written as sum_i tau_i^2 <= max^2, which is smooth.
class ForceMagnitudeLimit : public PathConstraint {
 public:
  std::string typeName() const override { return "ForceMagnitudeLimit"; }
  Property<std::vector<std::string>> coordinates{
      this, "coordinates", {}, "Coordinates whose forces form the vector; empty: every actuated one."};
  Property<double> max_magnitude{this, "max_magnitude", 1.0, "Largest magnitude (N or N m).", Required::Yes};

  void validate() const override;
  void initialize(const ProblemInfo& info) override;
  int numRows() const override { return 1; }
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const override;
  void jacobian(const PointState& point, PointJacobian& jacobian) const override;
  void sparsity(int numCoordinates, PointSparsity& sparsity) const override;
  std::string rowName(int) const override { return "squared force magnitude"; }

 private:
  std::vector<int> indices_;
};

}  // namespace spacetime
