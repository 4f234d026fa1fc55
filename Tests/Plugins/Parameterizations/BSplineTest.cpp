// BSpline: clamped uniform B-splines of degree 3 to 5.
#include "Plugins/Parameterizations/BSpline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "Tests/Support/MoveProblem.h"
#include "Tests/Support/ParameterizationChecks.h"

namespace spacetime {
namespace {

std::unique_ptr<BSpline> makeBSpline(int degree, int spans, int coordinates = 2) {
  auto p = std::make_unique<BSpline>();
  p->degree = degree;
  p->num_control_points = spans + degree;
  p->initialize(coordinates);
  return p;
}

TEST(BSpline, BasisIsAPartitionOfUnityAndClampedAtTheEnds) {
  for (int degree : {3, 4, 5}) {
    const auto p = makeBSpline(degree, 5, 1);
    std::vector<std::vector<double>> basis;
    for (double s : {0.0, 0.1, 0.2, 0.5, 0.77, 1.0}) {
      const int first = p->basisAt(s, basis);
      double sum = 0, dsum = 0, ddsum = 0;
      for (int r = 0; r <= degree; ++r) sum += basis[0][r], dsum += basis[1][r], ddsum += basis[2][r];
      EXPECT_NEAR(sum, 1, 1e-14);
      EXPECT_NEAR(dsum, 0, 1e-10);
      EXPECT_NEAR(ddsum, 0, 1e-8);
      if (s == 0.0) {
        EXPECT_EQ(first, 0);
        EXPECT_NEAR(basis[0][0], 1, 1e-15);
      }
      if (s == 1.0) {
        EXPECT_EQ(first + degree, p->num_control_points - 1);
        EXPECT_NEAR(basis[0][degree], 1, 1e-15);
      }
    }
  }
}

TEST(BSpline, MapsReproducePolynomialsUpToTheDegreeAtEvaluationPointsAndAnywhere) {
  for (int degree : {3, 4, 5})
    for (int spans : {1, 3, 6}) {
      const auto p = makeBSpline(degree, spans);
      for (int d = 0; d <= degree; ++d) {
        const auto f = test::polynomial(d);
        const auto e = test::mapErrors(*p, p->fit(f.q), f);
        EXPECT_LT(e.worst(), 1e-8) << "degree " << degree << ", spans " << spans << ", polynomial " << d;
      }
    }
}

TEST(BSpline, GaussWeightsSumToOneAndIntegrateDegreeTwoGMinusOneExactly) {
  for (int degree : {3, 5})
    for (int g = 1; g <= 6; ++g)
      for (int spans : {1, 4}) {
        BSpline p;
        p.degree = degree;
        p.num_control_points = spans + degree;
        p.points_per_span = g;
        p.initialize(2);
        ASSERT_EQ(p.evaluationTimes().size(), static_cast<size_t>(g * spans));
        for (int d = 0; d <= 2 * g - 1; ++d)
          EXPECT_LT(test::quadratureError(p, d), 1e-14) << g << " points, monomial " << d;
        if (spans == 1) {
          EXPECT_GT(test::quadratureError(p, 2 * g), 1e-9) << g << " points";
        }
      }
  EXPECT_EQ(makeBSpline(3, 5)->evaluationTimes().size(), 4u * 5);  // default: 4 per span
}

TEST(BSpline, FitOfASmoothFunctionConvergesAtOrdersPPlusOnePAndPMinusOne) {
  for (int degree : {3, 4, 5}) {
    test::MapErrors previous;
    for (int spans : {4, 8, 16}) {
      const auto p = makeBSpline(degree, spans);
      const auto f = test::smooth();
      const auto e = test::mapErrors(*p, p->fit(f.q), f);
      if (spans > 4) {
        EXPECT_GT(test::observedOrder(previous.anywhere[0], e.anywhere[0]), degree + 1 - 0.4) << degree << " " << spans;
        EXPECT_GT(test::observedOrder(previous.anywhere[1], e.anywhere[1]), degree - 0.4) << degree << " " << spans;
        EXPECT_GT(test::observedOrder(previous.anywhere[2], e.anywhere[2]), degree - 1 - 0.4) << degree << " " << spans;
      }
      for (int d = 0; d < 3 && previous.anywhere[0] > 0; ++d)
      RecordProperty("fit_order_d" + std::to_string(d) + "_p" + std::to_string(degree) + "_" + std::to_string(spans),
                     std::to_string(test::observedOrder(previous.anywhere[d], e.anywhere[d])));
    previous = e;
    }
  }
}

TEST(BSpline, HasNoLinearConstraintsAndNamesItsVariables) {
  const auto p = makeBSpline(3, 2);
  EXPECT_EQ(p->numVariables(), 5 * 2);
  EXPECT_EQ(test::linearViolation(*p, Eigen::VectorXd::Ones(p->numVariables())), 0);
  EXPECT_EQ(p->variableName(3), "control point 1 of coordinate 1");
}

TEST(BSpline, BadDegreeOrTooFewControlPointsAreInputErrors) {
  BSpline p;
  p.degree = 2;
  EXPECT_ANY_THROW(p.initialize(1));
  p.degree = 6;
  EXPECT_ANY_THROW(p.initialize(1));
  p.degree = 4;
  p.num_control_points = 4;
  EXPECT_ANY_THROW(p.initialize(1));
  p.num_control_points = 5;
  EXPECT_NO_THROW(p.initialize(1));
  p.points_per_span = 0;
  EXPECT_ANY_THROW(p.initialize(1));
  p.points_per_span = 7;
  EXPECT_ANY_THROW(p.initialize(1));
}

TEST(BSpline, BlockMoveIsExactOnEveryMesh) {
  // The optimum x = 3 t^2 - 2 t^3 is a cubic: every spline space of degree >= 3 contains it.
  for (int degree : {3, 4, 5})
    for (int spans : {1, 2, 4, 8}) {
      BSpline p;
      p.degree = degree;
      p.num_control_points = spans + degree;
      const auto r = test::solveMove(p);
      ASSERT_TRUE(r.success) << r.status;
      RecordProperty("block_iterations_p" + std::to_string(degree) + "_" + std::to_string(spans), std::to_string(r.iterations));
      EXPECT_NEAR(r.objective, 12, 1e-7) << "degree " << degree << ", spans " << spans;
    }
}

TEST(BSpline, PendulumSwingObjectiveConvergesAtOrderTwoPMinusTwo) {
  // No closed form: the observed order from three meshes, log2((J_L - J_2L) / (J_2L - J_4L)).
  for (int degree : {3, 4}) {
    std::vector<double> J;
    for (int spans : {4, 8, 16}) {
      BSpline p;
      p.degree = degree;
      p.num_control_points = spans + degree;
      const auto r = test::solveMove(p, "pendulum.osim", "q", -M_PI / 2, -M_PI / 2 + 1);
      ASSERT_TRUE(r.success) << r.status;
      J.push_back(r.objective);
    }
    const double order = std::log2((J[0] - J[1]) / (J[1] - J[2]));
    RecordProperty("observed_order_degree_" + std::to_string(degree), std::to_string(order));
    EXPECT_GT(order, 2 * degree - 2 - 0.6) << J[0] << " " << J[1] << " " << J[2];
  }
}

}  // namespace
}  // namespace spacetime
