#include "Plugins/Objectives/JointSpringEffort.h"

#include <gtest/gtest.h>

#include "Core/Problem/ProblemInfo.h"
#include "Core/Problem/SpacetimeProblem.h"
#include "Plugins/Constraints/PoseAtTime.h"
#include "Plugins/Objectives/Effort.h"
#include "Plugins/Parameterizations/PiecewiseLinear.h"
#include "Plugins/Solvers/IpoptSolver.h"
#include "Tests/Plugins/TermTestSupport.h"

namespace spacetime {
namespace {

using test::LocalPoint;

struct SprungDoublePendulum {
  std::unique_ptr<Model> model = Model::load(test::modelPath("double_pendulum.osim"));
  JointSpringEffort springs;
  ProblemInfo info{*model, 0, 1, false};
  SprungDoublePendulum() {
    springs.coordinates = std::vector<std::string>{"q1", "q2"};
    springs.stiffness = std::vector<double>{2, 3};
    springs.rest_values = std::vector<double>{0.1, -0.2};
  }
};

TEST(JointSpringEffort, IsTheSquaredTorqueTheSpringsDoNotSupply) {
  SprungDoublePendulum f;
  f.springs.initialize(f.info);
  LocalPoint p(*f.model, Eigen::Vector2d(0.5, 0.3), Eigen::Vector2d(0.1, -0.4), Eigen::Vector2d(0.2, 0.7));
  p.tau = Eigen::Vector2d(1, -2);
  // (1 + 2 (0.5 - 0.1))^2 + (-2 + 3 (0.3 + 0.2))^2 = 1.8^2 + 0.5^2
  EXPECT_NEAR(f.springs.integrand(p.state()), 3.49, 1e-12);
}

TEST(JointSpringEffort, WithoutStiffnessIsEffort) {
  SprungDoublePendulum f;
  f.springs.stiffness = std::vector<double>{0, 0};
  f.springs.initialize(f.info);
  LocalPoint p(*f.model, Eigen::Vector2d(0.5, 0.3), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  EXPECT_NEAR(f.springs.integrand(p.state()), p.tau.squaredNorm(), 1e-12);
}

TEST(JointSpringEffort, AnalyticDerivativesEqualCentralDifferences) {
  SprungDoublePendulum f;
  f.springs.initialize(f.info);
  LocalPoint p(*f.model, Eigen::Vector2d(0.5, -1.1), Eigen::Vector2d(0.3, -0.4), Eigen::Vector2d(1.2, 0.7));
  test::expectObjectiveDerivativesMatch(f.springs, p);
}

TEST(JointSpringEffort, OnlyTheNamedCoordinatesCount) {
  SprungDoublePendulum f;
  f.springs.coordinates = std::vector<std::string>{"q2"};
  f.springs.stiffness = std::vector<double>{3};
  f.springs.rest_values = std::vector<double>{-0.2};
  f.springs.initialize(f.info);
  LocalPoint p(*f.model, Eigen::Vector2d(0.5, 0.3), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  p.tau = Eigen::Vector2d(100, -2);
  EXPECT_NEAR(f.springs.integrand(p.state()), 0.25, 1e-12);
  test::expectObjectiveDerivativesMatch(f.springs, p);
}

TEST(JointSpringEffort, BadPropertiesAreInputErrors) {
  {
    SprungDoublePendulum f;
    f.springs.coordinates = std::vector<std::string>{"q1", "q3"};
    test::expectInputError([&] { f.springs.initialize(f.info); }, {"q3", "did you mean"});
  }
  {
    SprungDoublePendulum f;
    f.springs.stiffness = std::vector<double>{2};
    test::expectInputError([&] { f.springs.initialize(f.info); }, {"stiffness", "expected 2"});
  }
  {
    SprungDoublePendulum f;
    f.springs.rest_values = std::vector<double>{0, 1, 2};
    test::expectInputError([&] { f.springs.initialize(f.info); }, {"rest_values", "expected 2"});
  }
  {
    SprungDoublePendulum f;
    f.springs.stiffness = std::vector<double>{2, -1};
    test::expectInputError([&] { f.springs.initialize(f.info); }, {">= 0"});
  }
  {
    SprungDoublePendulum f;
    f.springs.coordinates = std::vector<std::string>{};
    f.springs.stiffness = std::vector<double>{};
    f.springs.rest_values = std::vector<double>{};
    test::expectInputError([&] { f.springs.initialize(f.info); }, {"at least one coordinate"});
  }
}

TEST(JointSpringEffort, ASpringTunedToTheMotionMakesItNearlyFree) {
  // The sliding mass (2 kg) with a spring k = m pi^2 at rest value 0 swings x = cos(pi t) by
  // itself: from 1 m to -1 m, at rest at both ends, in 1 s. The optimum costs almost nothing
  // (the mesh's discrete oscillator is slightly detuned); without the spring (Effort) the
  // same transfer costs 12 m^2 d^2 / T^3 = 192 N^2 s.
  auto model = Model::load(test::modelPath("sliding_mass.osim"));
  auto solve = [&](Objective& objective) {
    PiecewiseLinear mesh;
    mesh.num_intervals = 40;
    PoseAtTime start, end;
    start.coordinates = std::vector<std::string>{"x"};
    start.values = std::vector<double>{1};
    start.speeds = std::vector<double>{0};
    end.setName("end");
    end.time = std::string("end");
    end.coordinates = std::vector<std::string>{"x"};
    end.values = std::vector<double>{-1};
    end.speeds = std::vector<double>{0};
    SpacetimeProblem problem(*model, mesh, {&objective}, {&start, &end}, SpacetimeProblem::TimeSettings{});
    IpoptSolver ipopt;
    const SolverResult r = ipopt.solve(problem);
    EXPECT_TRUE(r.success) << r.status;
    return r.objective;
  };
  JointSpringEffort springs;
  springs.coordinates = std::vector<std::string>{"x"};
  springs.stiffness = std::vector<double>{2 * M_PI * M_PI};
  springs.rest_values = std::vector<double>{0};
  Effort effort;
  const double withSprings = solve(springs), withoutSprings = solve(effort);
  EXPECT_NEAR(withoutSprings, 192, 192 * 0.1);
  EXPECT_LT(withSprings, 1e-2 * withoutSprings);
  std::cout << "sliding mass swing: with springs " << withSprings << ", without " << withoutSprings << "\n";
}

}  // namespace
}  // namespace spacetime
