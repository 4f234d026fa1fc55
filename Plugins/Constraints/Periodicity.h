#pragma once
#include "Core/Problem/Constraint.h"

namespace spacetime {

/// Chosen coordinates end as they start: q_i(tf) - q_i(t0) = offset_i and/or
/// q'_i(tf) - q'_i(t0) = 0 (a cyclic motion such as a gait; the offset lets a base advance by a
/// stride). A multi-point constraint over the start and end points; linear in the variables.
/// The generated guess advances each coordinate with an offset uniformly in time by whatever of
/// it the rest of the guess does not already cover (a torso walking at the average speed).
/// With `contact_forces`, each marker that a contact phase holds down at some time also ends
/// with the contact force it starts with (linear rows on the force variables,
/// forceContinuities()): a cycle whose ground forces repeat, so that a compliant sole's force
/// (ContactPhase's continuous_force) is continuous across the cycle's seam too. A marker
/// down at the start and not at the end starts with no force: the cycle starts at its touchdown.
class Periodicity : public MultiPointConstraint {
 public:
  std::string typeName() const override { return "Periodicity"; }
  Property<std::vector<std::string>> coordinates{this, "coordinates", {}, "Which coordinates.", Required::Yes};
  Property<bool> values{this, "values", true, "Constrain the values q(tf) - q(t0) = offset."};
  Property<bool> speeds{this, "speeds", false, "Constrain the speeds q'(tf) = q'(t0)."};
  Property<std::vector<double>> value_offsets{
      this, "value_offsets", {}, "q(tf) - q(t0) per coordinate (rad or m); empty: all 0."};
  Property<bool> contact_forces{
      this, "contact_forces", false,
      "Each ground contact's marker ends with the contact force it starts with (a cycle whose ground forces repeat)."};

  void initialize(const ProblemInfo& info) override;
  std::vector<TimePoint> times() const override;
  int numRows() const override;
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void evaluate(const std::vector<PointState>& points, Eigen::Ref<Eigen::VectorXd> values) const override;
  void jacobian(const std::vector<PointState>& points, std::vector<PointJacobian>& jacobians) const override;
  void sparsity(int numCoordinates, PointSparsity& sparsity) const override;
  std::string rowName(int row) const override;
  /// Adds to the guess of each coordinate with a nonzero offset the ramp s (offset - (q(1) - q(0)))
  /// over normalized time s: the guess then meets the value rows.
  void shapeGuess(const GuessContext& context, GuessMotion& motion) const override;
  /// With contact_forces: each ground contact's marker, its force at the end (from before) equal
  /// to its force at the start (from after), along the ground's tangents and up.
  std::vector<ForceContinuity> forceContinuities() const override;

 private:
  std::vector<int> indices_;
  std::vector<ForceContinuity> forceRows_;
};

}  // namespace spacetime
