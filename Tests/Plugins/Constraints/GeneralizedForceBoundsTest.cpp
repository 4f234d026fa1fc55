#include "Plugins/Constraints/GeneralizedForceBounds.h"

#include <gtest/gtest.h>

#include <limits>

#include "Tests/Plugins/TermTestSupport.h"

namespace spacetime {
namespace {

using test::LocalPoint;
using test::kInf;

TEST(GeneralizedForceBounds, DefaultsToTheActuatorsControlLimitsTimesOptimalForce) {
  auto model = Model::load(test::editedModel("pendulum.osim", "<optimal_force>1</optimal_force>",
                                             "<optimal_force>2</optimal_force><min_control>-3</min_control>"
                                             "<max_control>5</max_control>"));
  GeneralizedForceBounds b;
  b.initialize(ProblemInfo{*model, 0, 1, false});
  ASSERT_EQ(b.numRows(), 1);
  Eigen::VectorXd lo, hi;
  b.bounds(lo, hi);
  EXPECT_DOUBLE_EQ(lo[0], -6);
  EXPECT_DOUBLE_EQ(hi[0], 10);
  EXPECT_EQ(b.rowName(0), "q generalized force");
  LocalPoint p(*model, Eigen::VectorXd::Constant(1, 0.4), Eigen::VectorXd::Constant(1, -1.0),
               Eigen::VectorXd::Constant(1, 2.0));
  Eigen::VectorXd v(1);
  b.evaluate(p.state(), v);
  // tau = m L^2 q'' + m g L cos q
  EXPECT_NEAR(v[0], 2.0 + 9.81 * std::cos(0.4), 1e-9);
  test::expectConstraintDerivativesMatch(b, p);
}

TEST(GeneralizedForceBounds, GivenBoundsOverrideAndOneSideMayBeInfinite) {
  auto model = Model::load(test::modelPath("double_pendulum.osim"));
  GeneralizedForceBounds b;
  b.coordinates = std::vector<std::string>{"q2", "q1"};
  b.lower = std::vector<double>{-1, -kInf};
  b.upper = std::vector<double>{1, 4};
  b.initialize(ProblemInfo{*model, 0, 1, false});
  ASSERT_EQ(b.numRows(), 2);
  Eigen::VectorXd lo, hi;
  b.bounds(lo, hi);
  EXPECT_EQ(lo, Eigen::Vector2d(-1, -kInf));
  EXPECT_EQ(hi, Eigen::Vector2d(1, 4));
  LocalPoint p(*model, Eigen::Vector2d(0.3, -0.9), Eigen::Vector2d(1.5, 2.5), Eigen::Vector2d(0.1, 0.2));
  Eigen::VectorXd v(2);
  b.evaluate(p.state(), v);
  EXPECT_EQ(v, Eigen::Vector2d(p.tau[1], p.tau[0]));
  PointSparsity s;
  b.sparsity(2, s);
  EXPECT_TRUE(s.tau(0, 1) && s.tau(1, 0));
  EXPECT_EQ(s.q.count() + s.qd.count() + s.qdd.count() + s.tau.count(), 2);
  test::expectConstraintDerivativesMatch(b, p);
}

TEST(GeneralizedForceBounds, BadPropertiesAreInputErrors) {
  auto model = Model::load(test::modelPath("double_pendulum.osim"));
  const ProblemInfo info{*model, 0, 1, false};
  {
    GeneralizedForceBounds b;  // the actuators have no control limits
    test::expectInputError([&] { b.initialize(info); }, {"no finite bounds"});
  }
  {
    GeneralizedForceBounds b;
    b.coordinates = std::vector<std::string>{"q"};
    b.lower = std::vector<double>{-1};
    test::expectInputError([&] { b.initialize(info); }, {"'q'", "did you mean"});
  }
  {
    GeneralizedForceBounds b;
    b.upper = std::vector<double>{1, 2, 3};
    test::expectInputError([&] { b.initialize(info); }, {"upper", "expected 2"});
  }
  {
    GeneralizedForceBounds b;
    b.coordinates = std::vector<std::string>{"q1"};
    b.lower = std::vector<double>{2};
    b.upper = std::vector<double>{1};
    test::expectInputError([&] { b.initialize(info); }, {"q1", "exceeds"});
  }
  {
    auto pendubot = Model::load(test::editedModel(
        "double_pendulum.osim",
        "<CoordinateActuator name=\"tau2\">\n\t\t\t\t\t<coordinate>q2</coordinate>\n"
        "\t\t\t\t\t<optimal_force>1</optimal_force>\n\t\t\t\t</CoordinateActuator>",
        ""));
    GeneralizedForceBounds b;
    b.coordinates = std::vector<std::string>{"q2"};
    test::expectInputError([&] { b.initialize(ProblemInfo{*pendubot, 0, 1, false}); }, {"q2", "no actuator"});
  }
}

}  // namespace
}  // namespace spacetime
