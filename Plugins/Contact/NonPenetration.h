#pragma once
#include "Core/Problem/Constraint.h"

namespace spacetime {

/// Chosen markers stay on or above the ground plane (height >= 0, the height a marker's position
/// along the model's up, Model::up(): minus gravity) at every evaluation point outside the given
/// contact phases (during them the phase itself holds the marker on the ground).
/// The rows hold at the evaluation points only: a marker that skims the ground at two
/// neighbouring points may dip below it between them (the physical soundness check of the
/// solution samples that). `clearance` keeps such a marker that much above the ground at the
/// points instead (height >= clearance), a margin for the motion between them.
class NonPenetration : public PathConstraint {
 public:
  std::string typeName() const override { return "NonPenetration"; }
  Property<std::vector<std::string>> markers{this, "markers", {}, "Markers kept above the ground.", Required::Yes};
  Property<std::vector<double>> except_intervals{
      this, "except_intervals", {}, "Start and end times (s) of intervals to leave out, 2 numbers each."};
  Property<double> clearance{this, "clearance", 0.0,
                             "Lowest allowed height (m) at the evaluation points, at least 0."};
  void validate() const override;

  void initialize(const ProblemInfo& info) override;
  bool appliesAt(double time, Side side) const override;
  std::vector<int> groundMarkers() const override { return markerIndices_; }
  int numRows() const override { return static_cast<int>(markers.get().size()); }
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const override;
  void jacobian(const PointState& point, PointJacobian& jacobian) const override;
  /// In closed form (Model::markerPositionHessian), not by differences of jacobian().
  void hessian(const PointState& point, const Eigen::VectorXd& multipliers, Eigen::MatrixXd& hessian) const override;
  void sparsity(int numCoordinates, PointSparsity& sparsity) const override;
  std::string rowName(int row) const override { return markers.get().at(row) + " height"; }

 private:
  std::vector<int> markerIndices_;
};

}  // namespace spacetime
