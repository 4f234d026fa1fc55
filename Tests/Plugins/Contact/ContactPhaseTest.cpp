// ContactPhase: markers held on the ground with unknown unilateral forces inside the friction cone.
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "Core/Model/Model.h"
#include "Core/Problem/SpacetimeProblem.h"
#include "Core/Constraints/CoordinateBounds.h"
#include "Plugins/Constraints/PoseAtTime.h"
#include "Core/Constraints/UnactuatedDynamics.h"
#include "Plugins/Contact/ContactPhase.h"
#include "Plugins/Contact/NonPenetration.h"
#include "Plugins/Objectives/Effort.h"
#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"
#include "Plugins/Parameterizations/PiecewiseLinear.h"
#include "Plugins/Solvers/IpoptSolver.h"
#include "Tests/Support/HessianChecks.h"
#include "Tests/Support/ProblemRows.h"
#include "Tests/Plugins/TermTestSupport.h"

namespace spacetime {
namespace {

using test::modelPath;

/// Heel and toe held at x = heelX and heelX + 0.2 during [start, end].
void stanceWithFourForceIntervals(ContactPhase& c, double start, double end, double heelX) {
  c.markers = std::vector<std::string>{"heel", "toe"};
  c.time_interval = std::vector<double>{start, end};
  c.ground_points = std::vector<double>{heelX, 0, heelX + 0.2, 0};
  c.num_force_intervals = 4;
}

/// The lamp standing on [0, 0.5] s (heel at x = -0.1) on a Hermite-Simpson mesh, least effort,
/// its base unactuated: the problem with the components it refers to.
struct LampStance {
  LampStance(int intervals, int forceIntervals) {
    mesh.num_intervals = intervals;
    stanceWithFourForceIntervals(ground, 0, 0.5, -0.1);
    ground.num_force_intervals = forceIntervals;
    problem = std::make_unique<SpacetimeProblem>(*model, mesh, std::vector<Objective*>{&effort},
                                                 std::vector<Constraint*>{&physics, &ground},
                                                 SpacetimeProblem::TimeSettings{});
  }
  std::unique_ptr<Model> model = Model::load(modelPath("luxo.osim"));
  HermiteSimpsonCollocation mesh;
  Effort effort;
  UnactuatedDynamics physics;
  ContactPhase ground;
  std::unique_ptr<SpacetimeProblem> problem;
};

TEST(ContactPhase, ForcesArePiecewiseLinearInTheIntervalAndAbsentOutside) {
  auto model = Model::load(modelPath("luxo.osim"));
  ContactPhase c;
  stanceWithFourForceIntervals(c, 0.2, 0.6, -0.1);
  c.initialize(ProblemInfo{*model, 0, 1, false});
  ASSERT_EQ(c.numOwnVariables(), 2 * 5 * 3);
  std::vector<MarkerForceMap> maps;
  c.markerForces(0.1, Side::Either, maps);
  EXPECT_TRUE(maps.empty());
  c.markerForces(0.25, Side::Either, maps);  // half way between force nodes 0 and 1 (0.2 and 0.3)
  ASSERT_EQ(maps.size(), 2u);
  EXPECT_DOUBLE_EQ(maps[0].map(1, 1), 0.5);   // heel F_y node 0
  EXPECT_DOUBLE_EQ(maps[0].map(1, 4), 0.5);   // heel F_y node 1
  EXPECT_DOUBLE_EQ(maps[1].map(0, 15), 0.5);  // toe F_x node 0
  EXPECT_EQ(maps[0].marker, model->markerIndex("heel"));
}

TEST(ContactPhase, ConeAndUnilateralityAreLinearRowsAndBounds) {
  auto model = Model::load(modelPath("luxo.osim"));
  ContactPhase c;
  stanceWithFourForceIntervals(c, 0, 1, -0.1);
  c.friction_coefficient = 0.5;
  c.initialize(ProblemInfo{*model, 0, 1, false});
  SparseRows A;
  Eigen::VectorXd lower, upper, yl, yu;
  c.ownLinearConstraints(A, lower, upper);
  c.ownVariableBounds(yl, yu);
  // A force (F_x, F_y) is feasible iff |F_x| <= 0.5 F_y and F_y >= 0.
  auto feasible = [&](double fx, double fy) {
    Eigen::VectorXd y = Eigen::VectorXd::Zero(c.numOwnVariables());
    y[0] = fx;
    y[1] = fy;
    const Eigen::VectorXd rows = A * y;
    return (rows.array() <= upper.array() + 1e-12).all() && (y.array() >= yl.array()).all();
  };
  EXPECT_TRUE(feasible(0.4, 1));
  EXPECT_TRUE(feasible(-0.5, 1));
  EXPECT_FALSE(feasible(0.6, 1));
  EXPECT_FALSE(feasible(0, -1));
  EXPECT_EQ(yl[2], 0);  // planar: no force along z
  EXPECT_EQ(yu[2], 0);
}

TEST(ContactPhase, AccelerationRowsAtEveryPointAndTouchdownRowsAtTheStart) {
  // Heel x and y, toe y (the toe's x would repeat: the base is rigid), as accelerations at every
  // point of the phase; the same rows as positions and velocities at its first instant.
  auto model = Model::load(modelPath("luxo.osim"));
  ContactPhase c;
  stanceWithFourForceIntervals(c, 0.2, 1, -0.1);
  c.initialize(ProblemInfo{*model, 0, 1, false});
  ASSERT_EQ(c.numRows(), 3);
  EXPECT_EQ(c.rowName(0), "heel acceleration along y");
  EXPECT_EQ(c.rowName(1), "heel acceleration along x");
  EXPECT_EQ(c.rowName(2), "toe acceleration along y");
  const std::vector<Constraint*> companions = c.companions();
  ASSERT_EQ(companions.size(), 1u);
  const auto* atTouchdown = dynamic_cast<const PointConstraint*>(companions[0]);
  ASSERT_NE(atTouchdown, nullptr);  // its rows apply at its touchdown time, not along the path
  const PointConstraint& touchdown = *atTouchdown;
  ASSERT_EQ(touchdown.times().size(), 1u);
  EXPECT_DOUBLE_EQ(touchdown.times()[0].seconds, 0.2);
  ASSERT_EQ(touchdown.numRows(), 6);
  EXPECT_EQ(touchdown.rowName(1), "heel position along x at touchdown (0.2 s)");
  EXPECT_EQ(touchdown.rowName(5), "toe speed along y at touchdown (0.2 s)");
  Eigen::VectorXd lower, upper;
  touchdown.bounds(lower, upper);
  EXPECT_EQ(lower, upper);
  EXPECT_DOUBLE_EQ(lower[1], -0.1);  // the heel's ground point
  EXPECT_EQ(lower.tail(3), Eigen::Vector3d::Zero());  // at rest

  // Values at a state: the marker's acceleration, position and velocity.
  auto data = model->createData();
  Eigen::VectorXd q(6), qd(6), qdd(6), tau = Eigen::VectorXd::Zero(6);
  q << 0.1, 0.2, 0.05, 1.0, 1.6, -2.6;
  qd << 0.3, -0.2, 0.4, 1.0, -2.0, 0.5;
  qdd << 2.0, 1.0, -3.0, 4.0, 5.0, -6.0;
  const PointState point{0.5, q, qd, qdd, tau, *model, *data};
  Eigen::VectorXd rows(3), touch(6);
  c.evaluate(point, rows);
  touchdown.evaluate(point, touch);
  const int heel = model->markerIndex("heel"), toe = model->markerIndex("toe");
  EXPECT_NEAR(rows[1], model->markerAcceleration(*data, q, qd, qdd, heel).x(), 1e-12);
  EXPECT_NEAR(rows[2], model->markerAcceleration(*data, q, qd, qdd, toe).y(), 1e-12);
  EXPECT_NEAR(touch[1], model->markerPosition(*data, q, heel).x(), 1e-12);
  EXPECT_NEAR(touch[5], model->markerVelocity(*data, q, qd, toe).y(), 1e-12);
}

TEST(ContactPhase, JacobianAndHessianAreTheDerivativesOfItsRows) {
  auto model = Model::load(modelPath("luxo.osim"));
  ContactPhase c;
  stanceWithFourForceIntervals(c, 0, 1, -0.1);
  c.initialize(ProblemInfo{*model, 0, 1, false});
  auto data = model->createData();
  Eigen::VectorXd x(18), tau = Eigen::VectorXd::Zero(6);  // (q, qd, qdd)
  x << 0.1, 0.2, 0.05, 1.0, 1.6, -2.6, 0.3, -0.2, 0.4, 1.0, -2.0, 0.5, 2.0, 1.0, -3.0, 4.0, 5.0, -6.0;
  auto rowsAt = [&](const Eigen::VectorXd& at) {
    const Eigen::VectorXd q = at.segment(0, 6), qd = at.segment(6, 6), qdd = at.segment(12, 6);
    Eigen::VectorXd v(3);
    c.evaluate(PointState{0.5, q, qd, qdd, tau, *model, *data}, v);
    return v;
  };
  const Eigen::VectorXd q = x.segment(0, 6), qd = x.segment(6, 6), qdd = x.segment(12, 6);
  const PointState point{0.5, q, qd, qdd, tau, *model, *data};
  PointJacobian J;
  c.jacobian(point, J);
  Eigen::MatrixXd analytic(3, 18);
  analytic << J.q, J.qd, J.qdd;
  const Eigen::Vector3d w(0.7, -1.3, 2.1);  // multipliers
  Eigen::MatrixXd H;
  c.hessian(point, w, H);
  ASSERT_EQ(H.rows(), 24);
  // Second derivatives of w . rows by central differences of the gradient the Jacobian gives.
  Eigen::MatrixXd H18(18, 18);
  const double h = 1e-5;
  for (int i = 0; i < 18; ++i) {
    Eigen::VectorXd xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    const Eigen::VectorXd column = (rowsAt(xp) - rowsAt(xm)) / (2 * h);
    EXPECT_LT((analytic.col(i) - column).norm(), 1e-6 * (1 + column.norm())) << "input " << i;
    auto gradientAt = [&](const Eigen::VectorXd& at) {
      const Eigen::VectorXd qa = at.segment(0, 6), qda = at.segment(6, 6), qdda = at.segment(12, 6);
      PointJacobian Ja;
      c.jacobian(PointState{0.5, qa, qda, qdda, tau, *model, *data}, Ja);
      Eigen::MatrixXd all(3, 18);
      all << Ja.q, Ja.qd, Ja.qdd;
      return Eigen::VectorXd(all.transpose() * w);
    };
    H18.col(i) = (gradientAt(xp) - gradientAt(xm)) / (2 * h);
  }
  EXPECT_LT((H.topLeftCorner(18, 18) - H18).cwiseAbs().maxCoeff(), 2e-5 * (1 + H18.cwiseAbs().maxCoeff()));
  EXPECT_LT(H.block(12, 12, 6, 6).cwiseAbs().maxCoeff(), 1e-12);  // linear in qdd
  EXPECT_LT((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ContactPhase, TheTouchdownRowsJacobianAndHessianAreTheirDerivatives) {
  // The touchdown rows (positions and velocities of heel and toe) at a generic state: the
  // Jacobian against central differences of the rows, the Hessian of w . rows against central
  // differences of the Jacobian's w^T J.
  auto model = Model::load(modelPath("luxo.osim"));
  ContactPhase c;
  stanceWithFourForceIntervals(c, 0.2, 1, -0.1);
  c.initialize(ProblemInfo{*model, 0, 1, false});
  const auto& touchdown = dynamic_cast<const PointConstraint&>(*c.companions().at(0));
  ASSERT_EQ(touchdown.numRows(), 6);
  auto data = model->createData();
  Eigen::VectorXd x(12), zero = Eigen::VectorXd::Zero(6);  // (q, qd)
  x << 0.1, 0.2, 0.05, 1.0, 1.6, -2.6, 0.3, -0.2, 0.4, 1.0, -2.0, 0.5;
  auto stateAt = [&](const Eigen::VectorXd& at, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
    q = at.head(6);
    qd = at.tail(6);
    return PointState{0.2, q, qd, zero, zero, *model, *data};
  };
  Eigen::VectorXd w(6);
  w << 0.7, -1.3, 2.1, 0.4, -0.9, 1.6;  // multipliers
  auto gradientAt = [&](const Eigen::VectorXd& at, Eigen::MatrixXd* jacobian) {
    Eigen::VectorXd q, qd;
    PointJacobian J;
    touchdown.jacobian(stateAt(at, q, qd), J);
    Eigen::MatrixXd all(6, 12);
    all << J.q, J.qd;
    if (jacobian) *jacobian = all;
    return Eigen::VectorXd(all.transpose() * w);
  };
  Eigen::MatrixXd analytic;
  gradientAt(x, &analytic);
  Eigen::VectorXd q, qd;
  Eigen::MatrixXd H;
  touchdown.hessian(stateAt(x, q, qd), w, H);
  ASSERT_EQ(H.rows(), 24);
  const double h = 1e-6;
  Eigen::MatrixXd H12(12, 12);
  for (int i = 0; i < 12; ++i) {
    Eigen::VectorXd xp = x, xm = x, vp(6), vm(6), qa, qda;
    xp[i] += h;
    xm[i] -= h;
    touchdown.evaluate(stateAt(xp, qa, qda), vp);
    touchdown.evaluate(stateAt(xm, qa, qda), vm);
    const Eigen::VectorXd column = (vp - vm) / (2 * h);
    EXPECT_LT((analytic.col(i) - column).norm(), 1e-7 * (1 + column.norm())) << "input " << i;
    H12.col(i) = (gradientAt(xp, nullptr) - gradientAt(xm, nullptr)) / (2 * h);
  }
  EXPECT_LT((H.topLeftCorner(12, 12) - H12).cwiseAbs().maxCoeff(), 1e-6 * (1 + H12.cwiseAbs().maxCoeff()));
  EXPECT_EQ(H.bottomRows(12).cwiseAbs().maxCoeff(), 0);  // no q'' or tau
  EXPECT_LT((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ContactPhase, ForceIsZeroAtATouchdownOrTakeoffInsideTheProblemWhenAsked) {
  auto model = Model::load(modelPath("luxo.osim"));
  ContactPhase c;
  stanceWithFourForceIntervals(c, 0, 0.4, -0.1);  // starts with the problem, ends inside it (a takeoff)
  c.zero_force_at_transitions = true;
  c.initialize(ProblemInfo{*model, 0, 1, false});
  Eigen::VectorXd lower, upper;
  c.ownVariableBounds(lower, upper);
  const int nodes = 5, last = nodes - 1;
  for (int m = 0; m < 2; ++m)
    for (int axis = 0; axis < 2; ++axis) {
      EXPECT_EQ(upper[(m * nodes + last) * 3 + axis], 0);  // takeoff
      EXPECT_EQ(lower[(m * nodes + last) * 3 + axis], 0);
      EXPECT_TRUE(std::isinf(upper[(m * nodes + 0) * 3 + axis]));  // the problem's start: free
    }
  EXPECT_EQ(c.ownInitialGuess()[(0 * nodes + last) * 3 + 1], 0);  // the guess obeys it
}

TEST(ContactPhase, ZeroForceAtTransitionsLeavesFreeAMarkerThatStaysDownAcrossTheBoundary) {
  // A rolling foot: heel and toe down on [0.2, 0.5] s, the heel down from [0, 0.2] s before it,
  // the toe on into [0.5, 0.8] s after it. Only the toe touches down at 0.2 s and only the heel
  // lifts off at 0.5 s; the force of a marker that stays down may be anything at the boundary.
  auto model = Model::load(modelPath("luxo.osim"));
  const int heel = model->markerIndex("heel"), toe = model->markerIndex("toe");
  ContactPhase c;
  stanceWithFourForceIntervals(c, 0.2, 0.5, -0.1);
  c.zero_force_at_transitions = true;
  ProblemInfo info{*model, 0, 1, false};
  info.groundContacts = {{heel, 0, 0.2}, {heel, 0.2, 0.5}, {toe, 0.2, 0.5}, {toe, 0.5, 0.8}};
  c.initialize(info);
  Eigen::VectorXd lower, upper;
  c.ownVariableBounds(lower, upper);
  const int nodes = 5, last = nodes - 1, heelIndex = 0, toeIndex = 1;
  auto vertical = [&](int m, int node) { return (m * nodes + node) * 3 + 1; };
  EXPECT_TRUE(std::isinf(upper[vertical(heelIndex, 0)]));  // the heel was down already
  EXPECT_EQ(upper[vertical(toeIndex, 0)], 0);               // the toe touches down
  EXPECT_EQ(upper[vertical(heelIndex, last)], 0);           // the heel lifts off
  EXPECT_TRUE(std::isinf(upper[vertical(toeIndex, last)]));  // the toe stays down
  const Eigen::VectorXd guess = c.ownInitialGuess();
  EXPECT_GT(guess[vertical(heelIndex, 0)], 0);
  EXPECT_EQ(guess[vertical(toeIndex, 0)], 0);
}

/// Points of a mesh on [0, 0.4] s split at 0.2 s by another constraint's phase boundary: the
/// limits from before and after it share the time; each point's force is its own node's.
ProblemInfo meshSplitAtTwoTenths(const Model& model) {
  ProblemInfo info{model, 0, 0.4, false};
  const std::vector<double> times{0, 0.1, 0.2, 0.2, 0.3, 0.4};
  const std::vector<Side> sides{Side::Either, Side::Either, Side::Before, Side::After, Side::Either, Side::Either};
  info.evaluationTimes = times;
  info.evaluationSides = sides;
  info.pointInterpolation = [times, sides](double t, Side side) -> std::vector<std::pair<int, double>> {
    for (int k = 0; k < 6; ++k)
      if (std::abs(times[k] - t) < 1e-12 && (t != 0.2 || sides[k] == side)) return {{k, 1.0}};
    return {};
  };
  return info;
}

TEST(ContactPhase, AnotherPhasesBoundaryInsideThisOneGivesTheForceANodeOnEachSide) {
  // Points of a mesh split at 0.2 s by another constraint's phase boundary (the other foot lifts
  // off): the limits from before and after it share the time. The force of this stance, on
  // [0, 0.4] s, has a node at each, so that the law at the point after the boundary sees a force
  // of its own (it may jump, as the accelerations do), not none.
  auto model = Model::load(modelPath("luxo.osim"));
  ContactPhase c;
  stanceWithFourForceIntervals(c, 0, 0.4, -0.1);
  c.num_force_intervals = 0;  // a node at every evaluation point
  const ProblemInfo info = meshSplitAtTwoTenths(*model);
  c.initialize(info);
  EXPECT_EQ(c.numOwnVariables(), 2 * 6 * 3);  // two markers, six nodes, three components
  for (Side side : {Side::Before, Side::After}) {
    std::vector<MarkerForceMap> maps;
    c.markerForces(0.2, side, maps);
    ASSERT_EQ(maps.size(), 2u);
    const int node = side == Side::Before ? 2 : 3, heelVertical = node * 3 + 1;
    EXPECT_EQ(maps[0].map(1, heelVertical), 1) << (side == Side::Before ? "before" : "after");
    EXPECT_EQ(maps[0].map.cwiseAbs().sum(), 3);  // that node's three components, no other
  }
}

TEST(ContactPhase, WithContinuousForceTheTwoPointsAtAnotherPhasesBoundaryShareOneNode) {
  // As above, but the force may not jump at the other phase's boundary: one node serves the
  // points before and after it.
  auto model = Model::load(modelPath("luxo.osim"));
  ContactPhase c;
  stanceWithFourForceIntervals(c, 0, 0.4, -0.1);
  c.num_force_intervals = 0;
  c.continuous_force = true;
  const ProblemInfo info = meshSplitAtTwoTenths(*model);
  c.initialize(info);
  EXPECT_EQ(c.numOwnVariables(), 2 * 5 * 3);  // two markers, five nodes
  for (Side side : {Side::Before, Side::After}) {
    std::vector<MarkerForceMap> maps;
    c.markerForces(0.2, side, maps);
    ASSERT_EQ(maps.size(), 2u);
    EXPECT_EQ(maps[0].map(1, 2 * 3 + 1), 1) << (side == Side::Before ? "before" : "after");
    EXPECT_EQ(maps[0].map.cwiseAbs().sum(), 3);
  }
  std::vector<MarkerForceMap> after;
  c.markerForces(0.3, Side::Either, after);
  EXPECT_EQ(after[0].map(1, 3 * 3 + 1), 1);  // the next point has the next node
}

TEST(ContactPhase, WithContinuousForceAMarkerDownFromThePhaseBeforeKeepsItsForceAcrossTheBoundary) {
  // A rolling foot on a lamp: the heel down on [0, 0.2] s, then heel and toe on [0.2, 0.5] s. The
  // problem's linear rows hold the heel's force at 0.2 s the same from either side, along the
  // ground's tangent and its up (planar), though two constraints' variables carry it.
  auto model = Model::load(modelPath("luxo.osim"));
  HermiteSimpsonCollocation mesh;
  mesh.num_intervals = 10;
  ContactPhase heelStrike, flat;
  heelStrike.setName("heel_strike");
  heelStrike.markers = std::vector<std::string>{"heel"};
  heelStrike.time_interval = std::vector<double>{0, 0.2};
  flat.setName("flat");
  flat.markers = std::vector<std::string>{"heel", "toe"};
  flat.time_interval = std::vector<double>{0.2, 0.5};
  Effort effort;
  for (bool continuous : {false, true}) {
    flat.continuous_force = continuous;
    SpacetimeProblem problem(*model, mesh, {&effort}, {&heelStrike, &flat}, SpacetimeProblem::TimeSettings{0, 0.5});
    // Rows whose every entry is a heel force variable, one of each constraint, with opposite signs.
    std::vector<std::string> linked;
    for (const auto& [row, r] : test::namedRows(problem)) {
      const auto& e = r.entries;
      if (!test::equatesTwo(r, "heel force_")) continue;
      if (e[0].first.find("heel_strike") == std::string::npos || e[1].first.find("'flat'") == std::string::npos) continue;
      linked.push_back(e[0].first + " = " + e[1].first);
    }
    if (!continuous) {
      EXPECT_TRUE(linked.empty());
      continue;
    }
    ASSERT_EQ(linked.size(), 2u);
    for (const std::string& l : linked) {
      EXPECT_NE(l.find("heel force_"), std::string::npos) << l;
      EXPECT_NE(l.find("t = 0.2 s"), std::string::npos) << l;
    }
  }
}

TEST(ContactPhase, MaxForceRateBoundsTheNormalForcesChangeBetweenNodes) {
  // Nodes 0.1 s apart and 100 N/s: each marker's normal force changes by at most 10 N from one
  // node to the next; its tangential force is not bounded by it.
  auto model = Model::load(modelPath("luxo.osim"));
  ContactPhase c;
  stanceWithFourForceIntervals(c, 0, 0.4, -0.1);
  c.max_force_rate = 100;
  c.initialize(ProblemInfo{*model, 0, 1, false});
  SparseRows A;
  Eigen::VectorXd lower, upper;
  c.ownLinearConstraints(A, lower, upper);
  auto feasible = [&](const Eigen::VectorXd& y) {
    const Eigen::VectorXd rows = A * y;
    return (rows.array() <= upper.array() + 1e-12).all() && (rows.array() >= lower.array() - 1e-12).all();
  };
  const int nodes = 5;
  auto standing = [&](double step) {  // both markers at 100 N, the heel's third node 100 + step
    Eigen::VectorXd y = Eigen::VectorXd::Zero(c.numOwnVariables());
    for (int m = 0; m < 2; ++m)
      for (int j = 0; j < nodes; ++j) y[(m * nodes + j) * 3 + 1] = 100;
    y[2 * 3 + 1] += step;
    return y;
  };
  EXPECT_TRUE(feasible(standing(9.9)));
  EXPECT_TRUE(feasible(standing(-9.9)));
  EXPECT_FALSE(feasible(standing(10.1)));
  EXPECT_FALSE(feasible(standing(-10.1)));
  Eigen::VectorXd sliding = standing(0);
  sliding[2 * 3 + 0] = 40;  // within the cone (mu 0.8), 40 N more than its neighbours
  EXPECT_TRUE(feasible(sliding));
  c.max_force_rate = 0;  // unbounded
  c.initialize(ProblemInfo{*model, 0, 1, false});
  c.ownLinearConstraints(A, lower, upper);
  EXPECT_TRUE(feasible(standing(50)));
}

TEST(ContactPhase, TheSampleASolutionFileWritesJustBeforeATakeoffIsStillInTheStance) {
  // SolutionOutput writes the limit from before a phase boundary a nanosecond per second of
  // motion early; evaluated there from either side it must see the stance's force, as the
  // parameterization's accelerations there are the stance's (else the law's residual there is
  // the whole contact force).
  auto model = Model::load(modelPath("luxo.osim"));
  ContactPhase c;
  stanceWithFourForceIntervals(c, 0, 0.4, -0.1);
  c.initialize(ProblemInfo{*model, 0, 0.6, false});
  const double justBefore = 0.4 - 1e-9 * 0.6;
  EXPECT_TRUE(c.appliesAt(justBefore, Side::After));
  EXPECT_TRUE(c.appliesAt(justBefore, Side::Before));
  EXPECT_TRUE(c.appliesAt(0.4, Side::Before));
  EXPECT_FALSE(c.appliesAt(0.4, Side::After));
  std::vector<MarkerForceMap> maps;
  c.markerForces(justBefore, Side::After, maps);
  EXPECT_EQ(maps.size(), 2u);
}

TEST(ContactPhase, AMarkerAlreadyDownFromThePhaseBeforeGetsNoTouchdownRows) {
  // A rolling base: the heel down on [0, 0.2] s, then heel and toe on [0.2, 0.5] s. The second
  // phase's touchdown places the toe only: the heel is on the ground and at rest already.
  auto model = Model::load(modelPath("luxo.osim"));
  const int heel = model->markerIndex("heel"), toe = model->markerIndex("toe");
  ContactPhase flat;
  stanceWithFourForceIntervals(flat, 0.2, 0.5, -0.1);
  flat.initialize(ProblemInfo{*model, 0, 1, false});
  ASSERT_EQ(flat.companions().size(), 1u);
  EXPECT_EQ(flat.companions()[0]->numRows(), 6);  // heel height, x and their speeds; toe height and its speed
  ProblemInfo info{*model, 0, 1, false};
  info.groundContacts = {{heel, 0, 0.2}};
  flat.initialize(info);
  ASSERT_EQ(flat.companions().size(), 1u);
  EXPECT_EQ(flat.companions()[0]->numRows(), 2);  // the toe's height and its speed
  EXPECT_EQ(flat.numRows(), 3);  // the acceleration rows at each point are unchanged: heel x and height, toe height
  const std::vector<GroundContact> held = flat.groundContacts();
  ASSERT_EQ(held.size(), 2u);
  EXPECT_EQ(held[1].marker, toe);
  EXPECT_EQ(held[1].start, 0.2);
  EXPECT_EQ(held[1].end, 0.5);
  // Both down already (a phase of the same markers right after another): no touchdown at all.
  info.groundContacts.push_back({toe, 0.1, 0.2});
  flat.initialize(info);
  EXPECT_TRUE(flat.companions().empty());
  // A contact that ended earlier, or one that starts with this phase, is no reason.
  info.groundContacts = {{heel, 0, 0.15}, {toe, 0.2, 0.5}};
  flat.initialize(info);
  EXPECT_EQ(flat.companions()[0]->numRows(), 6);
}

TEST(ContactPhase, AnotherPhaseHoldingAnotherMarkerOfTheSameBodyAtTheSameTimeIsAnInputError) {
  // The lamp's heel held on [0, 0.4] s by one phase and its toe on [0.2, 0.6] s by another: the
  // base would be held twice on [0.2, 0.4] s. A rolling schedule (heel, then heel and toe, then
  // toe, each phase starting as the one before ends) is not.
  auto model = Model::load(modelPath("luxo.osim"));
  const int heel = model->markerIndex("heel"), toe = model->markerIndex("toe");
  ContactPhase toePhase;
  toePhase.markers = std::vector<std::string>{"toe"};
  toePhase.time_interval = std::vector<double>{0.2, 0.6};
  ProblemInfo info{*model, 0, 1, false};
  info.groundContacts = {{heel, 0, 0.4}, {toe, 0.2, 0.6}};
  try {
    toePhase.initialize(info);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'toe' and 'heel'"), std::string::npos) << what;
    EXPECT_NE(what.find("[0.2, 0.4] s"), std::string::npos) << what;
  }
  ContactPhase flat;
  flat.markers = std::vector<std::string>{"heel", "toe"};
  flat.time_interval = std::vector<double>{0.2, 0.4};
  info.groundContacts = {{heel, 0, 0.2}, {heel, 0.2, 0.4}, {toe, 0.2, 0.4}, {toe, 0.4, 0.6}};
  EXPECT_NO_THROW(flat.initialize(info));
}

TEST(ContactPhase, TheGuessPlacesTheFloatingBaseOnTheGroundPoints) {
  auto model = Model::load(modelPath("luxo.osim"));
  ContactPhase c;
  stanceWithFourForceIntervals(c, 0.8, 1.2, 0.3);  // heel at 0.3, toe at 0.5: the base at x = 0.4
  c.initialize(ProblemInfo{*model, 0, 1.2, false});
  std::vector<GuessHint> hints;
  c.guessHints(hints);
  ASSERT_EQ(hints.size(), 6u);  // base_rz, base_tx, base_ty at the start and the end
  for (const GuessHint& h : hints) {
    const std::string& name = model->coordinates()[h.coordinate].name;
    EXPECT_NEAR(h.value, name == "base_tx" ? 0.4 : 0.0, 1e-9) << name;
  }
}

TEST(ContactPhase, TheExactHessianOfALampInContactIsTheDerivativeOfTheLagrangiansGradient) {
  // The exact Hessian of a problem with contact forces: inverse dynamics' curvature in (q, q')
  // and its cross terms with the forces (tau = ... - J(q)^T F), the contact rows' own curvature,
  // all against central differences of the Lagrangian's gradient at a random point.
  LampStance lamp(3, 2);
  NonlinearProgram& p = *lamp.problem;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd x(p.numVariables()), lambda(p.numConstraints());
  for (int i = 0; i < x.size(); ++i) x[i] = u(rng);
  for (int i = 0; i < lambda.size(); ++i) lambda[i] = u(rng);
  const double sigma = 0.7;
  p.setHessianKind(NonlinearProgram::HessianKind::Exact);
  const Eigen::MatrixXd exact = test::denseLagrangianHessian(p, x, sigma, lambda);
  const Eigen::MatrixXd reference = test::lagrangianHessianByDifferences(p, x, sigma, lambda, 1e-5);
  const int nv = p.numVariables();
  const double scale = reference.cwiseAbs().maxCoeff();
  Eigen::Index wr, wc;
  const double worst = (exact - reference).cwiseAbs().maxCoeff(&wr, &wc);
  // The reference differences the exact Jacobian; the contact rows' own Hessian is second
  // differences of the marker accelerations: measured 3e-7 of the scale.
  EXPECT_LT(worst, 1e-5 * scale) << "scale " << scale << " at " << wr << ", " << wc << " of " << nv << ": "
                                 << exact(wr, wc) << " vs " << reference(wr, wc);
  // Some curvature through the forces is there to be seen (a force column meets q columns).
  const int firstForce = nv - lamp.ground.numOwnVariables();
  EXPECT_GT(reference.bottomLeftCorner(nv - firstForce, firstForce).cwiseAbs().maxCoeff(), 1e-3 * scale);
}

TEST(ContactPhase, TheLampStandingStillIsHeldByItsWeightWithoutFriction) {
  // One stance over the whole time, the joints held in the crouch at every evaluation point: the
  // contact forces must carry the weight, with no tangential force.
  auto model = Model::load(modelPath("luxo.osim"));
  // PiecewiseLinear: its accelerations are second differences of the node values the contact
  // pins, so the base is exactly at rest at every evaluation point. (With Hermite-Simpson the
  // position rows at its points leave the base's accelerations free to zigzag.)
  PiecewiseLinear mesh;
  mesh.num_intervals = 20;
  Effort effort;
  UnactuatedDynamics physics;
  ContactPhase ground;
  stanceWithFourForceIntervals(ground, 0, 1, -0.1);
  ground.num_force_intervals = 0;  // a force node at every evaluation point
  // The ends are not evaluation points of PiecewiseLinear: pin the whole pose there.
  PoseAtTime start;
  start.coordinates = std::vector<std::string>{"base_rz", "base_tx", "base_ty", "q_lower", "q_upper", "q_head"};
  start.values = std::vector<double>{0, 0, 0, 1.0, 1.6, -2.6};
  PoseAtTime end;
  end.setName("end");
  end.time = std::string("end");
  end.coordinates = start.coordinates.get();
  end.values = start.values.get();
  CoordinateBounds crouch;
  crouch.coordinates = std::vector<std::string>{"q_lower", "q_upper", "q_head"};
  crouch.lower = std::vector<double>{1.0, 1.6, -2.6};
  crouch.upper = std::vector<double>{1.0, 1.6, -2.6};
  SpacetimeProblem problem(*model, mesh, {&effort}, {&physics, &ground, &crouch, &start, &end},
                           SpacetimeProblem::TimeSettings{});
  // With either linear solver: fixed variables (the crouch) and a contact's force rows are what
  // a factorization without pivoting (ldlt) could stumble on.
  for (const std::string linear : {"mumps", "ldlt"}) {
    SCOPED_TRACE(linear);
    IpoptSolver solver;
    solver.linear_solver = linear;
    const SolverResult r = solver.solve(problem);
    ASSERT_TRUE(r.success) << r.status;
    const Trajectory s = problem.solution(r.x);
    const double weight = model->totalMass() * 9.81;
    // The physics holds at the evaluation points: PiecewiseLinear's interior nodes.
    for (int row = 1; row + 1 < s.numRows(); ++row) {
      const double fy = s.value(row, s.columnIndex("/contactset/contactPhase/heel/force_y")) +
                        s.value(row, s.columnIndex("/contactset/contactPhase/toe/force_y"));
      const double fx = s.value(row, s.columnIndex("/contactset/contactPhase/heel/force_x")) +
                        s.value(row, s.columnIndex("/contactset/contactPhase/toe/force_x"));
      EXPECT_NEAR(fy, weight, 1e-4 * weight) << "t = " << s.times()[row];
      EXPECT_NEAR(fx, 0, 1e-4 * weight) << "t = " << s.times()[row];
      EXPECT_NEAR(s.value(row, s.columnIndex("/jointset/base_joint/base_ty/value")), 0, 1e-9);
      EXPECT_NEAR(s.value(row, s.columnIndex("/jointset/lower_joint/q_lower/value")), 1.0, 1e-6);
    }
  }
}

TEST(ContactPhase, AGuessFromATrajectoryTakesItsContactForceColumns) {
  // Warm starts and mesh continuation: the forces of a previous solution become the new guess's
  // own variables (least squares at the evaluation points; exact for a linear force).
  LampStance lamp(10, 0);
  const Model& model = *lamp.model;
  SpacetimeProblem& problem = *lamp.problem;
  Trajectory previous({"/jointset/base_joint/base_ty/value", "/contactset/contactPhase/heel/force_x",
                       "/contactset/contactPhase/heel/force_y", "/contactset/contactPhase/heel/force_z"});
  for (int k = 0; k <= 20; ++k) {
    const double t = k / 20.0;
    Eigen::VectorXd row(4);
    row << 0.0, 0.5 * t, 3 + t, 0.0;
    previous.appendRow(t, row);
  }
  const Eigen::VectorXd x = problem.guessFromTrajectory(previous);
  int checked = 0;
  for (double t : {0.0, 0.15, 0.3, 0.5}) {
    // The stance ends at 0.5 s, a phase boundary: its force there is the limit from before.
    for (const auto& f : problem.markerForcesAt(x, t, Side::Before)) {
      if (f.marker != model.markerIndex("heel")) {
        EXPECT_NEAR(f.force.y(), model.totalMass() * 9.81 / 2, 1e-3) << "the toe keeps the generated guess";
        continue;
      }
      EXPECT_NEAR(f.force.x(), 0.5 * t, 1e-5) << "t = " << t;
      EXPECT_NEAR(f.force.y(), 3 + t, 1e-5) << "t = " << t;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4);
}

TEST(NonPenetration, AppliesOutsideItsExceptedIntervalsOnly) {
  auto model = Model::load(modelPath("luxo.osim"));
  NonPenetration above;
  above.markers = std::vector<std::string>{"heel", "head"};
  above.except_intervals = std::vector<double>{0, 0.4, 0.8, 1.2};
  above.initialize(ProblemInfo{*model, 0, 1.2, false});
  EXPECT_FALSE(above.appliesAt(0.2, Side::Either));
  EXPECT_TRUE(above.appliesAt(0.5, Side::Either));
  EXPECT_FALSE(above.appliesAt(0.8, Side::Either));
  NonPenetration odd;
  odd.markers = std::vector<std::string>{"heel"};
  odd.except_intervals = std::vector<double>{0};
  EXPECT_THROW(odd.initialize(ProblemInfo{*model, 0, 1.2, false}), InputError);
  NonPenetration wrong;
  wrong.markers = std::vector<std::string>{"heal"};
  try {
    wrong.initialize(ProblemInfo{*model, 0, 1.2, false});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'heel'"), std::string::npos) << e.what();
  }
}

TEST(NonPenetration, ItsHessianIsTheDerivativeOfItsJacobian) {
  auto model = Model::load(modelPath("luxo.osim"));
  NonPenetration above;
  above.markers = std::vector<std::string>{"heel", "head"};
  above.initialize(ProblemInfo{*model, 0, 1.2, false});
  auto data = model->createData();
  Eigen::VectorXd q(6), zero = Eigen::VectorXd::Zero(6);
  q << 0.1, 0.2, 0.05, 1.0, 1.6, -2.6;
  const Eigen::Vector2d w(0.7, -1.3);  // multipliers
  Eigen::MatrixXd H;
  above.hessian(PointState{0.5, q, zero, zero, zero, *model, *data}, w, H);
  ASSERT_EQ(H.rows(), 24);
  const double h = 1e-6;
  for (int i = 0; i < 6; ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    PointJacobian Jp, Jm;
    above.jacobian(PointState{0.5, qp, zero, zero, zero, *model, *data}, Jp);
    above.jacobian(PointState{0.5, qm, zero, zero, zero, *model, *data}, Jm);
    const Eigen::VectorXd column = (Jp.q - Jm.q).transpose() * w / (2 * h);
    EXPECT_LT((H.block(0, i, 6, 1) - column).norm(), 1e-8 * (1 + column.norm())) << "coordinate " << i;
  }
  EXPECT_EQ(H.bottomRows(18).cwiseAbs().maxCoeff(), 0);  // heights depend on q only
  EXPECT_LT((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(NonPenetration, ItsClearanceIsTheLowerBoundOfEveryRowAndNeverNegative) {
  NonPenetration above;
  above.markers = std::vector<std::string>{"heel", "head"};
  Eigen::VectorXd lower, upper;
  above.bounds(lower, upper);
  EXPECT_EQ(lower, Eigen::VectorXd::Zero(2));
  above.clearance = 0.003;
  above.validate();
  above.bounds(lower, upper);
  EXPECT_EQ(lower, Eigen::VectorXd::Constant(2, 0.003));
  EXPECT_TRUE(std::isinf(upper[0]) && std::isinf(upper[1]));
  above.clearance = -0.001;
  try {
    above.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("clearance"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spacetime
