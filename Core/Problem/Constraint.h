#pragma once
/// @file The kind that says what a motion must satisfy.
#include <Eigen/Dense>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "Core/Component/Component.h"
#include "Core/Problem/PointState.h"
#include "Core/Problem/ProblemInfo.h"
#include "Core/Problem/TrajectoryParameterization.h"

namespace spacetime {

/// A force a constraint applies at a marker, linear in the constraint's own variables y:
/// force (ground frame) = map * y, map being 3 x numOwnVariables().
struct MarkerForceMap {
  int marker = 0;
  Eigen::Matrix<double, 3, Eigen::Dynamic> map;
};

/// A marker's force at `before` (the limit from before it) equal to its force at `after` (the
/// limit from after it), along each of `directions`: the sum of every constraint's force on it
/// (ForceVariables::markerForces), so a force may be held continuous where one constraint's
/// variables hand it over to another's (before = after), or repeat over a cycle (before the end,
/// after the start).
struct ForceContinuity {
  int marker = 0;
  double before = 0, after = 0;  ///< seconds
  std::vector<Eigen::Vector3d> directions;
};

/// A value the generated initial guess should pass through (from pose constraints).
struct GuessHint {
  int coordinate;
  TimePoint time;
  double value;
};

class Constraint;
class Trajectory;

/// What a constraint's guess hooks see of the problem (Constraint::shapeGuess, fitOwnVariables).
struct GuessContext {
  const Model& model;
  double initialTime;  ///< seconds
  double finalTime;    ///< seconds: the fixed one, or the guess when it is free
  /// The parameterization's evaluation times in seconds, in its point order (at finalTime).
  std::vector<double> evaluationTimes;
  /// Each evaluation point's side (Side::Before or After at a phase boundary), in the same order.
  std::vector<Side> evaluationSides;
  /// Every constraint of the problem (companions included), in binding order.
  const std::vector<Constraint*>& constraints;
};

/// The coordinates q(s) the generated guess fits, over normalized time s in [0, 1].
using GuessMotion = std::function<Eigen::VectorXd(double s)>;

/// Variables a constraint adds to the decision vector (after the trajectory's and tf), with their
/// bounds, linear rows and guess, and the forces they apply at markers, linear in them (e.g.
/// contact forces). A constraint has them when its forceVariables() returns them.
class ForceVariables {
 public:
  virtual ~ForceVariables() = default;
  /// How many.
  virtual int numOwnVariables() const = 0;
  /// Their bounds (default: none).
  virtual void ownVariableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;
  /// Their values in the generated initial guess (default: zeros).
  virtual Eigen::VectorXd ownInitialGuess() const { return Eigen::VectorXd::Zero(numOwnVariables()); }
  /// Name of own variable i, for diagnostics (the problem puts the constraint's name before it).
  virtual std::string ownVariableName(int i) const { return "variable " + std::to_string(i); }
  /// Linear constraints lower <= A y <= upper on them (e.g. friction cones); default none.
  virtual void ownLinearConstraints(SparseRows& A, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;
  /// Forces applied at markers at `time` seconds on `side` of it (a force may jump at a phase
  /// boundary), linear in the own variables; they enter inverse dynamics at every point at that
  /// time and side (tau = ... - sum J^T F).
  virtual void markerForces(double time, Side side, std::vector<MarkerForceMap>& forces) const = 0;
  /// The group of the solution's columns of those forces, `<group>/<marker>/force_<x|y|z>`
  /// (SolutionColumns.h), written by the solution and read back by warm starts and the verifier.
  virtual std::string forceColumnGroup() const = 0;
  /// Fits the own variables, `ownVariables` (the generated guess on entry), to a trajectory's
  /// columns, e.g. a previous solution's force columns. Default: unchanged.
  virtual void fitOwnVariables(const GuessContext& context, const Trajectory& trajectory,
                               Eigen::VectorXd& ownVariables) const {}
  /// The Coulomb coefficient mu whose cone |F_t| <= mu F_n the forces stay in (the verdict checks
  /// it between the points); default infinite: no cone.
  virtual double frictionCoefficient() const { return std::numeric_limits<double>::infinity(); }
};

/// Rows lower <= c <= upper on the motion: what every kind of constraint shares. A constraint
/// is one of three kinds, each its own base class with its own evaluation contract:
/// PathConstraint (rows at every evaluation point where it applies), PointConstraint (rows at
/// each of its times) and MultiPointConstraint (rows once over all its times together). Only
/// those three derive from Constraint directly.
///
/// Defined once, bound by the problem to the points it applies at: its Jacobian's sparsity
/// follows from sparsity() and the parameterization's maps (the Drake way).
class Constraint : public ComponentOfKind<Constraint> {
 public:
  static constexpr const char* kKind = "Constraint";

  /// Resolves names against the model, checks properties. Throws InputError.
  virtual void initialize(const ProblemInfo& info) {}
  /// Rows (per point for a path or point constraint).
  virtual int numRows() const = 0;
  /// Bounds of the rows (the same at every point).
  virtual void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const = 0;
  /// Which inputs each row may depend on (at each of its points). Default: all of q, qd, qdd, tau.
  virtual void sparsity(int numCoordinates, PointSparsity& sparsity) const;
  /// Name of row r (for diagnostics), e.g. "q1 value".
  virtual std::string rowName(int row) const { return "row " + std::to_string(row); }
  /// Values the generated initial guess should pass through.
  virtual void guessHints(std::vector<GuessHint>& hints) const {}

