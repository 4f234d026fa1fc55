#pragma once
#include <string>
#include <vector>

#include "Core/Problem/Constraint.h"

namespace spacetime {

/// One kinematic row of a contact: marker `marker` (index into the model's markers; `name` for
/// diagnostics) along axis `axis` of the ground frame (groundFrame(): 0 the first tangent, 1 up
/// the height, 2 the second tangent), `direction` that axis in ground, and where it must be along
/// it (`target`: the ground point's coordinate, 0 for the height) unless `free` (a tangential axis
/// with no ground point given).
struct ContactRow {
  int marker = 0;
  std::string name;
  int axis = 1;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitY();
  double target = 0;
  bool free = false;
};

/// The first instant of a ContactPhase: each contact row's marker on the ground (its position
/// along the axis at the target, unless free) and at rest (its velocity along the axis zero).
/// With the phase's zero acceleration at every point after it, the marker then stays where it
/// touched down. Made and owned by ContactPhase (ContactPhase::companions()), not by a setup.
class ContactTouchdown : public PointConstraint {
 public:
  /// `phase` names the owning phase in diagnostics; `time` is its start (s).
  ContactTouchdown(const std::string& phase, double time, std::vector<ContactRow> rows);
  std::string typeName() const override { return "ContactPhase"; }

  std::vector<TimePoint> times() const override;
  int numRows() const override { return static_cast<int>(positionRows_.size() + rows_.size()); }
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const override;
  void jacobian(const PointState& point, PointJacobian& jacobian) const override;
  /// In closed form (Model::markerPositionHessian), differences only of that in q.
  void hessian(const PointState& point, const Eigen::VectorXd& multipliers, Eigen::MatrixXd& hessian) const override;
  void sparsity(int numCoordinates, PointSparsity& sparsity) const override;
  std::string rowName(int row) const override;

 private:
  double time_;
  std::vector<ContactRow> rows_;    // velocity rows, one per contact row
  std::vector<int> positionRows_;   // contact rows that also get a position row (not free)
};

}  // namespace spacetime
