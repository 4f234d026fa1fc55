// Periodicity: a multi-point constraint over the start and end points.
#include <gtest/gtest.h>

#include <random>

#include "Core/Model/Model.h"
#include "Core/Problem/SpacetimeProblem.h"
#include "Plugins/Constraints/Periodicity.h"
#include "Plugins/Constraints/PoseAtTime.h"
#include "Plugins/Contact/ContactPhase.h"
#include "Plugins/Objectives/Effort.h"
#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"
#include "Plugins/Solvers/IpoptSolver.h"
#include "Tests/Plugins/TermTestSupport.h"
#include "Tests/Support/ProblemRows.h"

namespace spacetime {
namespace {

using test::modelPath;

/// The double pendulum: both coordinates periodic in value (q1 with `offset`) and speed, a pose at
/// the start and one half way.
struct PeriodicDoublePendulum {
  std::unique_ptr<Model> model = Model::load(modelPath("double_pendulum.osim"));
  HermiteSimpsonCollocation mesh;
  Effort effort;
  PoseAtTime start, half;
  Periodicity cycle;
  std::unique_ptr<SpacetimeProblem> problem;
  explicit PeriodicDoublePendulum(bool freeFinalTime = false, double offset = 2 * M_PI) {
    mesh.num_intervals = 20;
    start.coordinates = std::vector<std::string>{"q1", "q2"};
    start.values = std::vector<double>{-M_PI / 2, 0};
    half.setName("half");
    half.time = std::string(freeFinalTime ? "end" : "0.5");
    half.coordinates = std::vector<std::string>{"q2"};
    half.values = std::vector<double>{0.5};
    cycle.coordinates = std::vector<std::string>{"q1", "q2"};
    cycle.speeds = true;
    cycle.value_offsets = std::vector<double>{offset, 0};
    SpacetimeProblem::TimeSettings times;
    if (freeFinalTime) {
      times.freeFinalTime = true;
      times.finalTimeLower = 0.5;
      times.finalTimeUpper = 2;
    }
    problem = std::make_unique<SpacetimeProblem>(*model, mesh, std::vector<Objective*>{&effort},
                                                 std::vector<Constraint*>{&start, &half, &cycle}, times);
  }
};

Eigen::MatrixXd dense(NonlinearProgram& p, const Eigen::VectorXd& x) {
  std::vector<int> rows, cols;
  p.jacobianStructure(rows, cols);
  Eigen::VectorXd values;
  p.jacobianValues(x, values);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(p.numConstraints(), p.numVariables());
  for (size_t k = 0; k < rows.size(); ++k) J(rows[k], cols[k]) += values[k];
  return J;
}

TEST(Periodicity, JacobianEqualsDifferencesOfTheWholeVectorWithFixedAndFreeFinalTime) {
  for (bool freeFinalTime : {false, true}) {
    PeriodicDoublePendulum f(freeFinalTime);
    NonlinearProgram& p = *f.problem;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::VectorXd x = p.initialGuess();
    for (int i = 0; i < x.size(); ++i) x[i] += 0.1 * u(rng);
    const Eigen::MatrixXd J = dense(p, x);
    Eigen::VectorXd plus, minus;
    for (int j = 0; j < x.size(); ++j) {
      const double h = 1e-6, xj = x[j];
      x[j] = xj + h;
      p.constraints(x, plus);
      x[j] = xj - h;
      p.constraints(x, minus);
      x[j] = xj;
      const Eigen::VectorXd column = (plus - minus) / (2 * h);
      EXPECT_LT((J.col(j) - column).cwiseAbs().maxCoeff(), 1e-5 * std::max(1.0, column.cwiseAbs().maxCoeff()))
          << "column " << j << (freeFinalTime ? " (free final time)" : "");
    }
  }
}

TEST(Periodicity, AnalyticJacobianEqualsItsDefaultDifferences) {
  PeriodicDoublePendulum f;
  Eigen::VectorXd a(2), ad(2), add(2), tau = Eigen::VectorXd::Zero(2), b(2), bd(2), bdd(2);
  a << 0.1, 0.2;
  ad << -0.3, 0.4;
  add << 1, 2;
  b << 0.5, -0.6;
  bd << 0.7, 0.8;
  bdd << 3, 4;
  auto data = f.model->createData();
  const std::vector<PointState> points{{0, a, ad, add, tau, *f.model, *data}, {1, b, bd, bdd, tau, *f.model, *data}};
  std::vector<PointJacobian> analytic, differences;
  f.cycle.jacobian(points, analytic);
  f.cycle.MultiPointConstraint::jacobian(points, differences);
  for (int k = 0; k < 2; ++k) {
    EXPECT_LT((analytic[k].q - differences[k].q).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT((analytic[k].qd - differences[k].qd).cwiseAbs().maxCoeff(), 1e-8);
  }
  Eigen::VectorXd values(f.cycle.numRows());
  f.cycle.evaluate(points, values);
  EXPECT_DOUBLE_EQ(values[0], 0.5 - 0.1);
  EXPECT_DOUBLE_EQ(values[3], 0.8 - 0.4);
  Eigen::VectorXd lower, upper;
  f.cycle.bounds(lower, upper);
  EXPECT_EQ(lower, upper);
  EXPECT_DOUBLE_EQ(lower[0], 2 * M_PI);
  EXPECT_DOUBLE_EQ(lower[1], 0);
}

TEST(Periodicity, ASolvedSwingEndsAsItStarts) {
  // The elbow must reach 0.5 rad half way and come back, ending with the speeds it started with.
  PeriodicDoublePendulum f(false, 0.0);
  IpoptSolver solver;
  const SolverResult r = solver.solve(*f.problem);
  ASSERT_TRUE(r.success) << r.status;
  const Trajectory s = f.problem->solution(r.x);
  const int last = s.numRows() - 1;
  const int q1 = s.columnIndex("/jointset/shoulder/q1/value"), q2 = s.columnIndex("/jointset/elbow/q2/value");
  const int u1 = s.columnIndex("/jointset/shoulder/q1/speed"), u2 = s.columnIndex("/jointset/elbow/q2/speed");
  EXPECT_NEAR(s.value(last, q1) - s.value(0, q1), 0, 1e-7);
  EXPECT_NEAR(s.value(last, q2) - s.value(0, q2), 0, 1e-7);
  EXPECT_NEAR(s.value(last, u1) - s.value(0, u1), 0, 1e-7);
  EXPECT_NEAR(s.value(last, u2) - s.value(0, u2), 0, 1e-7);
  EXPECT_GT(std::abs(s.value(0, u2)), 0.1);  // a real swing: not at rest at the ends
}

TEST(Periodicity, TheGeneratedGuessAdvancesACoordinateWithAnOffsetUniformly) {
  // q1 starts at -pi/2 (the start pose) and must end 2 pi further on: the guess ramps it there
  // linearly in time and so meets the value row; q2 keeps its hinted course.
  PeriodicDoublePendulum f;
  const Eigen::VectorXd x = f.problem->generateInitialGuess();
  const Trajectory g = f.problem->solution(x);
  const int q1 = g.columnIndex("/jointset/shoulder/q1/value"), q2 = g.columnIndex("/jointset/elbow/q2/value");
  const int last = g.numRows() - 1;
  EXPECT_NEAR(g.value(0, q1), -M_PI / 2, 1e-9);
  EXPECT_NEAR(g.value(last, q1) - g.value(0, q1), 2 * M_PI, 1e-9);
  for (int k = 0; k <= last; ++k)
    EXPECT_NEAR(g.value(k, q1), -M_PI / 2 + 2 * M_PI * g.times()[k], 1e-9) << g.times()[k];
  EXPECT_NEAR(g.value(last, q2), 0.5, 1e-9);  // its hint half way, held: no offset, no ramp
  // A guess that already advances (a pose hint at the end) gets only what is missing.
  PeriodicDoublePendulum hinted;
  hinted.half.time = std::string("end");
  hinted.half.coordinates = std::vector<std::string>{"q1"};
  hinted.half.values = std::vector<double>{M_PI / 2};  // half of the 2 pi advance hinted already
  hinted.problem = std::make_unique<SpacetimeProblem>(*hinted.model, hinted.mesh, std::vector<Objective*>{&hinted.effort},
                                                      std::vector<Constraint*>{&hinted.start, &hinted.half, &hinted.cycle},
                                                      SpacetimeProblem::TimeSettings{});
  const Trajectory h = hinted.problem->solution(hinted.problem->generateInitialGuess());
  EXPECT_NEAR(h.value(h.numRows() - 1, q1) - h.value(0, q1), 2 * M_PI, 1e-9);
}

TEST(Periodicity, WithContactForcesEachGroundMarkerEndsWithTheForceItStartsWith) {
  // The lamp on heel and toe on [0, 0.3] s and on its heel alone on [0.7, 1] s. The heel's force
  // at the end equals its force at the start, along the ground and up (the out-of-plane component
  // is fixed at zero and drops out); the toe, down at the start and not at the end, starts with
  // no force.
  auto model = Model::load(modelPath("luxo.osim"));
  HermiteSimpsonCollocation mesh;
  mesh.num_intervals = 10;
  ContactPhase stance, landing;
  stance.setName("stance");
  stance.markers = std::vector<std::string>{"heel", "toe"};
  stance.time_interval = std::vector<double>{0, 0.3};
  landing.setName("landing");
  landing.markers = std::vector<std::string>{"heel"};
  landing.time_interval = std::vector<double>{0.7, 1};
  Periodicity cycle;
  cycle.coordinates = std::vector<std::string>{"q_lower"};
  Effort effort;
  for (bool forces : {false, true}) {
    cycle.contact_forces = forces;
    SpacetimeProblem problem(*model, mesh, {&effort}, {&stance, &landing, &cycle}, SpacetimeProblem::TimeSettings{0, 1});
    int heelRows = 0, toeRows = 0;
    for (const auto& [row, r] : test::namedRows(problem)) {
      if (!test::allNamed(r, "force_") || r.lower != 0 || r.upper != 0) continue;
      const auto& e = r.entries;
      if (test::equatesTwo(r, "heel force_") && e[0].first.find("'stance'") != std::string::npos &&
          e[0].first.find("t = 0 s") != std::string::npos &&
          e[1].first.find("'landing'") != std::string::npos && e[1].first.find("t = 1 s") != std::string::npos)
        ++heelRows;
      if (test::allNamed(r, "toe force_") && e.size() == 1 && e[0].first.find("t = 0 s") != std::string::npos) ++toeRows;
    }
    EXPECT_EQ(heelRows, forces ? 2 : 0);
    EXPECT_EQ(toeRows, forces ? 2 : 0);
  }
}

TEST(Periodicity, ContactForcesWithoutAContactPhaseAreAnInputError) {
  auto model = Model::load(modelPath("double_pendulum.osim"));
  HermiteSimpsonCollocation mesh;
  mesh.num_intervals = 10;
  Periodicity cycle;
  cycle.coordinates = std::vector<std::string>{"q1"};
  cycle.contact_forces = true;
  Effort effort;
  try {
    SpacetimeProblem problem(*model, mesh, {&effort}, {&cycle}, SpacetimeProblem::TimeSettings{0, 1});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no contact phase"), std::string::npos) << e.what();
  }
}

TEST(Periodicity, BadPropertiesAreInputErrors) {
  auto model = Model::load(modelPath("double_pendulum.osim"));
  const ProblemInfo info{*model, 0, 1, false};
  Periodicity wrongName;
  wrongName.coordinates = std::vector<std::string>{"q3"};
  EXPECT_THROW(wrongName.initialize(info), InputError);
  Periodicity offsets;
  offsets.coordinates = std::vector<std::string>{"q1", "q2"};
  offsets.value_offsets = std::vector<double>{1};
  EXPECT_THROW(offsets.initialize(info), InputError);
  Periodicity nothing;
  nothing.coordinates = std::vector<std::string>{"q1"};
  nothing.values = false;
  EXPECT_THROW(nothing.initialize(info), InputError);
}

}  // namespace
}  // namespace spacetime