  /// Times (s) at which the accelerations or forces this constraint brings may jump, such as a
  /// contact phase's touchdown and takeoff: the replay never integrates across one, and may
  /// restart there. Valid after initialize(); none by default.
  virtual std::vector<double> discontinuityTimes() const { return {}; }
  /// Markers whose height above the ground this constraint governs (contacts, non-penetration,
  /// height bounds): the soundness check reports their penetration. Valid after initialize();
  /// none by default.
  virtual std::vector<int> groundMarkers() const { return {}; }
  /// The markers this constraint holds on the ground (a contact phase's), with its interval:
  /// the next phase of a contact schedule learns from them which of its markers are already
  /// down (ProblemInfo::groundContacts). Valid after initialize(); none by default.
  virtual std::vector<GroundContact> groundContacts() const { return {}; }

  /// Constraints that come with this one and that the problem binds like any other (e.g. a
  /// contact phase's position and speed rows at its first instant, next to its acceleration rows
  /// at every point). Valid after initialize(); owned by this constraint; none by default.
  virtual std::vector<Constraint*> companions() const { return {}; }

  /// Its variables of its own and the forces they apply at markers (e.g. a contact phase's
  /// forces), or nullptr: none (the default). Valid after initialize(); owned by this constraint
  /// (usually the constraint itself, deriving from ForceVariables too).
  virtual const ForceVariables* forceVariables() const { return nullptr; }

  /// Where a marker's contact force must not jump (or must repeat): linear rows on the marker
  /// forces that the problem adds with this constraint's linear rows, over every constraint's
  /// force variables; a component of the force fixed by its bounds drops out, and a row left
  /// with nothing is not added. Valid after initialize(); none by default.
  virtual std::vector<ForceContinuity> forceContinuities() const { return {}; }

  /// The guess hook: reshapes the motion the generated guess fits, after the guess hints placed it (e.g. a
  /// contact schedule's flight arcs); called on every constraint in order. Default: unchanged.
  virtual void shapeGuess(const GuessContext& context, GuessMotion& motion) const {}

 private:
  // The kinds are the only direct bases, so every constraint is one of them.
  Constraint() = default;
  friend class SinglePointConstraint;
  friend class MultiPointConstraint;
};

/// Rows evaluated at one point at a time: the contract PathConstraint and PointConstraint share
/// (derive from one of those).
class SinglePointConstraint : public Constraint {
 public:
  /// The numRows() row values at `point`. Throws Error.
  virtual void evaluate(const PointState& point, Eigen::Ref<Eigen::VectorXd> values) const = 0;
  /// Derivatives of the rows w.r.t. the point's inputs. Default: central differences of
  /// evaluate() at this one point (only over inputs that sparsity() marks).
  virtual void jacobian(const PointState& point, PointJacobian& jacobian) const;
  /// Second derivatives of sum_r multipliers_r c_r w.r.t. the point's inputs stacked as
  /// (q, qd, qdd, tau): 4n x 4n. Default: central differences of jacobian().
  virtual void hessian(const PointState& point, const Eigen::VectorXd& multipliers, Eigen::MatrixXd& hessian) const;

 private:
  SinglePointConstraint() = default;
  friend class PathConstraint;
  friend class PointConstraint;
};

/// Rows at every evaluation point where appliesAt(time, side) (e.g. the physical law, a contact
/// during its interval). A plugin implements numRows(), bounds() and evaluate(point); the rest is
/// optional.
class PathConstraint : public SinglePointConstraint {
 public:
  /// Whether the rows apply at the evaluation point at `time` seconds on `side` of it: at a phase
  /// boundary two points share the time, the end of the phase before (Side::Before) and the start
  /// of the phase after (Side::After). Default: everywhere.
  virtual bool appliesAt(double time, Side side) const { return true; }
};

/// Rows at each of times() separately (e.g. a pose at t = 0). A plugin implements times(),
/// numRows(), bounds() and evaluate(point); the rest is optional.
class PointConstraint : public SinglePointConstraint {
 public:
  /// When the rows apply: each time gets its own point and its own numRows() rows.
  virtual std::vector<TimePoint> times() const = 0;
};

/// Rows once over all of times() together, seeing one PointState per time in times() order (e.g.
/// Periodicity: q(end) - q(start) = 0). A plugin implements times(), numRows(), bounds() and
/// evaluate(points); sparsity() applies to each point. No Hessian terms (exact when linear).
class MultiPointConstraint : public Constraint {
 public:
  /// The times its rows see together.
  virtual std::vector<TimePoint> times() const = 0;
  /// The numRows() row values at `points` (one per time, in times() order). Throws Error.
  virtual void evaluate(const std::vector<PointState>& points, Eigen::Ref<Eigen::VectorXd> values) const = 0;
  /// One PointJacobian per point. Default: central differences of evaluate() at each point.
  virtual void jacobian(const std::vector<PointState>& points, std::vector<PointJacobian>& jacobians) const;
};

}  // namespace spacetime
