// HermiteSimpsonCollocation: q, dq/ds, d2q/ds2 at nodes and midpoints, separated Hermite-Simpson.
#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "Core/Common/Error.h"
#include "Core/Component/Registry.h"
#include "Core/Tool/CoreComponents.h"
#include "Core/Tool/SpacetimeTool.h"
#include "Tests/Support/MoveProblem.h"
#include "Tests/Support/ParameterizationChecks.h"

namespace spacetime {
namespace {

std::unique_ptr<HermiteSimpsonCollocation> makeHermiteSimpson(int intervals, int coordinates = 2) {
  auto p = std::make_unique<HermiteSimpsonCollocation>();
  p->num_intervals = intervals;
  p->initialize(coordinates);
  return p;
}

TEST(HermiteSimpsonCollocation, MapsReproduceCubicsAtPointsAndAnywhere) {
  for (int N : {1, 3, 8}) {
    const auto p = makeHermiteSimpson(N);
    for (int d = 0; d <= 3; ++d) {
      const auto f = test::polynomial(d);
      const auto e = test::mapErrors(*p, p->fit(f.q), f);
      EXPECT_LT(e.worst(), 1e-8) << "N = " << N << ", degree " << d;
    }
  }
}

TEST(HermiteSimpsonCollocation, FitOfACubicSatisfiesTheDefectsAndOfAQuarticDoesNot) {
  const auto p = makeHermiteSimpson(5);
  SparseRows A;
  Eigen::VectorXd lower, upper;
  p->linearConstraints(A, lower, upper);
  EXPECT_EQ(A.rows(), 4 * 5 * 2);
  EXPECT_EQ(A.cols(), p->numVariables());
  for (int d = 0; d <= 3; ++d) EXPECT_LT(test::linearViolation(*p, p->fit(test::polynomial(d).q)), 1e-9) << d;
  EXPECT_GT(test::linearViolation(*p, p->fit(test::polynomial(4).q)), 1e-6);
  const auto first = p->describeLinearConstraint(0), later = p->describeLinearConstraint((4 * 2 + 3) * 2 + 1);
  EXPECT_EQ(first.what, "Simpson defect of q (from dq/ds)");
  EXPECT_EQ(first.coordinate, 0);
  EXPECT_EQ(first.begin, 0.0);
  EXPECT_EQ(first.end, 0.2);
  EXPECT_EQ(later.what, "Hermite midpoint of dq/ds (from d2q/ds2)");
  EXPECT_EQ(later.coordinate, 1);
  EXPECT_EQ(later.begin, 0.4);  // interval 2 of 5
  EXPECT_EQ(later.end, 0.6);
  EXPECT_NE(p->variableName(3 * 2 + 2).find("dq/ds of coordinate 0 at midpoint of interval 0"), std::string::npos);
}

TEST(HermiteSimpsonCollocation, SimpsonWeightsSumToOneAndIntegrateCubicsExactly) {
  for (int N : {1, 6}) {
    const auto p = makeHermiteSimpson(N);
    ASSERT_EQ(p->evaluationTimes().size(), static_cast<size_t>(2 * N + 1));
    for (int d = 0; d <= 3; ++d) EXPECT_LT(test::quadratureError(*p, d), 1e-15) << d;
    EXPECT_GT(test::quadratureError(*p, 4), 1e-6);
  }
}

TEST(HermiteSimpsonCollocation, FitOfASmoothFunctionConvergesAtOrdersFourThreeThree) {
  test::MapErrors previous;
  for (int N : {4, 8, 16, 32}) {
    const auto p = makeHermiteSimpson(N);
    const auto f = test::smooth();
    const auto e = test::mapErrors(*p, p->fit(f.q), f);
    if (N > 4) {
      EXPECT_GT(test::observedOrder(previous.anywhere[0], e.anywhere[0]), 3.7) << "q, N = " << N;
      EXPECT_GT(test::observedOrder(previous.anywhere[1], e.anywhere[1]), 2.7) << "q', N = " << N;
      EXPECT_GT(test::observedOrder(previous.anywhere[2], e.anywhere[2]), 2.7) << "q'', N = " << N;
    }
    for (int d = 0; d < 3 && previous.anywhere[0] > 0; ++d)
      RecordProperty("fit_order_d" + std::to_string(d) + "_" + std::to_string(N),
                     std::to_string(test::observedOrder(previous.anywhere[d], e.anywhere[d])));
    previous = e;
  }
}

TEST(HermiteSimpsonCollocation, OnTheDefectsThePositionMapsSlopeIsTheVelocityMap) {
  // Interpolation consistency: for any x satisfying the defects (here a random x projected onto
  // them, not a polynomial), d/ds (P(s) x) = V(s) x and P passes through the midpoint values.
  const auto p = makeHermiteSimpson(4, 1);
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
  for (int k = 0; k < 4; ++k) {
    const double s = (k + 0.5) / 4;
    EXPECT_NEAR((p->mapsAt(s + 1e-8, Side::Either).position * x)[0], (p->evaluationMaps(2 * k + 1).position * x)[0], 1e-7);
  }
}

TEST(HermiteSimpsonCollocation, FewerThanOneIntervalIsAnInputError) {
  HermiteSimpsonCollocation p;
  p.num_intervals = 0;
  EXPECT_ANY_THROW(p.initialize(1));
}

TEST(HermiteSimpsonCollocation, BlockMoveObjectiveIsTwelveOnEveryMesh) {
  for (int N : {1, 2, 5, 10, 20}) {
    HermiteSimpsonCollocation p;
    p.num_intervals = N;
    const auto r = test::solveMove(p);
    ASSERT_TRUE(r.success) << r.status;
    EXPECT_LT(r.maxLinearViolation, 1e-8);
    RecordProperty("iterations_" + std::to_string(N), std::to_string(r.iterations));
    EXPECT_NEAR(r.objective, 12, 1e-7) << "N = " << N;
  }
}

TEST(HermiteSimpsonCollocation, PendulumSwingObjectiveConvergesAtOrderFour) {
  std::vector<double> J;
  for (int N : {4, 8, 16}) {
    HermiteSimpsonCollocation p;
    p.num_intervals = N;
    const auto r = test::solveMove(p, "pendulum.osim", "q", -M_PI / 2, -M_PI / 2 + 1);
    ASSERT_TRUE(r.success) << r.status;
    J.push_back(r.objective);
  }
  const double order = std::log2((J[0] - J[1]) / (J[1] - J[2]));
  RecordProperty("observed_order", std::to_string(order));
  EXPECT_GT(order, 3.5) << J[0] << " " << J[1] << " " << J[2];
  EXPECT_LT(order, 4.7);
}

TEST(HermiteSimpsonCollocation, BlockMoveSetupSolvesThroughTheTool) {
  Registry registry;
  registerCoreComponents(registry);
  registry.loadBuiltins();
  auto tool = readSetup(std::string(SPACETIME_SOURCE_DIR) + "/Setups/block_move.xml", registry);
  auto& mesh = dynamic_cast<HermiteSimpsonCollocation&>(tool->parameterization.get());
  EXPECT_EQ(mesh.num_intervals, 20);
  const auto folder = std::filesystem::temp_directory_path() / "spacetime_block_move";
  std::filesystem::remove_all(folder);
  const auto result = tool->run(folder.string());
  ASSERT_TRUE(result.solver.success) << result.solver.status;
  RecordProperty("iterations", std::to_string(result.solver.iterations));
  EXPECT_NEAR(result.solver.objective, 12, 1e-6);
  // F = 6 - 12 t at the output times (nodes and midpoints).
  const std::vector<double>& t = result.solution.times();
  const Eigen::VectorXd F = result.solution.column("/forceset/F");
  ASSERT_EQ(t.size(), 41u);
  for (size_t r = 0; r < t.size(); ++r) EXPECT_NEAR(F[r], 6 - 12 * t[r], 1e-5) << "t = " << t[r];
  EXPECT_TRUE(std::filesystem::exists(folder / "solution.sto"));
}

TEST(HermiteSimpsonCollocation, APhaseBoundaryIsAKnotWithTwoNodesWhoseAccelerationsMayJump) {
  HermiteSimpsonCollocation p;
  p.num_intervals = 4;
  p.setPhaseBoundaries({0.3});  // inside the second of 4 uniform intervals
  p.initialize(1);
  const std::vector<double> s = p.evaluationTimes();
  const std::vector<Side> sides = p.evaluationSides();
  ASSERT_EQ(s.size(), 10u);  // 4 intervals (1 + 3), a node more at the boundary
  EXPECT_EQ(s[2], 0.3);
  EXPECT_EQ(s[3], 0.3);
  EXPECT_EQ(sides[2], Side::Before);
  EXPECT_EQ(sides[3], Side::After);
  EXPECT_NE(std::find(p.meshKnots().begin(), p.meshKnots().end(), 0.3), p.meshKnots().end());
  // The weights integrate 1 and s exactly.
  const std::vector<double> w = p.quadratureWeights();
  double one = 0, first = 0;
  for (size_t k = 0; k < s.size(); ++k) one += w[k], first += w[k] * s[k];
  EXPECT_NEAR(one, 1, 1e-14);
  EXPECT_NEAR(first, 0.5, 1e-14);
  // A cubic satisfies every defect and linkage row; so does one whose acceleration jumps at the
  // boundary (a different acceleration on the phase after: q and dq/ds stay linked).
  const auto cubic = test::polynomial(3);
  Eigen::VectorXd x = p.fit(cubic.q);
  EXPECT_LT(test::linearViolation(p, x), 1e-9);
  SparseRows A;
  Eigen::VectorXd lower, upper;
  p.linearConstraints(A, lower, upper);
  EXPECT_EQ(A.rows(), 4 * 4 + 2);
  const auto linkage = p.describeLinearConstraint(4 * 4);
  EXPECT_NE(linkage.what.find("continuity of q"), std::string::npos);
  EXPECT_EQ(linkage.begin, 0.3);  // the boundary
  EXPECT_EQ(linkage.end, 0.3);
  x[3 * 2] += 1e-3;  // q at the boundary's first node: the linkage sees it
  EXPECT_GT(test::linearViolation(p, x), 1e-4);
  // The maps pick a side at the boundary: the acceleration rows of the two nodes.
  EXPECT_EQ(p.mapsAt(0.3, Side::Before).acceleration.coeff(0, 3 * 2 + 2), 1.0);
  EXPECT_EQ(p.mapsAt(0.3, Side::After).acceleration.coeff(0, 3 * 3 + 2), 1.0);
}

TEST(HermiteSimpsonCollocation, PointInterpolationIsTheQuadraticOfTheAccelerations) {
  HermiteSimpsonCollocation p;
  p.num_intervals = 3;
  p.setPhaseBoundaries({0.5});
  p.initialize(1);
  const Eigen::VectorXd x = p.fit(test::polynomial(3).q);
  const std::vector<double> s = p.evaluationTimes();
  for (double at : {0.05, 0.2, 0.49, 0.51, 0.77, 0.93}) {
    // The point values of d2q/ds2 interpolated as a force would be: the maps' own acceleration.
    double interpolated = 0;
    for (const auto& [k, w] : p.pointInterpolation(at, Side::Either)) interpolated += w * x[3 * k + 2];
    EXPECT_NEAR(interpolated, (p.mapsAt(at, Side::Either).acceleration * x)[0], 1e-12) << at;
  }
  // The middle control point of an interval: inside the convex hull argument's weights.
  const auto control = p.interpolationControlPoints();
  ASSERT_FALSE(control.empty());
  EXPECT_EQ(control[1].size(), 3u);
  EXPECT_DOUBLE_EQ(control[1][1].second, 2.0);
}

TEST(HermiteSimpsonCollocation, OnARefinedMeshCubicsAreStillExactAndTheDefectsHold) {
  auto p = std::make_unique<HermiteSimpsonCollocation>();
  p->num_intervals = 4;
  p->setPhaseBoundaries({0.5});
  p->initialize(2);
  p->splitIntervals({1});     // an interval just before the boundary
  p->splitIntervals({2, 4});  // one of its halves, and the last one after the boundary
  p->initialize(2);           // the splits hold across initialize()
  ASSERT_EQ(p->meshKnots().size(), 8u);
  EXPECT_NE(std::find(p->meshKnots().begin(), p->meshKnots().end(), 0.5), p->meshKnots().end());
  for (int d = 0; d <= 3; ++d) {
    const auto f = test::polynomial(d);
    EXPECT_LT(test::mapErrors(*p, p->fit(f.q), f).worst(), 1e-8) << d;
    EXPECT_LT(test::linearViolation(*p, p->fit(f.q)), 1e-9) << d;
    EXPECT_LT(test::quadratureError(*p, d), 1e-15) << d;
  }
  // fitMotion takes the motion's own derivatives: exact for a cubic, defects met to rounding.
  const auto f = test::polynomial(3);
  const Eigen::VectorXd x = p->fitMotion([&](double s, Side, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq) {
    q = f.q(s);
    dq = f.v(s);
    ddq = f.a(s);
  });
  EXPECT_LT(test::mapErrors(*p, x, f).worst(), 1e-12);
  EXPECT_LT(test::linearViolation(*p, x), 1e-12);
  p->setMeshSize(4);  // uniform again
  p->initialize(2);
  EXPECT_EQ(p->meshKnots().size(), 5u);
}

TEST(HermiteSimpsonCollocation, SplittingAnIntervalItDoesNotHaveIsAnErrorAndChangesNothing) {
  const auto p = makeHermiteSimpson(3);
  EXPECT_THROW(p->splitIntervals({3}), Error);
  EXPECT_EQ(p->meshKnots().size(), 4u);
  p->initialize(2);
  EXPECT_EQ(p->meshKnots().size(), 4u);
}

}  // namespace
}  // namespace spacetime
