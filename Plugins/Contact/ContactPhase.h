#pragma once
#include "Core/Problem/Constraint.h"

namespace spacetime {

/// Markers in contact with the ground plane y = 0 during a time interval (Witkin and Kass 1988's
/// Luxo stance phases), with the contact forces as unknowns.
///
/// During [start, end] each marker stays at its ground point: y = 0 and x (and z unless planar)
/// equal to the given ground point, or, when no ground points are given, a free point on the
/// plane held by zero tangential marker speed (no slip). A second marker on the same body gets
/// its height row only: with the first marker's rows it already fixes a rigid body in the plane,
/// and a tangential row more would repeat a constraint (a rank-deficient Jacobian). The contact force at each marker is an
/// unknown, piecewise linear in time over the interval (as the seed did), with a node at every
/// evaluation point in the interval (so the physical law there sees a free force, and no more
/// unknowns than it can use) or at `num_force_intervals` + 1 uniform nodes; it enters inverse dynamics through the marker Jacobian (tau = ... - J^T F). It is
/// unilateral (F_y >= 0) and inside the Coulomb friction cone |F_t| <= mu F_y, imposed at the
/// force nodes, which makes it hold at every time in between (a linear interpolation of points
/// inside a convex cone stays inside): exact in 2D (planar), a pyramid inside the cone in 3D.
/// Outside the interval the markers carry no force. Several phases make a contact schedule.
class ContactPhase : public Constraint {
 public:
  std::string typeName() const override { return "ContactPhase"; }
  Property<std::vector<std::string>> markers{this, "markers", {}, "Markers in contact.", Required::Yes};
  Property<std::vector<double>> time_interval{this, "time_interval", {0, 1}, "Start and end of the contact (s).",
                                              Required::Yes, 2};
  Property<std::vector<double>> ground_points{
      this, "ground_points", {}, "x z of each marker's ground point (m), 2 per marker; empty: free (no slip)."};
  Property<double> friction_coefficient{this, "friction_coefficient", 0.8, "Coulomb friction coefficient mu."};
  Property<int> num_force_intervals{
      this, "num_force_intervals", 0,
      "Pieces of the piecewise linear contact force; 0: a node at every evaluation point in the interval."};
  Property<bool> planar{this, "planar", true,
                        "Motion in the x-y plane: no force along z, no z rows, the cone exact in 2D."};

  void validate() const override;
  void initialize(const ProblemInfo& info) override;
  bool isPath() const override { return true; }
  bool appliesAt(double time) const override;
  int numRows() const override;
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const override;
  void jacobian(const PointState& point, PointJacobian& jacobian) const override;
  void sparsity(int numCoordinates, PointSparsity& sparsity) const override;
  std::string rowName(int row) const override;

  int numOwnVariables() const override;
  void ownVariableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  Eigen::VectorXd ownInitialGuess() const override;
  std::string ownVariableName(int i) const override;
  void ownLinearConstraints(SparseRows& A, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void markerForces(double time, std::vector<MarkerForceMap>& forces) const override;

  double startTime() const { return time_interval.get()[0]; }
  double endTime() const { return time_interval.get()[1]; }
  const std::vector<int>& markerIndices() const { return markerIndices_; }

 private:
  /// One row: a marker's height (axis 1) or its tangential position/speed along axis 0 or 2.
  struct Row {
    int marker;  // slot in markers
    int axis;
  };
  bool freeGroundPoints() const { return ground_points.get().empty(); }
  /// Index of force component `axis` of marker m at node j among the own variables.
  int numNodes() const { return static_cast<int>(nodes_.size()); }
  int forceIndex(int m, int node, int axis) const { return (m * numNodes() + node) * 3 + axis; }
  std::vector<double> nodes_;  // force node times (s)
  std::vector<int> markerIndices_;
  std::vector<Row> rows_;
  double weightPerMarker_ = 0;  // the guess: the model's weight shared by the markers
};

}  // namespace spacetime
