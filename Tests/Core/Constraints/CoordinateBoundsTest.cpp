#include "Core/Constraints/CoordinateBounds.h"

#include <gtest/gtest.h>

#include <limits>

#include "Tests/Plugins/TermTestSupport.h"

namespace spacetime {
namespace {

using test::LocalPoint;
using test::kInf;

TEST(CoordinateBounds, DefaultsToTheModelsRanges) {
  auto model = Model::load(test::modelPath("double_pendulum.osim"));
  CoordinateBounds b;
  b.initialize(ProblemInfo{*model, 0, 1, false});
  ASSERT_EQ(b.numRows(), 2);
  Eigen::VectorXd lo, hi;
  b.bounds(lo, hi);
  EXPECT_DOUBLE_EQ(lo[0], -6.2831853071795862);
  EXPECT_DOUBLE_EQ(hi[1], 6.2831853071795862);
  EXPECT_EQ(b.rowName(0), "q1 value");
  LocalPoint p(*model, Eigen::Vector2d(0.3, -0.9), Eigen::Vector2d(1.5, 2.5), Eigen::Vector2d::Zero());
  Eigen::VectorXd v(2);
  b.evaluate(p.state(), v);
  EXPECT_EQ(v, p.q);
  test::expectConstraintDerivativesMatch(b, p);
}

TEST(CoordinateBounds, SkipsCoordinatesWithAnInfiniteRange) {
  auto model = Model::load(test::editedModel("double_pendulum.osim",
                                             "<range>-6.2831853071795862 6.2831853071795862</range>", ""));
  ASSERT_TRUE(std::isinf(model->coordinates()[0].rangeMin));
  CoordinateBounds b;
  b.initialize(ProblemInfo{*model, 0, 1, false});
  ASSERT_EQ(b.numRows(), 1);
  EXPECT_EQ(b.rowName(0), "q2 value");
}

TEST(CoordinateBounds, OverridesAndSpeedBounds) {
  auto model = Model::load(test::modelPath("double_pendulum.osim"));
  CoordinateBounds b;
  b.coordinates = std::vector<std::string>{"q2", "/jointset/shoulder/q1"};
  b.lower = std::vector<double>{-0.5, -kInf};
  b.upper = std::vector<double>{0.5, 2};
  b.speed_upper = std::vector<double>{3, kInf};  // q1's speed: both sides infinite, no row
  b.initialize(ProblemInfo{*model, 0, 1, false});
  ASSERT_EQ(b.numRows(), 3);
  EXPECT_EQ(b.rowName(0), "q2 value");
  EXPECT_EQ(b.rowName(1), "q1 value");
  EXPECT_EQ(b.rowName(2), "q2 speed");
  Eigen::VectorXd lo, hi;
  b.bounds(lo, hi);
  EXPECT_EQ(lo[0], -0.5);
  EXPECT_EQ(hi[0], 0.5);
  EXPECT_EQ(lo[1], -kInf);
  EXPECT_EQ(hi[1], 2);
  EXPECT_EQ(lo[2], -kInf);
  EXPECT_EQ(hi[2], 3);
  LocalPoint p(*model, Eigen::Vector2d(0.3, -0.9), Eigen::Vector2d(1.5, 2.5), Eigen::Vector2d::Zero());
  Eigen::VectorXd v(3);
  b.evaluate(p.state(), v);
  EXPECT_EQ(v, Eigen::Vector3d(-0.9, 0.3, 2.5));
  PointSparsity s;
  b.sparsity(2, s);
  EXPECT_TRUE(s.q(0, 1) && s.q(1, 0) && s.qd(2, 1));
  EXPECT_EQ(s.q.count() + s.qd.count() + s.qdd.count() + s.tau.count(), 3);
  test::expectConstraintDerivativesMatch(b, p);
}

TEST(CoordinateBounds, BadPropertiesAreInputErrors) {
  auto model = Model::load(test::modelPath("double_pendulum.osim"));
  const ProblemInfo info{*model, 0, 1, false};
  {
    CoordinateBounds b;
    b.coordinates = std::vector<std::string>{"q1", "q22"};
    test::expectInputError([&] { b.initialize(info); }, {"q22", "did you mean"});
  }
  {
    CoordinateBounds b;
    b.lower = std::vector<double>{0};
    test::expectInputError([&] { b.initialize(info); }, {"lower", "expected 2"});
  }
  {
    CoordinateBounds b;
    b.coordinates = std::vector<std::string>{"q1"};
    b.lower = std::vector<double>{1};
    b.upper = std::vector<double>{0};
    test::expectInputError([&] { b.initialize(info); }, {"q1", "exceeds"});
  }
  {
    CoordinateBounds b;
    b.coordinates = std::vector<std::string>{"q1"};
    b.speed_lower = std::vector<double>{1, 2};
    test::expectInputError([&] { b.initialize(info); }, {"speed_lower", "expected 1"});
  }
}

}  // namespace
}  // namespace spacetime
