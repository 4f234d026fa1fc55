#pragma once
/// @file The spacetime transcription: motion parameters -> a sparse nonlinear program.
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "Core/Common/WorkerPool.h"
#include "Core/Model/Model.h"
#include "Core/Problem/Constraint.h"
#include "Core/Problem/NonlinearProgram.h"
#include "Core/Problem/Objective.h"
#include "Core/Problem/TrajectoryParameterization.h"
#include "Core/Trajectory/Trajectory.h"

namespace spacetime {

/// Spacetime constraints (Witkin & Kass 1988, "Spacetime Constraints", SIGGRAPH): the motion
/// q(t) on [t0, tf] is the unknown, represented by a TrajectoryParameterization; the
/// generalized forces it needs come from inverse dynamics, tau = M(q) q'' + C(q, q') - G(q);
/// objectives are integrals of functions of (q, q', q'', tau) and constraints hold at every
/// evaluation point (path) or at given times.
///
/// Variables: the parameterization's, then tf when the final time is free. Because q, q', q''
/// are constant linear maps of the variables (scaled by 1/(tf - t0)^k), every derivative is the
/// chain rule of one point's local derivatives: d tau / d q'' = M(q) exactly (Simbody calcM),
/// d tau / d q and d tau / d q' by central differences of that point's inverse dynamics alone.
/// The Jacobian's sparsity is structural: each constraint row touches only the variables of
/// the point it is bound to, and only the inputs its sparsity() names.
class SpacetimeProblem : public NonlinearProgram {
 public:
  struct TimeSettings {
    double initialTime = 0;
    double finalTime = 1;       ///< fixed final time, or the guess when free
    bool freeFinalTime = false;
    double finalTimeLower = 0;  ///< bounds when free
    double finalTimeUpper = 0;
  };

  /// Binds the components to the model and the parameterization's points; the components must
  /// outlive the problem. Calls initialize() on each. Throws InputError for inconsistent input
  /// (unknown coordinates, a time outside the interval, ...).
  SpacetimeProblem(const Model& model, TrajectoryParameterization& parameterization,
                   std::vector<Objective*> objectives, std::vector<Constraint*> constraints,
                   TimeSettings times);
  ~SpacetimeProblem() override;

  // NonlinearProgram
  int numVariables() const override { return numVariables_; }
  int numConstraints() const override { return numConstraints_; }
  void variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  Eigen::VectorXd initialGuess() const override { return initialGuess_; }
  double objective(const Eigen::VectorXd& x) override;
  void objectiveGradient(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) override;
  void constraints(const Eigen::VectorXd& x, Eigen::VectorXd& values) override;
  void jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const override;
  void jacobianValues(const Eigen::VectorXd& x, Eigen::VectorXd& values) override;
  /// The Hessian of the Lagrangian, per point: the local second derivatives of every term
  /// w.r.t. (q, q', q'', tau), chained through inverse dynamics' first derivatives and the
  /// parameterization's maps. By default (GaussNewton) it leaves out the curvature of inverse
  /// dynamics itself: exact when inverse dynamics is linear in the motion (particles, sliders).
  /// A free final time's row and column are central differences of the Lagrangian's gradient in
  /// tf alone (one variable, never the whole vector). With HessianKind::Exact it adds, per point, the curvature of inverse dynamics weighted by
  /// the multipliers of everything that depends on tau there (forward differences in q of the
  /// analytic gradient of that one point's mu^T tau(q, q', q'', F): dynamicsCurvature).
  bool hasHessian() const override { return true; }
  void setHessianKind(HessianKind kind) override { hessianKind_ = kind; }
  void hessianStructure(std::vector<int>& rows, std::vector<int>& cols) const override;
  void hessianValues(const Eigen::VectorXd& x, double objectiveFactor, const Eigen::VectorXd& multipliers,
                     Eigen::VectorXd& values) override;
  std::string constraintName(int row) const override;
  std::string variableName(int i) const override;

