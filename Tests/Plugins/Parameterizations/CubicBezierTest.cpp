// CubicBezier: C1 piecewise cubics in Hermite form (node values and slopes).
#include "Plugins/Parameterizations/CubicBezier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "Tests/Support/MoveProblem.h"
#include "Tests/Support/ParameterizationChecks.h"

namespace spacetime {
namespace {

std::unique_ptr<CubicBezier> makeBezier(int segments, int coordinates = 2) {
  auto p = std::make_unique<CubicBezier>();
  p->num_segments = segments;
  p->initialize(coordinates);
  return p;
}

TEST(CubicBezier, MapsReproduceCubicsAtEvaluationPointsAndAnywhere) {
  for (int M : {1, 3, 7}) {
    const auto owner = makeBezier(M);
    const auto& p = *owner;
    for (int degree = 0; degree <= 3; ++degree) {
      const auto f = test::polynomial(degree);
      const auto e = test::mapErrors(p, p.fit(f.q), f);
      EXPECT_LT(e.worst(), 1e-9) << "M = " << M << ", degree " << degree;
    }
  }
}

TEST(CubicBezier, GaussWeightsSumToOneAndIntegrateDegreeTwoGMinusOneExactly) {
  for (int g = 1; g <= 5; ++g)
    for (int M : {1, 4}) {
      CubicBezier p;
      p.num_segments = M;
      p.points_per_segment = g;
      p.initialize(2);
      ASSERT_EQ(p.evaluationTimes().size(), static_cast<size_t>(g * M));
      for (int d = 0; d <= 2 * g - 1; ++d) EXPECT_LT(test::quadratureError(p, d), 1e-14) << g << " points, degree " << d;
      if (M == 1) {
        EXPECT_GT(test::quadratureError(p, 2 * g), 1e-9) << g << " points";
      }
    }
  EXPECT_EQ(makeBezier(3)->evaluationTimes().size(), 2u * 3);  // default: 2 per segment
}

TEST(CubicBezier, FitOfASmoothFunctionConvergesAtOrdersFourThreeTwo) {
  test::MapErrors previous;
  for (int M : {4, 8, 16, 32}) {
    const auto owner = makeBezier(M);
    const auto& p = *owner;
    const auto f = test::smooth();
    const auto e = test::mapErrors(p, p.fit(f.q), f);
    if (M > 4) {
      EXPECT_GT(test::observedOrder(previous.anywhere[0], e.anywhere[0]), 3.7) << "q, M = " << M;
      EXPECT_GT(test::observedOrder(previous.anywhere[1], e.anywhere[1]), 2.7) << "q', M = " << M;
      EXPECT_GT(test::observedOrder(previous.anywhere[2], e.anywhere[2]), 1.7) << "q'', M = " << M;
    }
    for (int d = 0; d < 3 && previous.anywhere[0] > 0; ++d)
      RecordProperty("fit_order_d" + std::to_string(d) + "_" + std::to_string(M),
                     std::to_string(test::observedOrder(previous.anywhere[d], e.anywhere[d])));
    previous = e;
  }
}

TEST(CubicBezier, HasNoLinearConstraintsAndNamesItsVariables) {
  const auto owner = makeBezier(2);
    const auto& p = *owner;
  SparseRows A;
  Eigen::VectorXd lower, upper;
  p.linearConstraints(A, lower, upper);
  EXPECT_EQ(A.rows(), 0);
  EXPECT_EQ(p.numVariables(), 2 * 3 * 2);
  EXPECT_NE(p.variableName(0).find("value of coordinate 0 at node 0"), std::string::npos);
  EXPECT_NE(p.variableName(3).find("dq/ds of coordinate 1 at node 0"), std::string::npos);
}

TEST(CubicBezier, FewerThanOneSegmentOrABadPointCountIsAnInputError) {
  CubicBezier p;
  p.num_segments = 0;
  EXPECT_ANY_THROW(p.initialize(1));
  p.num_segments = 2;
  p.points_per_segment = 0;
  EXPECT_ANY_THROW(p.initialize(1));
  p.points_per_segment = 6;
  EXPECT_ANY_THROW(p.initialize(1));
}

TEST(CubicBezier, BlockMoveIsExactOnEveryMesh) {
  // The optimum x = 3 t^2 - 2 t^3 is a cubic: every mesh contains it (objective 12).
  for (int M : {1, 2, 4, 8}) {
    CubicBezier p;
    p.num_segments = M;
    p.points_per_segment = M % 2 == 0 ? 2 : 3;  // any rule exact for the square of a linear F
    const auto r = test::solveMove(p);
    ASSERT_TRUE(r.success) << r.status;
    RecordProperty("block_iterations_" + std::to_string(M), std::to_string(r.iterations));
    EXPECT_NEAR(r.objective, 12, 1e-7) << "M = " << M;
  }
}

TEST(CubicBezier, PendulumSwingObjectiveConvergesAtOrderFour) {
  // No closed form: the observed order from three meshes, log2((J_M - J_2M) / (J_2M - J_4M)).
  std::vector<double> J;
  for (int M : {4, 8, 16}) {
    CubicBezier p;
    p.num_segments = M;
    const auto r = test::solveMove(p, "pendulum.osim", "q", -M_PI / 2, -M_PI / 2 + 1);
    ASSERT_TRUE(r.success) << r.status;
    J.push_back(r.objective);
  }
  const double order = std::log2((J[0] - J[1]) / (J[1] - J[2]));
  RecordProperty("observed_order", std::to_string(order));
  EXPECT_GT(order, 3.5) << J[0] << " " << J[1] << " " << J[2];
  EXPECT_LT(order, 4.7);
}

}  // namespace
}  // namespace spacetime
