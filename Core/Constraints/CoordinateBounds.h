#pragma once
#include "Core/Problem/Constraint.h"

namespace spacetime {

/// Coordinate values (and optionally speeds) within bounds at every evaluation point:
/// lower_i <= q_i <= upper_i and speed_lower_i <= q'_i <= speed_upper_i. By default the value
/// bounds are the model's coordinate ranges (the .osim Coordinate's `range`), so a setup can
/// keep a motion inside the joint limits by naming nothing. Linear in the motion.
///
/// One row per coordinate and kind (value, speed) that has at least one finite bound;
/// coordinates with both bounds infinite are skipped (a side may be -inf / inf). Like every path
/// constraint it applies at the parameterization's evaluation points (for PiecewiseLinear the
/// interior nodes): bound the ends with PoseAtTime where that matters.
///
/// Properties:
/// - `coordinates`: which coordinates (names or paths); empty: every coordinate of the model.
/// - `lower`, `upper`: value bounds (rad or m), one per coordinate each; empty: the model's
///   range (rangeMin / rangeMax).
/// - `speed_lower`, `speed_upper`: speed bounds (rad/s or m/s), one per coordinate each; empty:
///   no bound on that side (both empty: no speed rows).
class CoordinateBounds : public PathConstraint {
 public:
  std::string typeName() const override { return "CoordinateBounds"; }
  Property<std::vector<std::string>> coordinates{
      this, "coordinates", {}, "Coordinates to bound; empty: every coordinate of the model."};
  Property<std::vector<double>> lower{this, "lower", {},
                                      "Lower value bound per coordinate (rad or m); empty: the model's range."};
  Property<std::vector<double>> upper{this, "upper", {},
                                      "Upper value bound per coordinate (rad or m); empty: the model's range."};
  Property<std::vector<double>> speed_lower{this, "speed_lower", {},
                                            "Lower speed bound per coordinate (rad/s or m/s); empty: none."};
  Property<std::vector<double>> speed_upper{this, "speed_upper", {},
                                            "Upper speed bound per coordinate (rad/s or m/s); empty: none."};

  void initialize(const ProblemInfo& info) override;
  int numRows() const override { return static_cast<int>(rows_.size()); }
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const override;
  void jacobian(const PointState& point, PointJacobian& jacobian) const override;
  /// Zero: linear.
  void hessian(const PointState& point, const Eigen::VectorXd& multipliers, Eigen::MatrixXd& hessian) const override;
  void sparsity(int numCoordinates, PointSparsity& sparsity) const override;
  std::string rowName(int row) const override;

 private:
  struct Row {
    int coordinate;
    bool speed;
    double lower, upper;
    std::string name;
  };
  std::vector<Row> rows_;
};

}  // namespace spacetime