  /// Replaces the initial guess.
  void setInitialGuess(const Eigen::VectorXd& x);
  /// The guess the tool makes by itself: each coordinate interpolated linearly in time between
  /// the values pose constraints give it (its default value where none do), then fitted. With
  /// contact phases, unactuated coordinates (a floating base) change only during flight (the
  /// times no constraint applies a marker force between two that do), and the one that moves a
  /// contact marker straight up follows a free-fall arc there; contact forces start at the
  /// model's weight shared by the markers.
  Eigen::VectorXd generateInitialGuess() const;
  /// A guess fitted to a trajectory with columns `<coordinate path>/value` (missing ones keep
  /// the generated guess), and the constraints' own variables (contact forces) to its
  /// `/contactset/<constraint>/<marker>/force_<axis>` columns where it has them (a previous
  /// solution: warm starts, mesh continuation). Throws Error when no coordinate column matches.
  Eigen::VectorXd guessFromTrajectory(const Trajectory& trajectory) const;

  /// The final time at x.
  double finalTime(const Eigen::VectorXd& x) const;
  /// The motion at the parameterization's output times: per coordinate `<path>/value`,
  /// `/speed`, `/accel`, `/generalized_force`, `/forceset/<actuator>` (the actuator's control,
  /// tau / optimal_force), and the contact forces (contactForceLabel(), zero outside their phase).
  Trajectory solution(const Eigen::VectorXd& x);
  /// The motion at any time t in [t0, tf(x)] (clamped): q, q', q'' from the parameterization's
  /// maps at s = (t - t0) / (tf - t0), the constraints' marker forces (contactForcesAt) and tau by
  /// inverse dynamics with them, computed exactly as solution() computes its rows (the
  /// ForwardDynamicsVerifier replays it between the output times; keep the two in step).
  void motionAt(const Eigen::VectorXd& x, double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd,
                Eigen::VectorXd& tau, std::vector<MarkerForce>& forces);
  /// A force a constraint applies at a marker (ground frame, N).
  struct ContactForce {
    int constraint;  ///< index into the constraints given to the constructor
    int marker;
    Eigen::Vector3d force;
  };
  /// The forces every constraint applies at markers at `time` seconds, at x.
  std::vector<ContactForce> contactForcesAt(const Eigen::VectorXd& x, double time) const;

  /// Each objective's weighted value at x, by component name.
  std::vector<std::pair<std::string, double>> objectiveBreakdown(const Eigen::VectorXd& x);

  int numEvaluationPoints() const { return numEvaluationPoints_; }
  /// Threads that evaluate inverse dynamics at the points (each with its own ModelData).
  /// 0: one per hardware core. Results are identical for any count: each point is computed
  /// alone and every sum runs in point order on the calling thread.
  void setNumThreads(int numThreads);
  int numThreads() const { return static_cast<int>(threadData_.size()); }
  /// The evaluation threads (nullptr with one thread), for the solver's linear algebra.
  WorkerPool* threads() override { return workers_.get(); }

 private:
  /// Least squares of the constraints' own variables to a trajectory's contact force columns.
  void fitOwnVariables(const Trajectory& trajectory, Eigen::VectorXd& x) const;
  struct Point;
  struct PointValues;
  struct Binding;
  struct JointBinding;
  struct AdjacentPair;
  struct PointHessian;
  struct PairHessian;

  void evaluate(const Eigen::VectorXd& x, bool derivatives);
  void evaluatePoint(int p, const Eigen::VectorXd& x, bool derivatives, ModelData& data);
  double pointTime(double s, double duration) const;
  double duration(const Eigen::VectorXd& x) const;
  double toNormalized(const TimePoint& time, const Component& owner) const;
  /// The columns of a term's rows at a point (rows x cols), and their derivative in tf.
  struct Chained {
    Eigen::MatrixXd columns;
    Eigen::VectorXd finalTime;
    Eigen::MatrixXd eq, eqd, eqdd;  // scratch: the rows' derivatives in (q, q', q'') through tau
  };
  /// Into `out` (whose storage is reused: no allocation once the sizes are known).
  void chainRule(const Point& p, const PointValues& v, const PointJacobian& J, double duration, Chained& out) const;
  /// A term's local derivatives at a point and their chain to the columns, kept between calls.
  struct PointGradient {
    PointJacobian gradient;
    Chained chained;
    double integrand = 0;
  };
  /// d(q, q', q'', tau) / d x[cols] at a point: 4n x cols, into G.
  void inputsByColumns(const Point& p, const PointValues& v, double duration, Eigen::MatrixXd& G) const;
  void attachMarkerForces();
  /// Flight intervals (between contact phases) and the vertical floating coordinate, for the guess.
  struct Flight {
    std::vector<std::pair<double, double>> gaps;
    int vertical = -1;
    double start = 0, end = 1;
    double progress(double t) const;
  };
  Flight findFlight() const;
  void assembleLinearConstraints();
  JointBinding bindJointly(Constraint* c, const std::vector<int>& pointIndices, const PointSparsity& sparsity,
                           int firstRow) const;
  std::vector<PointState> jointStates(const JointBinding& binding, double duration) const;
  /// Each objective's weighted value at x, in objectives_ order.
  std::vector<double> objectiveTerms(const Eigen::VectorXd& x);

