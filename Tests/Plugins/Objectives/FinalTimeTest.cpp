#include "Plugins/Objectives/FinalTime.h"

#include <gtest/gtest.h>

#include "Core/Problem/SpacetimeProblem.h"
#include "Plugins/Constraints/GeneralizedForceBounds.h"
#include "Plugins/Constraints/PoseAtTime.h"
#include "Plugins/Parameterizations/PiecewiseLinear.h"
#include "Plugins/Solvers/IpoptSolver.h"
#include "Tests/Plugins/TermTestSupport.h"

namespace spacetime {
namespace {

TEST(FinalTime, IsTheFinalTimeAsAnEndpointTermOnly) {
  FinalTime t;
  EXPECT_FALSE(t.hasIntegral());
  EXPECT_FALSE(t.integrandUsesTau());
  EXPECT_DOUBLE_EQ(t.endpoint(0.5, 2.25), 2.25);
  EXPECT_DOUBLE_EQ(t.endpointDerivative(0.5, 2.25), 1);
}

/// The sliding mass (2 kg, no gravity) from x = 0 to 1 m, at rest at both ends, |F| <= 50 N, in
/// least time. Continuous optimum: bang-bang at a = 25 m/s^2, tf = 2 sqrt(1 m / 25 m/s^2) = 0.4 s.
struct MinimumTime {
  std::unique_ptr<Model> model = Model::load(test::modelPath("sliding_mass.osim"));
  PiecewiseLinear mesh;
  FinalTime time;
  PoseAtTime start, end;
  GeneralizedForceBounds force;
  std::unique_ptr<SpacetimeProblem> problem;
  explicit MinimumTime(int intervals) {
    mesh.num_intervals = intervals;
    start.coordinates = std::vector<std::string>{"x"};
    start.values = std::vector<double>{0};
    start.speeds = std::vector<double>{0};
    end.setName("end");
    end.time = std::string("end");
    end.coordinates = std::vector<std::string>{"x"};
    end.values = std::vector<double>{1};
    end.speeds = std::vector<double>{0};
    force.coordinates = std::vector<std::string>{"x"};
    force.lower = std::vector<double>{-50};
    force.upper = std::vector<double>{50};
    SpacetimeProblem::TimeSettings times;
    times.initialTime = 0;
    times.finalTime = 1;
    times.freeFinalTime = true;
    times.finalTimeLower = 0.1;
    times.finalTimeUpper = 2;
    problem = std::make_unique<SpacetimeProblem>(*model, mesh, std::vector<Objective*>{&time},
                                                 std::vector<Constraint*>{&start, &end, &force}, times);
  }
};

TEST(FinalTime, GradientIsOneOnTheFinalTimeAndZeroElsewhere) {
  MinimumTime m(10);
  Eigen::VectorXd g;
  const Eigen::VectorXd x = m.problem->initialGuess();
  m.problem->objectiveGradient(x, g);
  ASSERT_EQ(g.size(), m.problem->numVariables());
  EXPECT_DOUBLE_EQ(g[g.size() - 1], 1);
  EXPECT_EQ(g.head(g.size() - 1).cwiseAbs().maxCoeff(), 0);
  EXPECT_DOUBLE_EQ(m.problem->objective(x), m.problem->finalTime(x));
}

TEST(FinalTime, ConstraintJacobianWithTheFreeFinalTimeEqualsDifferencesOfTheWholeVector) {
  // The force bound rows depend on tf through q'' = A x / (tf - t0)^2: the chained Jacobian,
  // tf column included, against differences of the whole decision vector (test only).
  MinimumTime m(6);
  Eigen::VectorXd x = m.problem->initialGuess();
  for (int j = 0; j < x.size() - 1; ++j) x[j] += 0.1 * std::sin(3.0 * j);
  x[x.size() - 1] = 0.7;
  std::vector<int> rows, cols;
  m.problem->jacobianStructure(rows, cols);
  Eigen::VectorXd values;
  m.problem->jacobianValues(x, values);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m.problem->numConstraints(), x.size());
  for (size_t k = 0; k < rows.size(); ++k) J(rows[k], cols[k]) += values[k];
  Eigen::VectorXd plus, minus;
  for (int j = 0; j < x.size(); ++j) {
    const double h = 1e-6, xj = x[j];
    x[j] = xj + h;
    m.problem->constraints(x, plus);
    x[j] = xj - h;
    m.problem->constraints(x, minus);
    x[j] = xj;
    const Eigen::VectorXd column = (plus - minus) / (2 * h);
    EXPECT_LT((J.col(j) - column).cwiseAbs().maxCoeff(), 1e-5 * std::max(1.0, column.cwiseAbs().maxCoeff()))
        << "variable " << j;
  }
}

TEST(FinalTime, SlidingMassMinimumTimeIsBangBang) {
  const int N = 40;
  MinimumTime m(N);
  IpoptSolver ipopt;
  ipopt.hessian_approximation = std::string("limited-memory");
  const SolverResult r = ipopt.solve(*m.problem);
  ASSERT_TRUE(r.success) << r.status;
  const double tf = m.problem->finalTime(r.x);
  // The discrete problem (PiecewiseLinear, 39 interior nodes): 19 nodes at +25 m/s^2, one at 0,
  // 19 at -25 gives sum of node steps 25 h^2 * 380 = 1 m, so tf = 40 h = 0.41039 s; the
  // continuous optimum is 0.4 s (first-order mesh error).
  const double discrete = N / std::sqrt(25.0 * 380.0);
  EXPECT_NEAR(tf, discrete, 1e-4) << "iterations " << r.iterations;
  EXPECT_NEAR(tf, 0.4, 0.4 * 0.03);
  // Bang-bang: the force sits at its bounds except at the switch.
  const Trajectory s = m.problem->solution(r.x);
  const Eigen::VectorXd F = s.column("/jointset/slider/x/generalized_force");
  int saturated = 0;
  for (int k = 1; k < F.size() - 1; ++k) {
    saturated += std::abs(std::abs(F[k]) - 50) < 0.5;
    EXPECT_LE(std::abs(F[k]), 50 + 1e-4) << "node " << k;
  }
  EXPECT_GE(saturated, N - 4);
  RecordProperty("final_time", std::to_string(tf));
  RecordProperty("iterations", std::to_string(r.iterations));
  std::cout << "sliding mass min time: tf = " << tf << " s, " << r.iterations << " iterations, " << r.seconds
            << " s\n";
}

}  // namespace
}  // namespace spacetime
