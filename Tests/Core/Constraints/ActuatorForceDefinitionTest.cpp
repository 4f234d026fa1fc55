// ActuatorForceDefinition and the transcription's force variables (TranscriptionOptions):
// tau of each actuated coordinate a variable at every evaluation point, held to inverse dynamics.
#include "Core/Constraints/ActuatorForceDefinition.h"

#include <gtest/gtest.h>

#include "Core/Common/Error.h"
#include "Core/Constraints/UnactuatedDynamics.h"
#include "Core/Problem/SpacetimeProblem.h"
#include "Core/Tool/Diagnostics.h"
#include "Plugins/Constraints/GeneralizedForceBounds.h"
#include "Plugins/Constraints/PoseAtTime.h"
#include "Plugins/Contact/ContactPhase.h"
#include "Plugins/Objectives/Effort.h"
#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"
#include "Plugins/Solvers/IpoptSolver.h"
#include "Tests/Plugins/TermTestSupport.h"
#include "Tests/Support/HessianChecks.h"

namespace spacetime {
namespace {

using test::modelPath;
using test::randomPoint;

const TranscriptionOptions kForceVariables{true};

TEST(ActuatorForceDefinition, OneRowPerActuatedCoordinateHoldingItsVariableToInverseDynamics) {
  auto model = Model::load(modelPath("double_pendulum.osim"));
  ActuatorForceDefinition definition({0, 1});
  definition.initialize(ProblemInfo{*model, 0, 1, false});
  ASSERT_EQ(definition.numRows(), 2);
  EXPECT_EQ(definition.rowName(1), "q2 generalized force variable minus inverse dynamics");
  test::LocalPoint p(*model, Eigen::Vector2d(0.3, 0.9), Eigen::Vector2d(-0.5, 1.1), Eigen::Vector2d(2.0, -0.7));
  const Eigen::VectorXd inverseDynamics = p.tau;
  const Eigen::VectorXd variables(Eigen::Vector2d(4.0, -3.0));
  const PointState state{0.3, p.q, p.qd, p.qdd, variables, *model, *p.data, &inverseDynamics};
  Eigen::VectorXd rows(2);
  definition.evaluate(state, rows);
  EXPECT_DOUBLE_EQ(rows[0], 4.0 - inverseDynamics[0]);
  EXPECT_DOUBLE_EQ(rows[1], -3.0 - inverseDynamics[1]);
  PointJacobian J;
  definition.jacobian(state, J);
  EXPECT_EQ(J.tau, Eigen::Matrix2d::Identity());
  EXPECT_EQ(J.inverseDynamics, -Eigen::Matrix2d::Identity());
  EXPECT_TRUE(J.q.isZero(0) && J.qd.isZero(0) && J.qdd.isZero(0));
  PointSparsity s;
  definition.sparsity(2, s);
  EXPECT_TRUE(s.tau(1, 1) && s.inverseDynamics(1, 1) && !s.tau(1, 0));
  EXPECT_TRUE(s.needsTau());
  // Where tau is inverse dynamics itself there is nothing to define.
  EXPECT_THROW(definition.evaluate(p.state(), rows), Error);
}

/// The double pendulum swing-up on Hermite-Simpson with torque bounds, stated either way.
struct PendulumSwingUp {
  explicit PendulumSwingUp(const TranscriptionOptions& options, int intervals = 10) {
    mesh.num_intervals = intervals;
    limits.coordinates = std::vector<std::string>{"q1", "q2"};
    limits.lower = std::vector<double>{-60, -60};
    limits.upper = std::vector<double>{60, 60};
    start.coordinates = std::vector<std::string>{"q1", "q2"};
    start.values = std::vector<double>{-M_PI / 2, 0};
    start.speeds = std::vector<double>{0, 0};
    end.setName("end");
    end.time = std::string("end");
    end.coordinates = std::vector<std::string>{"q1", "q2"};
    end.values = std::vector<double>{M_PI / 2, 0};
    end.speeds = std::vector<double>{0, 0};
    problem = std::make_unique<SpacetimeProblem>(*model, mesh, std::vector<Objective*>{&effort},
                                                 std::vector<Constraint*>{&limits, &start, &end},
                                                 SpacetimeProblem::TimeSettings{}, options);
  }
  std::unique_ptr<Model> model = Model::load(modelPath("double_pendulum.osim"));
  HermiteSimpsonCollocation mesh;
  Effort effort;
  GeneralizedForceBounds limits;
  PoseAtTime start, end;
  std::unique_ptr<SpacetimeProblem> problem;
};

TEST(ForceVariables, EachEvaluationPointGetsOneVariablePerActuatedCoordinateAndTheGuessMeetsTheirRows) {
  PendulumSwingUp implicit({}), lifted(kForceVariables);
  const int points = lifted.problem->numEvaluationPoints();
  EXPECT_EQ(lifted.problem->numVariables(), implicit.problem->numVariables() + 2 * points);
  EXPECT_EQ(lifted.problem->numConstraints(), implicit.problem->numConstraints() + 2 * points);
  EXPECT_NE(lifted.problem->variableName(lifted.problem->numVariables() - 1).find("generalized force of q2"),
            std::string::npos);
  // The guess's force variables are its inverse dynamics: the same motion, every row the same.
  Eigen::VectorXd gi, gl;
  implicit.problem->constraints(implicit.problem->initialGuess(), gi);
  lifted.problem->constraints(lifted.problem->initialGuess(), gl);
  EXPECT_LT(gl.tail(2 * points).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_DOUBLE_EQ(lifted.problem->objective(lifted.problem->initialGuess()),
                   implicit.problem->objective(implicit.problem->initialGuess()));
}

TEST(ForceVariables, ABoundOnAnActuatedForceTouchesOnlyItsVariable) {
  PendulumSwingUp lifted(kForceVariables);
  SpacetimeProblem& p = *lifted.problem;
  std::vector<int> rows, cols;
  p.jacobianStructure(rows, cols);
  const int firstForceVariable = p.numVariables() - 2 * p.numEvaluationPoints();
  int boundEntries = 0;
  for (size_t k = 0; k < rows.size(); ++k) {
    const std::string row = constraintRowText(p.describeConstraint(rows[k], p.initialGuess()));
    if (row.find("torque") == std::string::npos && row.find("GeneralizedForceBounds") == std::string::npos) continue;
    ++boundEntries;
    EXPECT_GE(cols[k], firstForceVariable) << row;
  }
  EXPECT_EQ(boundEntries, 2 * p.numEvaluationPoints());  // one entry per bound row
}

TEST(ForceVariables, GradientJacobianAndExactHessianEqualDifferencesWithContactForces) {
  // The lamp standing, its base unactuated: force variables on its actuated joints, inverse
  // dynamics with the contact forces in the definition's rows and in the law's.
  auto model = Model::load(modelPath("luxo.osim"));
  HermiteSimpsonCollocation mesh;
  mesh.num_intervals = 3;
  Effort effort;
  UnactuatedDynamics physics;
  ContactPhase ground;
  ground.markers = std::vector<std::string>{"heel", "toe"};
  ground.time_interval = std::vector<double>{0, 0.5};
  ground.ground_points = std::vector<double>{-0.1, 0, 0.1, 0};
  ground.num_force_intervals = 2;
  SpacetimeProblem problem(*model, mesh, {&effort}, {&physics, &ground}, SpacetimeProblem::TimeSettings{0, 0.5},
                           kForceVariables);
  NonlinearProgram& p = problem;
  const Eigen::VectorXd x = p.initialGuess() + 0.2 * randomPoint(p.numVariables(), 41);
  // Gradient and Jacobian (on its structure, zero elsewhere) against central differences.
  const DerivativeCheckReport check = checkDerivatives(p, x, DerivativeCheckOptions{});
  EXPECT_TRUE(check.passed) << formatDerivativeCheck(check, DerivativeCheckOptions{}.tolerance);
  const Eigen::VectorXd lambda = randomPoint(p.numConstraints(), 42);
  p.setHessianKind(NonlinearProgram::HessianKind::Exact);
  const Eigen::MatrixXd H = test::denseLagrangianHessian(p, x, 0.6, lambda);
  const Eigen::MatrixXd reference = test::lagrangianHessianByDifferences(p, x, 0.6, lambda, 1e-6);
  const double scale = reference.cwiseAbs().maxCoeff();
  EXPECT_LT((H - reference).cwiseAbs().maxCoeff(), 1e-5 * scale);
}

TEST(ForceVariables, TheSwingUpReachesTheSameOptimumStatedEitherWay) {
  PendulumSwingUp implicit({}, 20), lifted(kForceVariables, 20);
  IpoptSolver ipopt;
  ipopt.hessian_approximation = std::string("exact");
  const SolverResult a = ipopt.solve(*implicit.problem);
  const SolverResult b = ipopt.solve(*lifted.problem);
  ASSERT_TRUE(a.success) << a.status;
  ASSERT_TRUE(b.success) << b.status;
  EXPECT_NEAR(b.objective, a.objective, 1e-6 * a.objective);
  // The solution's generalized forces are inverse dynamics of its motion: the bound holds on them.
  const Trajectory s = lifted.problem->solution(b.x);
  EXPECT_LE(s.column("/jointset/shoulder/q1/generalized_force").cwiseAbs().maxCoeff(), 60 + 1e-6);
  std::cout << "swing-up: " << a.iterations << " iterations implicit, " << b.iterations << " with force variables\n";
}

}  // namespace
}  // namespace spacetime