  const Model& model_;
  TrajectoryParameterization& parameterization_;
  std::vector<Objective*> objectives_;
  std::vector<Constraint*> constraints_;
  TimeSettings times_;
  int n_ = 0;                 // coordinates
  int numTrajectoryVariables_ = 0;
  std::vector<int> ownFirst_;        // per constraint: its first own variable
  std::vector<int> ownLinearFirst_;  // per constraint: its first row among the linear rows
  int numVariables_ = 0;
  int numConstraints_ = 0;
  int numJacobianEntries_ = 0;
  int numPointJacobianEntries_ = 0;  // the bindings' entries, first in the Jacobian
  int numEvaluationPoints_ = 0;
  std::vector<Point> points_;
  std::vector<Binding> bindings_;
  std::vector<std::vector<int>> bindingsAtPoint_;  // per point, its bindings_ (in order)
  std::vector<JointBinding> jointBindings_;
  std::vector<AdjacentPair> pairs_;  // adjacent evaluation points, when an objective has pair terms
  SparseRows linearA_;
  Eigen::VectorXd linearLower_, linearUpper_;
  int linearFirstRow_ = 0;
  Eigen::VectorXd initialGuess_;
  // Hessian structure: lower-triangle entries, and per point the entry of each local pair.
  std::vector<int> hessianRows_, hessianCols_;
  std::vector<std::vector<int>> hessianIndex_;
  HessianKind hessianKind_ = HessianKind::GaussNewton;
  std::vector<int> finalTimeHessianIndex_;  // entry (tf, j) for j = 0..tf
  /// The curvature of mu^T tau at point p (mu = w.mu): w.curvature = d^2 / dz^2 over
  /// z = (q, q', q'') (3n x 3n) and, with contact forces, w.cross = d^2 / dq d x[cols] through them
  /// (n x cols; empty without). Forward differences in q of Model::inverseDynamicsGradient
  /// (analytic, reverse mode) and Model::inverseDynamicsVelocityCurvature for the q'-q' block: O(n^2) per
  /// point. Exact in q'' and F, where tau is linear.
  void dynamicsCurvature(int p, PointHessian& w, ModelData& data) const;
  /// Runs work(i, data) for i in [0, count) on numThreads() threads, contiguous blocks each,
  /// each thread with its own ModelData. Rethrows the first failure.
  void forEachPoint(int count, const std::function<void(int, ModelData&)>& work);

  // Evaluation cache: one x at a time.
  std::vector<PointValues> values_;
  Eigen::VectorXd cachedX_;
  bool cacheValid_ = false;
  bool cacheHasDerivatives_ = false;
  std::unique_ptr<ModelData> data_;                       // for terms, on the calling thread
  std::vector<std::unique_ptr<ModelData>> threadData_;    // one per evaluation thread
  // hessianValues' workspaces, per point, per binding (its multipliers) and per adjacent pair.
  std::vector<PointHessian> pointHessians_;
  std::vector<Eigen::VectorXd> bindingMultipliers_;
  std::vector<PairHessian> pairHessians_;
  // objectiveGradient's workspaces per evaluation point; jacobianValues' (and hessianValues' for
  // the constraints' weight on tau) per binding.
  std::vector<PointGradient> pointGradients_;
  std::vector<PointGradient> bindingJacobians_;
  std::unique_ptr<WorkerPool> workers_;  // threadData_.size() threads, the caller's included (last: stopped first)
};

/// The solution column of a contact force component: `/contactset/<constraint>/<marker>/force_<axis>`
/// (axis x, y or z; ground frame, N).
std::string contactForceLabel(const std::string& constraint, const std::string& marker, const std::string& axis);

}  // namespace spacetime
