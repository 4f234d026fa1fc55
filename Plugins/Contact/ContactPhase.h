#pragma once
#include <memory>

#include "Core/Problem/Constraint.h"
#include "Plugins/Contact/ContactTouchdown.h"

namespace spacetime {

/// Markers in contact with the ground plane during a time interval (Witkin and Kass 1988's Luxo
/// stance phases), with the contact forces as unknowns. The ground is the plane through the origin
/// normal to the model's up (Model::up(): minus gravity); "height" is a marker's position along
/// up, and the tangents are those of groundFrame() (x and z for a y-up model, x and y for z-up).
///
/// Kinematics, as in index reduction of a differential-algebraic system (Hairer and Wanner 1996,
/// "Solving Ordinary Differential Equations II", sec. VII.1; the acceleration-level contact of
/// Posa, Kuindersma and Tedrake 2016, "Optimization and stabilization of trajectories for
/// constrained dynamical systems", ICRA): during [start, end] each marker's acceleration is zero
/// at every evaluation point, and at the first instant (a companion point constraint,
/// ContactTouchdown) its position is on the ground (height 0, and along the tangents at the given
/// ground point if any) and its velocity zero. Why not the position rows at every point: with collocation, a
/// marker pinned only at the nodes and midpoints may still oscillate between them, its velocity
/// and acceleration zigzagging, and the physical law then sees accelerations that no ground contact
/// gives (a forward replay of such a solution drifts by centimetres). The acceleration rows make
/// the marker's motion exactly the collocation's integral of zero, so it stays put to the
/// transcription's accuracy (O(h^4) for Hermite-Simpson). A second marker on the same body gets
/// the height rows only: with the first marker's rows they already fix a rigid body in the plane,
/// and a tangential row more would repeat a constraint (a rank-deficient Jacobian). Without ground
/// points the contact point is free on the plane (found by the optimizer) and no slip holds through
/// the zero velocity and acceleration. Don't also pose the coordinates the contact fixes (e.g. a
/// PoseAtTime of a base's height and angle at the contact's start): the rows would repeat.
///
/// Forces: the contact force at each marker is an unknown with a node at every evaluation point in
/// the interval (so the physical law there sees a free force, and no more unknowns than it can
/// use). Between the points it varies as the parameterization's accelerations do
/// (TrajectoryParameterization::pointInterpolation(): quadratic per interval under
/// Hermite-Simpson, linear under trapezoidal collocation), so the law, which holds at the points,
/// holds between them to the scheme's order (Posa, Kuindersma and Tedrake 2016 on constraint
/// forces under Hermite-Simpson). With `num_force_intervals` > 0 the force is instead piecewise
/// linear on that many uniform pieces (the law then holds at the points only). It enters inverse
/// dynamics through the marker Jacobian (tau = ... - J^T F). It is unilateral (F_n >= 0, F_n its
/// component along up) and inside the Coulomb friction cone |F_t| <= mu F_n, imposed at the force
/// nodes and at the interpolation's control points between them
/// (TrajectoryParameterization::interpolationControlPoints(): a curve stays in the convex hull of
/// its Bernstein points), so at every time: exact in 2D (planar), a pyramid inside the cone in 3D. Outside the interval the markers
/// carry no force. Several phases make a contact schedule; its touchdowns and takeoffs are the
/// mesh's phase boundaries (discontinuityTimes()), where the accelerations and the force may jump.
/// A marker may stay down from one phase into the next that starts as it ends (heel, then heel and
/// toe, then toe: a rolling foot); it then gets no touchdown rows in the later phase
/// (ProblemInfo::groundContacts). Two phases that hold markers of one body at the same time are
/// refused (an InputError): the body would be held twice. With `zero_force_at_transitions` a marker's force is zero where
/// it touches down or lifts off inside the problem's time range (a soft, impact-free touchdown and
/// takeoff); a marker that stays down across a phase boundary (the heel from the heel strike into
/// the flat foot) is free there, as it neither lands nor leaves.
///
/// Two options model a compliant sole, whose force is continuous in time (a heel pad's force
/// grows with its compression): `continuous_force` keeps each marker's force from jumping inside
/// the phase, where another phase's boundary splits the mesh (one node serves both sides), and
/// where a marker stays down from the phase before (a row the problem adds across the two
/// constraints' variables, Constraint::forceContinuities()); `max_force_rate` bounds the
/// change of each marker's normal force between consecutive nodes by that rate times their
/// distance in time. With `zero_force_at_transitions` too, a foot's load then rises from zero at
/// touchdown and falls to zero at takeoff at a bounded rate, as a measured ground reaction force
/// does; without them rigid contact lets it move at once.
class ContactPhase : public PathConstraint, public ForceVariables {
 public:
  std::string typeName() const override { return "ContactPhase"; }
  Property<std::vector<std::string>> markers{this, "markers", {}, "Markers in contact.", Required::Yes};
  Property<std::vector<double>> time_interval{this, "time_interval", {0, 1}, "Start and end of the contact (s).",
                                              Required::Yes, 2};
  Property<std::vector<double>> ground_points{
      this, "ground_points", {}, "Each marker's ground point along the ground's two tangents (m; x z for a y-up model, x y "
      "for z-up), 2 per marker; empty: free (no slip)."};
  Property<double> friction_coefficient{this, "friction_coefficient", 0.8, "Coulomb friction coefficient mu."};
  Property<int> num_force_intervals{
      this, "num_force_intervals", 0,
      "Pieces of the piecewise linear contact force; 0: a node at every evaluation point in the interval."};
  Property<bool> zero_force_at_transitions{
      this, "zero_force_at_transitions", false,
      "Zero force where a marker touches down or lifts off inside the problem's time range (not where it stays "
      "down from the phase before or into the next)."};
  Property<bool> continuous_force{
      this, "continuous_force", false,
      "Each marker's force continuous inside the phase, also where another phase's boundary splits the mesh, and "
      "from the phase before where the marker stays down (a compliant sole's force does not jump); false: it may "
      "jump there, as rigid contact allows."};
  Property<double> max_force_rate{
      this, "max_force_rate", 0,
      "Largest rate of change of each marker's normal force between its nodes (N/s); 0: unbounded."};
  Property<bool> planar{this, "planar", true,
                        "Motion in the plane of up and the first tangent (x-y for a y-up model, x-z for z-up): no "
                        "force along the second tangent, no rows along it, the cone exact in 2D."};

