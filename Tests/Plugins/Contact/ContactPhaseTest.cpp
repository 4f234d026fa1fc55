// ContactPhase: markers held on the ground with unknown unilateral forces inside the friction cone.
#include <gtest/gtest.h>

#include "Core/Model/Model.h"
#include "Core/Problem/SpacetimeProblem.h"
#include "Plugins/Constraints/CoordinateBounds.h"
#include "Plugins/Constraints/PoseAtTime.h"
#include "Plugins/Constraints/UnactuatedDynamics.h"
#include "Plugins/Contact/ContactPhase.h"
#include "Plugins/Contact/NonPenetration.h"
#include "Plugins/Objectives/Effort.h"
#include "Plugins/Parameterizations/PiecewiseLinear.h"
#include "Plugins/Solvers/IpoptSolver.h"

namespace spacetime {
namespace {

std::string modelPath(const std::string& name) { return std::string(SPACETIME_SOURCE_DIR) + "/Models/" + name; }

/// Heel and toe held at x = heelX and heelX + 0.2 during [start, end].
void stance(ContactPhase& c, double start, double end, double heelX) {
  c.markers = std::vector<std::string>{"heel", "toe"};
  c.time_interval = std::vector<double>{start, end};
  c.ground_points = std::vector<double>{heelX, 0, heelX + 0.2, 0};
  c.num_force_intervals = 4;
}

TEST(ContactPhase, ForcesArePiecewiseLinearInTheIntervalAndAbsentOutside) {
  auto model = Model::load(modelPath("luxo.osim"));
  ContactPhase c;
  stance(c, 0.2, 0.6, -0.1);
  c.initialize(ProblemInfo{*model, 0, 1, false});
  ASSERT_EQ(c.numOwnVariables(), 2 * 5 * 3);
  std::vector<MarkerForceMap> maps;
  c.markerForces(0.1, maps);
  EXPECT_TRUE(maps.empty());
  c.markerForces(0.25, maps);  // half way between force nodes 0 and 1 (0.2 and 0.3)
  ASSERT_EQ(maps.size(), 2u);
  EXPECT_DOUBLE_EQ(maps[0].map(1, 1), 0.5);   // heel F_y node 0
  EXPECT_DOUBLE_EQ(maps[0].map(1, 4), 0.5);   // heel F_y node 1
  EXPECT_DOUBLE_EQ(maps[1].map(0, 15), 0.5);  // toe F_x node 0
  EXPECT_EQ(maps[0].marker, model->markerIndex("heel"));
}

TEST(ContactPhase, ConeAndUnilateralityAreLinearRowsAndBounds) {
  auto model = Model::load(modelPath("luxo.osim"));
  ContactPhase c;
  stance(c, 0, 1, -0.1);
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

TEST(ContactPhase, TheToeOnTheHeelsBodyGetsItsHeightRowOnly) {
  auto model = Model::load(modelPath("luxo.osim"));
  ContactPhase c;
  stance(c, 0, 1, -0.1);
  c.initialize(ProblemInfo{*model, 0, 1, false});
  ASSERT_EQ(c.numRows(), 3);  // heel height and x, toe height: a rigid base fixed, nothing twice
  EXPECT_EQ(c.rowName(0), "heel height");
  EXPECT_EQ(c.rowName(1), "heel position along x");
  EXPECT_EQ(c.rowName(2), "toe height");
}

TEST(ContactPhase, TheLampStandingStillIsHeldByItsWeightWithoutFriction) {
  // One stance over the whole time, the joints held in the crouch at every evaluation point: the
  // contact forces must carry the weight, with no tangential force.
  auto model = Model::load(modelPath("luxo.osim"));
  // PiecewiseLinear: its accelerations are second differences of the node values the contact
  // pins, so the base is exactly at rest at every evaluation point. (With Hermite-Simpson the
  // position rows at its points leave the base's accelerations free to zigzag: see issue 4's note.)
  PiecewiseLinear mesh;
  mesh.num_intervals = 20;
  Effort effort;
  UnactuatedDynamics physics;
  ContactPhase ground;
  stance(ground, 0, 1, -0.1);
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
  IpoptSolver solver;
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

TEST(NonPenetration, AppliesOutsideItsExceptedIntervalsOnly) {
  auto model = Model::load(modelPath("luxo.osim"));
  NonPenetration above;
  above.markers = std::vector<std::string>{"heel", "head"};
  above.except_intervals = std::vector<double>{0, 0.4, 0.8, 1.2};
  above.initialize(ProblemInfo{*model, 0, 1.2, false});
  EXPECT_FALSE(above.appliesAt(0.2));
  EXPECT_TRUE(above.appliesAt(0.5));
  EXPECT_FALSE(above.appliesAt(0.8));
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

}  // namespace
}  // namespace spacetime
