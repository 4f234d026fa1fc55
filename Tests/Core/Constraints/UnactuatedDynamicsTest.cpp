#include "Core/Constraints/UnactuatedDynamics.h"

#include <gtest/gtest.h>

#include "Core/Problem/SpacetimeProblem.h"
#include "Plugins/Constraints/PoseAtTime.h"
#include "Plugins/Objectives/Effort.h"
#include "Plugins/Parameterizations/PiecewiseLinear.h"
#include "Plugins/Solvers/IpoptSolver.h"
#include "Tests/Plugins/TermTestSupport.h"

namespace spacetime {
namespace {

using test::LocalPoint;

/// The double pendulum with only the shoulder driven (a pendubot): q2 is passive.
std::unique_ptr<Model> pendubot() {
  return Model::load(test::editedModel("double_pendulum.osim",
                                       "<CoordinateActuator name=\"tau2\">\n\t\t\t\t\t<coordinate>q2</coordinate>\n"
                                       "\t\t\t\t\t<optimal_force>1</optimal_force>\n\t\t\t\t</CoordinateActuator>",
                                       ""));
}

TEST(UnactuatedDynamics, OneRowPerPassiveCoordinateHoldingItsGeneralizedForce) {
  auto model = pendubot();
  ASSERT_FALSE(model->coordinates()[1].actuated);
  UnactuatedDynamics law;
  law.initialize(ProblemInfo{*model, 0, 1, false});
  ASSERT_EQ(law.numRows(), 1);
  EXPECT_EQ(law.rowName(0), "q2 generalized force");
  Eigen::VectorXd lo, hi;
  law.bounds(lo, hi);
  EXPECT_EQ(lo, Eigen::VectorXd::Zero(1));
  EXPECT_EQ(hi, Eigen::VectorXd::Zero(1));
  LocalPoint p(*model, Eigen::Vector2d(0.3, 0.9), Eigen::Vector2d(-0.5, 1.1), Eigen::Vector2d(2.0, -0.7));
  Eigen::VectorXd v(1);
  law.evaluate(p.state(), v);
  EXPECT_DOUBLE_EQ(v[0], p.tau[1]);
  // Only tau_2 is structurally nonzero.
  PointSparsity s;
  law.sparsity(2, s);
  EXPECT_TRUE(s.tau(0, 1));
  EXPECT_FALSE(s.tau(0, 0));
  EXPECT_FALSE(s.q.any() || s.qd.any() || s.qdd.any());
  test::expectConstraintDerivativesMatch(law, p);
}

TEST(UnactuatedDynamics, AFullyActuatedModelGivesZeroRowsAndStillWorksInAProblem) {
  auto model = Model::load(test::modelPath("double_pendulum.osim"));
  UnactuatedDynamics law;
  law.initialize(ProblemInfo{*model, 0, 1, false});
  EXPECT_EQ(law.numRows(), 0);
  LocalPoint p(*model, Eigen::Vector2d(0.3, 0.9), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  test::expectConstraintDerivativesMatch(law, p);

  PiecewiseLinear mesh;
  mesh.num_intervals = 6;
  Effort effort;
  PoseAtTime start;
  start.coordinates = std::vector<std::string>{"q1", "q2"};
  start.values = std::vector<double>{0, 0};
  SpacetimeProblem with(*model, mesh, {&effort}, {&law, &start}, SpacetimeProblem::TimeSettings{});
  PiecewiseLinear mesh2;
  mesh2.num_intervals = 6;
  SpacetimeProblem without(*model, mesh2, {&effort}, {&start}, SpacetimeProblem::TimeSettings{});
  EXPECT_EQ(with.numConstraints(), without.numConstraints());
  const Eigen::VectorXd x = with.initialGuess();
  Eigen::VectorXd g, J, lo, hi, H;
  with.constraints(x, g);
  with.jacobianValues(x, J);
  with.constraintBounds(lo, hi);
  with.hessianValues(x, 1.0, Eigen::VectorXd::Ones(with.numConstraints()), H);
  EXPECT_EQ(g.size(), with.numConstraints());
}

TEST(UnactuatedDynamics, EveryPathRowTouchesOnlyItsPointInAProblem) {
  auto model = pendubot();
  PiecewiseLinear mesh;
  mesh.num_intervals = 5;
  Effort effort;
  UnactuatedDynamics law;
  SpacetimeProblem problem(*model, mesh, {&effort}, {&law}, SpacetimeProblem::TimeSettings{});
  // 4 interior nodes, one row each.
  ASSERT_GE(problem.numConstraints(), 4);
  std::vector<int> rows, cols;
  problem.jacobianStructure(rows, cols);
  for (size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] >= 4) continue;
    // Row r is at interior node r + 1: it touches nodes r, r + 1, r + 2 (2 coordinates each).
    const int node = cols[k] / 2;
    EXPECT_GE(node, rows[k]);
    EXPECT_LE(node, rows[k] + 2);
  }
  const std::string name = constraintRowText(problem.describeConstraint(0, problem.initialGuess()));
  EXPECT_NE(name.find("q2 generalized force"), std::string::npos) << name;
}

TEST(UnactuatedDynamics, APendubotMovesItsPassiveElbowByDynamicsAlone) {
  // Shoulder from hanging at rest to 0.5 rad further in 1 s on the least shoulder effort; the
  // elbow is free at the end and has no torque anywhere.
  auto model = pendubot();
  PiecewiseLinear mesh;
  mesh.num_intervals = 20;
  Effort effort;
  PoseAtTime start, end;
  start.coordinates = std::vector<std::string>{"q1", "q2"};
  start.values = std::vector<double>{-M_PI / 2, 0};
  start.speeds = std::vector<double>{0, 0};
  end.setName("end");
  end.time = std::string("end");
  end.coordinates = std::vector<std::string>{"q1"};
  end.values = std::vector<double>{-M_PI / 2 + 0.5};
  UnactuatedDynamics law;
  SpacetimeProblem problem(*model, mesh, {&effort}, {&law, &start, &end}, SpacetimeProblem::TimeSettings{});
  IpoptSolver ipopt;
  const SolverResult r = ipopt.solve(problem);
  ASSERT_TRUE(r.success) << r.status;
  const Trajectory s = problem.solution(r.x);
  const Eigen::VectorXd tau2 = s.column("/jointset/elbow/q2/generalized_force");
  const Eigen::VectorXd q2 = s.column("/jointset/elbow/q2/value");
  for (int k = 1; k < tau2.size() - 1; ++k) EXPECT_NEAR(tau2[k], 0, 1e-6) << "node " << k;
  EXPECT_GT(q2.cwiseAbs().maxCoeff(), 1e-2);  // the elbow did swing
  std::cout << "pendubot: " << r.iterations << " iterations, objective " << r.objective << "\n";
}

}  // namespace
}  // namespace spacetime
