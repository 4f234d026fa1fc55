#include "Plugins/Constraints/MarkerAtTime.h"

#include <gtest/gtest.h>

#include <cmath>

#include "Core/Problem/SpacetimeProblem.h"
#include "Plugins/Constraints/PoseAtTime.h"
#include "Plugins/Objectives/Effort.h"
#include "Plugins/Parameterizations/PiecewiseLinear.h"
#include "Plugins/Solvers/IpoptSolver.h"
#include "Tests/Plugins/TermTestSupport.h"

namespace spacetime {
namespace {

using test::LocalPoint;

TEST(MarkerAtTime, RowsAreTheMarkersGroundPositionAlongTheChosenAxes) {
  auto model = Model::load(test::modelPath("double_pendulum.osim"));
  MarkerAtTime m;
  m.marker = std::string("tip");
  m.axes = std::vector<std::string>{"y", "x"};
  m.position = std::vector<double>{0.5, -0.25};
  m.time = std::string("0.5");
  m.initialize(ProblemInfo{*model, 0, 1, false});
  ASSERT_EQ(m.numRows(), 2);
  ASSERT_EQ(m.times().size(), 1u);
  EXPECT_EQ(m.times()[0].kind, TimePoint::Kind::Seconds);
  EXPECT_EQ(m.times()[0].seconds, 0.5);
  EXPECT_EQ(m.rowName(0), "tip y position");
  Eigen::VectorXd lo, hi;
  m.bounds(lo, hi);
  EXPECT_EQ(lo, Eigen::Vector2d(0.5, -0.25));
  EXPECT_EQ(hi, lo);
  const double q1 = 0.4, q2 = -1.1;
  LocalPoint p(*model, Eigen::Vector2d(q1, q2), Eigen::Vector2d(0.5, 0.2), Eigen::Vector2d(-1, 3));
  Eigen::VectorXd v(2);
  m.evaluate(p.state(), v);
  // Two unit links: tip = (cos q1 + cos(q1 + q2), sin q1 + sin(q1 + q2)).
  EXPECT_NEAR(v[0], std::sin(q1) + std::sin(q1 + q2), 1e-12);
  EXPECT_NEAR(v[1], std::cos(q1) + std::cos(q1 + q2), 1e-12);
  PointJacobian J;
  m.jacobian(p.state(), J);
  EXPECT_NEAR(J.q(0, 0), std::cos(q1) + std::cos(q1 + q2), 1e-12);
  EXPECT_NEAR(J.q(0, 1), std::cos(q1 + q2), 1e-12);
  EXPECT_NEAR(J.q(1, 1), -std::sin(q1 + q2), 1e-12);
  test::expectConstraintDerivativesMatch(m, p);
}

TEST(MarkerAtTime, AllThreeAxesByDefault) {
  auto model = Model::load(test::modelPath("double_pendulum.osim"));
  MarkerAtTime m;
  m.marker = std::string("elbow_point");
  m.position = std::vector<double>{0, 1, 0};
  m.initialize(ProblemInfo{*model, 0, 1, false});
  ASSERT_EQ(m.numRows(), 3);
  EXPECT_EQ(m.times()[0].kind, TimePoint::Kind::End);
  LocalPoint p(*model, Eigen::Vector2d(0.7, 0.2), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  Eigen::VectorXd v(3);
  m.evaluate(p.state(), v);
  EXPECT_NEAR(v[0], std::cos(0.7), 1e-12);
  EXPECT_NEAR(v[1], std::sin(0.7), 1e-12);
  EXPECT_NEAR(v[2], 0, 1e-12);
  test::expectConstraintDerivativesMatch(m, p);
}

TEST(MarkerAtTime, BadPropertiesAreInputErrors) {
  auto model = Model::load(test::modelPath("double_pendulum.osim"));
  const ProblemInfo info{*model, 0, 1, false};
  {
    MarkerAtTime m;
    m.marker = std::string("tipp");
    m.position = std::vector<double>{0, 0, 0};
    test::expectInputError([&] { m.initialize(info); }, {"tipp", "did you mean 'tip'"});
  }
  {
    MarkerAtTime m;
    m.marker = std::string("tip");
    m.axes = std::vector<std::string>{"x", "w"};
    m.position = std::vector<double>{0, 0};
    test::expectInputError([&] { m.validate(); }, {"axis 'w'"});
  }
  {
    MarkerAtTime m;
    m.marker = std::string("tip");
    m.axes = std::vector<std::string>{"x", "x"};
    m.position = std::vector<double>{0, 0};
    test::expectInputError([&] { m.validate(); }, {"twice"});
  }
  {
    MarkerAtTime m;
    m.marker = std::string("tip");
    m.axes = std::vector<std::string>{"x", "y"};
    m.position = std::vector<double>{0, 0, 0};
    test::expectInputError([&] { m.validate(); }, {"position", "expected 2"});
  }
  {
    MarkerAtTime m;
    m.marker = std::string("tip");
    m.position = std::vector<double>{0, 0, 0};
    m.time = std::string("middle");
    test::expectInputError([&] { m.validate(); }, {"'start', 'end'"});
  }
  {
    MarkerAtTime m;
    m.marker = std::string("tip");
    m.position = std::vector<double>{0, 0, 0};
    m.time = std::string("0.5");
    test::expectInputError([&] { m.initialize(ProblemInfo{*model, 0, 1, true}); }, {"fixed final time"});
    test::expectInputError([&] { m.initialize(ProblemInfo{*model, 0, 0.25, false}); }, {"outside"});
  }
  {
    MarkerAtTime m;
    m.marker = std::string("tip");
    test::expectInputError([&] { m.initialize(info); }, {"position", "expected 3"});
  }
}

TEST(MarkerAtTime, ThePendulumsTipReachesATarget) {
  // From hanging at rest (q = -pi/2, tip at (0, -1)) to the tip at (1, 0) (q = 0) in 1 s.
  auto model = Model::load(test::modelPath("pendulum.osim"));
  PiecewiseLinear mesh;
  mesh.num_intervals = 20;
  Effort effort;
  PoseAtTime start;
  start.coordinates = std::vector<std::string>{"q"};
  start.values = std::vector<double>{-M_PI / 2};
  start.speeds = std::vector<double>{0};
  MarkerAtTime reach;
  reach.marker = std::string("tip");
  reach.axes = std::vector<std::string>{"x", "y"};
  reach.position = std::vector<double>{1, 0};
  SpacetimeProblem problem(*model, mesh, {&effort}, {&start, &reach}, SpacetimeProblem::TimeSettings{});
  // Hanging straight down, the tip's y does not change to first order (a singular Jacobian row):
  // start from a swing towards the target instead (node values, one coordinate).
  problem.setInitialGuess(Eigen::VectorXd::LinSpaced(21, -M_PI / 2, -0.5));
  IpoptSolver ipopt;
  const SolverResult r = ipopt.solve(problem);
  ASSERT_TRUE(r.success) << r.status;
  const Trajectory s = problem.solution(r.x);
  const Eigen::VectorXd q = s.column("/jointset/pin/q/value");
  const double qEnd = q[q.size() - 1];
  auto data = model->createData();
  const Eigen::Vector3d tip = model->markerPosition(*data, Eigen::VectorXd::Constant(1, qEnd), model->markerIndex("tip"));
  EXPECT_NEAR(tip.x(), 1, 1e-6);
  EXPECT_NEAR(tip.y(), 0, 1e-6);
  EXPECT_NEAR(std::remainder(qEnd, 2 * M_PI), 0, 1e-5);
  std::cout << "pendulum reach: " << r.iterations << " iterations, objective " << r.objective << "\n";
}

}  // namespace
}  // namespace spacetime
