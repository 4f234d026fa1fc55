// TrapezoidalCollocation: q, dq/ds, d2q/ds2 at nodes, trapezoidal defects.
#include "Plugins/Parameterizations/TrapezoidalCollocation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "Tests/Support/MoveProblem.h"
#include "Tests/Support/ParameterizationChecks.h"

namespace spacetime {
namespace {

std::unique_ptr<TrapezoidalCollocation> makeTrapezoidal(int intervals, int coordinates = 2) {
  auto p = std::make_unique<TrapezoidalCollocation>();
  p->num_intervals = intervals;
  p->initialize(coordinates);
  return p;
}

TEST(TrapezoidalCollocation, MapsReproduceQuadraticsAtNodesAndAnywhere) {
  for (int N : {1, 3, 8}) {
    const auto p = makeTrapezoidal(N);
    for (int d = 0; d <= 2; ++d) {
      const auto f = test::polynomial(d);
      const auto e = test::mapErrors(*p, p->fit(f.q), f);
      EXPECT_LT(e.worst(), 1e-8) << "N = " << N << ", degree " << d;
    }
  }
}

TEST(TrapezoidalCollocation, FitOfAQuadraticSatisfiesTheDefectsAndOfACubicDoesNot) {
  const auto p = makeTrapezoidal(5);
  SparseRows A;
  Eigen::VectorXd lower, upper;
  p->linearConstraints(A, lower, upper);
  EXPECT_EQ(A.rows(), 2 * 5 * 2);
  EXPECT_EQ(A.cols(), p->numVariables());
  for (int d = 0; d <= 2; ++d) EXPECT_LT(test::linearViolation(*p, p->fit(test::polynomial(d).q)), 1e-9) << d;
  EXPECT_GT(test::linearViolation(*p, p->fit(test::polynomial(3).q)), 1e-4);
  const auto first = p->describeLinearConstraint(0), later = p->describeLinearConstraint(2 * 2 * 2 + 3);
  EXPECT_EQ(first.what, "trapezoidal defect of q (from dq/ds)");
  EXPECT_EQ(first.coordinate, 0);
  EXPECT_EQ(first.begin, 0.0);
  EXPECT_EQ(first.end, 0.2);
  EXPECT_EQ(later.what, "trapezoidal defect of dq/ds (from d2q/ds2)");
  EXPECT_EQ(later.coordinate, 1);
  EXPECT_EQ(later.begin, 0.4);  // interval 2 of 5
  EXPECT_EQ(later.end, 0.6);
  EXPECT_NE(p->variableName(5).find("d2q/ds2 of coordinate 1 at node 0"), std::string::npos);
}

TEST(TrapezoidalCollocation, TrapezoidWeightsSumToOneAndIntegrateLinearFunctionsExactly) {
  for (int N : {1, 6}) {
    const auto p = makeTrapezoidal(N);
    ASSERT_EQ(p->evaluationTimes().size(), static_cast<size_t>(N + 1));
    EXPECT_LT(test::quadratureError(*p, 0), 1e-15);
    EXPECT_LT(test::quadratureError(*p, 1), 1e-15);
    EXPECT_GT(test::quadratureError(*p, 2), 1e-4);
  }
}

TEST(TrapezoidalCollocation, FitOfASmoothFunctionConvergesAtLeastAtOrderTwo) {
  test::MapErrors previous;
  for (int N : {8, 16, 32, 64}) {
    const auto p = makeTrapezoidal(N);
    const auto f = test::smooth();
    const auto e = test::mapErrors(*p, p->fit(f.q), f);
    // At the nodes q is interpolated and q', q'' are quartic differences (O(h^4)).
    EXPECT_LT(e.evaluation[0], 1e-14);
    if (N > 8) {
      EXPECT_GT(test::observedOrder(previous.evaluation[1], e.evaluation[1]), 3.6) << "node q', N = " << N;
      for (int d = 0; d < 3; ++d)
        EXPECT_GT(test::observedOrder(previous.anywhere[d], e.anywhere[d]), 1.8) << "derivative " << d << ", N = " << N;
    }
    for (int d = 0; d < 3 && previous.anywhere[0] > 0; ++d)
      RecordProperty("fit_order_d" + std::to_string(d) + "_" + std::to_string(N),
                     std::to_string(test::observedOrder(previous.anywhere[d], e.anywhere[d])));
    previous = e;
  }
}

TEST(TrapezoidalCollocation, ThePositionMapsSlopeIsTheVelocityMapAndReachesTheNextNodeOnTheDefects) {
  const auto p = makeTrapezoidal(4, 1);
  SparseRows A;
  Eigen::VectorXd lower, upper;
  p->linearConstraints(A, lower, upper);
  const Eigen::MatrixXd Ad = A;
  const Eigen::VectorXd x0 = Eigen::VectorXd::LinSpaced(p->numVariables(), -1, 2).array().sin();
  const Eigen::VectorXd x = x0 - Ad.transpose() * (Ad * Ad.transpose()).ldlt().solve(Ad * x0);
  ASSERT_LT(test::linearViolation(*p, x), 1e-12);
  for (double s : {0.07, 0.31, 0.5 + 1e-3, 0.9}) {
    const double d = 1e-6;
    const double slope = ((p->mapsAt(s + d, Side::Either).position * x) - (p->mapsAt(s - d, Side::Either).position * x))[0] / (2 * d);
    EXPECT_NEAR(slope, (p->mapsAt(s, Side::Either).velocity * x)[0], 1e-7) << s;
  }
  for (int k = 1; k <= 4; ++k)  // just before node k, the interval's quadratic reaches q_k
    EXPECT_NEAR((p->mapsAt(k / 4.0 - 1e-8, Side::Either).position * x)[0], (p->evaluationMaps(k).position * x)[0], 1e-7);
}

TEST(TrapezoidalCollocation, FewerThanOneIntervalIsAnInputError) {
  TrapezoidalCollocation p;
  p.num_intervals = 0;
  EXPECT_ANY_THROW(p.initialize(1));
}

TEST(TrapezoidalCollocation, BlockMoveObjectiveConvergesToTwelveAtOrderTwo) {
  std::vector<double> errors;
  for (int N : {10, 20, 40, 80}) {
    TrapezoidalCollocation p;
    p.num_intervals = N;
    const auto r = test::solveMove(p);
    ASSERT_TRUE(r.success) << r.status;
    EXPECT_LT(r.maxLinearViolation, 1e-8);
    RecordProperty("block_iterations_" + std::to_string(N), std::to_string(r.iterations));
    EXPECT_LE(r.iterations, 5) << "a convex quadratic program with the exact Hessian";
    errors.push_back(std::abs(r.objective - 12));
  }
  for (size_t k = 1; k < errors.size(); ++k) {
    const double order = test::observedOrder(errors[k - 1], errors[k]);
    RecordProperty("observed_order_" + std::to_string(k), std::to_string(order));
    EXPECT_GT(order, 1.8) << "refinement " << k;
    EXPECT_LT(order, 2.2) << "refinement " << k;
  }
  EXPECT_LT(errors.back(), 2e-2);
}

TEST(TrapezoidalCollocation, APhaseBoundaryIsAKnotWithTwoNodesLinkedInQAndSpeed) {
  TrapezoidalCollocation p;
  p.num_intervals = 5;
  p.setPhaseBoundaries({0.5});
  p.initialize(1);
  const std::vector<double> s = p.evaluationTimes();
  const std::vector<Side> sides = p.evaluationSides();
  ASSERT_EQ(s.size(), 7u);  // 5 intervals (3 + 2, largest remainder), two nodes at 0.5
  const auto at = std::find(s.begin(), s.end(), 0.5) - s.begin();
  ASSERT_LT(at + 1, 7);
  EXPECT_EQ(s[at + 1], 0.5);
  EXPECT_EQ(sides[at], Side::Before);
  EXPECT_EQ(sides[at + 1], Side::After);
  const Eigen::VectorXd x = p.fit(test::polynomial(2).q);
  EXPECT_LT(test::linearViolation(p, x), 1e-9);
  Eigen::VectorXd jumped = x;
  jumped[3 * (at + 1) + 2] += 1.0;  // d2q/ds2 on the phase after
  jumped[3 * (at + 2) + 2] += 1.0;  // (and at the next node, so the speed defect still holds)
  SparseRows A;
  Eigen::VectorXd lower, upper;
  p.linearConstraints(A, lower, upper);
  EXPECT_EQ(A.rows(), 2 * 5 + 2);
  // Only the speed defect of the interval after the boundary sees the jump, not the linkage rows.
  const Eigen::VectorXd r = A * jumped;
  EXPECT_NEAR(r.tail(2).norm(), 0, 1e-12);
}

TEST(TrapezoidalCollocation, OnARefinedMeshQuadraticsAreStillExactAndTheDefectsHold) {
  auto p = std::make_unique<TrapezoidalCollocation>();
  p->num_intervals = 5;
  p->initialize(2);
  p->splitIntervals({0, 3});
  p->initialize(2);
  ASSERT_EQ(p->meshKnots().size(), 8u);
  for (int d = 0; d <= 2; ++d) {
    const auto f = test::polynomial(d);
    EXPECT_LT(test::mapErrors(*p, p->fit(f.q), f).worst(), 1e-8) << d;
    EXPECT_LT(test::linearViolation(*p, p->fit(f.q)), 1e-9) << d;
  }
  for (int d = 0; d <= 1; ++d) EXPECT_LT(test::quadratureError(*p, d), 1e-15) << d;
}

}  // namespace
}  // namespace spacetime