  void validate() const override;
  void initialize(const ProblemInfo& info) override;
  /// During [start, end]; at a touchdown inside the problem not from before, at a takeoff not
  /// from after.
  bool appliesAt(double time, Side side) const override;
  int numRows() const override;
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const override;
  void jacobian(const PointState& point, PointJacobian& jacobian) const override;
  void hessian(const PointState& point, const Eigen::VectorXd& multipliers, Eigen::MatrixXd& hessian) const override;
  void sparsity(int numCoordinates, PointSparsity& sparsity) const override;
  std::string rowName(int row) const override;
  std::vector<Constraint*> companions() const override;
  /// Its start and end: the contact forces switch on and off there.
  std::vector<double> discontinuityTimes() const override { return {startTime(), endTime()}; }
  std::vector<int> groundMarkers() const override { return markerIndices_; }
  /// Its markers during its interval.
  std::vector<GroundContact> groundContacts() const override;
  /// With ground points: the unactuated coordinates (a floating base) that put the markers there,
  /// at the phase's start and end.
  void guessHints(std::vector<GuessHint>& hints) const override;

  /// Its contact forces: itself.
  const ForceVariables* forceVariables() const override { return this; }
  double frictionCoefficient() const override { return friction_coefficient; }
  int numOwnVariables() const override;
  void ownVariableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  Eigen::VectorXd ownInitialGuess() const override;
  std::string ownVariableName(int i) const override;
  void ownLinearConstraints(SparseRows& A, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void markerForces(double time, Side side, std::vector<MarkerForceMap>& forces) const override;
  /// With continuous_force: each marker already down from the phase that ends as this one starts
  /// keeps its force across that boundary.
  std::vector<ForceContinuity> forceContinuities() const override;
  /// "/contactset/<its name>": its force columns are `/contactset/<name>/<marker>/force_<axis>`.
  std::string forceColumnGroup() const override { return "/contactset/" + name(); }
  /// The schedule's flight arcs (ContactGuess.h), by the problem's first contact phase only: the
  /// flight lies between phases, not in one.
  void shapeGuess(const GuessContext& context, GuessMotion& motion) const override;
  /// Its forces fitted to the trajectory's force columns (ContactGuess.h).
  void fitOwnVariables(const GuessContext& context, const Trajectory& trajectory,
                       Eigen::VectorXd& ownVariables) const override;

  double startTime() const { return time_interval.get()[0]; }
  double endTime() const { return time_interval.get()[1]; }

 private:
  bool freeGroundPoints() const { return ground_points.get().empty(); }
  /// Throws the InputError of `markers` when another phase holds another marker of one of this
  /// phase's bodies at the same time.
  void refuseAnotherPhaseOnTheSameBody(const ProblemInfo& info) const;
  /// True when another phase holds `marker` on the ground until this one starts.
  bool alreadyDown(const ProblemInfo& info, int marker) const;
  /// Whether a phase that starts as this one ends holds `marker` after it (the heel strike's
  /// heel, which the flat foot holds on).
  bool staysDown(const ProblemInfo& info, int marker) const;
  /// Whether another ground contact of `marker` meets `boundary` from before it (fromBefore: it
  /// ends there, having started earlier) or from after it (it starts there and ends later).
  static bool heldAcross(const ProblemInfo& info, int marker, double boundary, bool fromBefore);
  /// Index of force component `axis` of marker m at node j among the own variables.
  int numNodes() const { return static_cast<int>(nodes_.size()); }
  int forceIndex(int m, int node, int axis) const { return (m * numNodes() + node) * 3 + axis; }
  void placeForceNodes(const ProblemInfo& info);
  /// The force nodes' weights in the force at `time` on `side`.
  std::vector<std::pair<int, double>> nodeWeights(double time, Side side) const;
  std::vector<double> nodes_;      // force node times (s)
  // With a node per evaluation point: each point in the phase and its node, by point ascending
  // (under continuous_force the two points at another phase's boundary share one).
  std::vector<std::pair<int, int>> pointNodes_;
  /// The node of evaluation point `point`, or -1 outside the phase.
  int nodeOfPoint(int point) const;
  // With a node per evaluation point: the force varies between them as the accelerations do.
  std::function<std::vector<std::pair<int, double>>(double, Side)> interpolation_;
  double initialTime_ = 0, finalTime_ = 0;
  // The interpolation's control points between the nodes, as weights over nodes.
  std::vector<std::vector<std::pair<int, double>>> controlPoints_;
  std::vector<int> markerIndices_;
  std::vector<ContactRow> rows_;
  Eigen::Matrix3d frame_ = Eigen::Matrix3d::Identity();  // the ground frame (groundFrame()) of the model's up
  std::unique_ptr<ContactTouchdown> touchdown_;
  std::vector<GuessHint> hints_;
  // Per marker, with zero_force_at_transitions: its force is zero at the phase's start (a
  // touchdown inside the problem, not a marker already down) and at its end (a takeoff inside the
  // problem, not a marker that stays down into the next phase).
  std::vector<char> zeroAtStart_, zeroAtEnd_;
  std::vector<char> downBefore_;  // per marker: held by the phase that ends as this one starts
  void placeOnGroundPoints(const Model& model);
  double weightPerMarker_ = 0;  // the guess: the model's weight shared by the markers
};

}  // namespace spacetime
