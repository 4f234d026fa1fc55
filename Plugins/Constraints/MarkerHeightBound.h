#pragma once
#include "Core/Problem/Constraint.h"

namespace spacetime {

/// Chosen markers at or above a height at every evaluation point in a time interval: a path
/// constraint such as a hurdle the head must clear in mid-flight (height >= min_height while the
/// lamp passes over it). A height is a marker's position along the model's up (Model::up(): minus
/// gravity). Its time interval is where the bound holds, not where forces may jump: it declares
/// no discontinuity times.
class MarkerHeightBound : public PathConstraint {
 public:
  std::string typeName() const override { return "MarkerHeightBound"; }
  Property<std::vector<std::string>> markers{this, "markers", {}, "Markers kept high.", Required::Yes};
  Property<std::vector<double>> time_interval{this, "time_interval", {0, 1}, "Start and end (s).", Required::Yes, 2};
  Property<double> min_height{this, "min_height", 0.0, "Lowest allowed height of each marker along up (m).", Required::Yes};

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
