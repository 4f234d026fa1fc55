// SparseLdlt: solves KKT systems to rounding, reports their inertia, takes Ipopt's triplets as
// they come (either triangle, duplicates), and says "singular" only for a row that is all zero.
#include "Plugins/Solvers/SparseLdlt.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "Core/Common/Error.h"

namespace spacetime {
namespace {

/// A KKT matrix [H J^T; J 0] with a sparse random H (diagonal `hDiagonal` plus random couplings)
/// and a sparse J of full row rank, as triplets of its lower triangle, and the same dense.
struct Kkt {
  int n = 0, m = 0;
  std::vector<int> rows, cols;
  std::vector<double> values;
  Eigen::MatrixXd dense;

  void add(int i, int j, double v) {
    rows.push_back(i), cols.push_back(j), values.push_back(v);
    dense(i, j) += v;
    if (i != j) dense(j, i) += v;
  }
};

Kkt randomKkt(int n, int m, double hDiagonal, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Kkt k;
  k.n = n, k.m = m;
  k.dense = Eigen::MatrixXd::Zero(n + m, n + m);
  for (int i = 0; i < n; ++i) {
    k.add(i, i, hDiagonal + u(rng));
    if (i + 1 < n) k.add(i + 1, i, 0.3 * u(rng));
  }
  for (int c = 0; c < m; ++c) {
    k.add(n + c, c, 1 + 0.5 * u(rng));  // a pivot of its own: full row rank
    k.add(n + c, (c + 3) % n, u(rng));
    k.add(n + c, (c + 7) % n, u(rng));
    k.add(n + c, n + c, 0.0);  // Ipopt's structural zero
  }
  return k;
}

int negativeEigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::VectorXd e = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  return static_cast<int>((e.array() < 0).count());
}

TEST(SparseLdlt, SolvesAKktSystemToRoundingAndCountsItsNegativeEigenvalues) {
  for (const double hDiagonal : {3.0, 1e-6, -0.5}) {  // convex, nearly flat, negative curvature
    SCOPED_TRACE(hDiagonal);
    const Kkt k = randomKkt(40, 15, hDiagonal, 7);
    SparseLdlt f;
    f.analyze(k.n + k.m, k.m, static_cast<int>(k.rows.size()), k.rows.data(), k.cols.data());
    ASSERT_TRUE(f.factorize(k.values.data()));
    EXPECT_EQ(f.negativePivots(), negativeEigenvalues(k.dense));
    Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(k.n + k.m, -2, 3);
    Eigen::VectorXd x = b;
    f.solve(x.data());
    const Eigen::VectorXd exact = k.dense.fullPivLu().solve(b);
    EXPECT_LT((k.dense * x - b).lpNorm<Eigen::Infinity>(), 1e-12 * (1 + exact.lpNorm<Eigen::Infinity>()));
    EXPECT_LT((x - exact).lpNorm<Eigen::Infinity>(), 1e-9 * exact.lpNorm<Eigen::Infinity>());
  }
}

TEST(SparseLdlt, ConvexKktSystemsHaveOneNegativePivotPerConstraint) {
  // What Ipopt checks before it takes a step: n positive and m negative eigenvalues.
  const Kkt k = randomKkt(60, 25, 4.0, 11);
  SparseLdlt f;
  f.analyze(k.n + k.m, k.m, static_cast<int>(k.rows.size()), k.rows.data(), k.cols.data());
  ASSERT_TRUE(f.factorize(k.values.data()));
  EXPECT_EQ(f.negativePivots(), 25);
}

TEST(SparseLdlt, TakesEitherTriangleAndSumsDuplicates) {
  // [[4, 1], [1, -3]] given as (0,0) 3 + (0,0) 1, the off-diagonal in the upper triangle, and
  // the dual row's diagonal: K x = b for b = K (1, 2).
  const std::vector<int> rows{0, 0, 0, 1}, cols{0, 0, 1, 1};
  const std::vector<double> values{3, 1, 1, -3};
  SparseLdlt f;
  f.analyze(2, 1, 4, rows.data(), cols.data());
  ASSERT_TRUE(f.factorize(values.data()));
  EXPECT_EQ(f.negativePivots(), 1);
  double x[2] = {4 * 1 + 1 * 2, 1 * 1 - 3 * 2};
  f.solve(x);
  EXPECT_NEAR(x[0], 1, 1e-14);
  EXPECT_NEAR(x[1], 2, 1e-14);
}

TEST(SparseLdlt, ARowOfZerosIsSingularAndItsDiagonalAloneMakesItRegular) {
  // Variable 2 enters nothing (IpoptSolver's from_last variable): K is singular until Ipopt puts
  // a regularization on its diagonal. The regularization inside SparseLdlt must not hide it.
  const std::vector<int> rows{0, 1, 1, 2}, cols{0, 0, 1, 2};
  SparseLdlt f;
  f.analyze(3, 1, 4, rows.data(), cols.data());
  const std::vector<double> singular{2, 1, 0, 0};
  EXPECT_FALSE(f.factorize(singular.data()));
  const std::vector<double> regularized{2, 1, 0, 1e-8};
  ASSERT_TRUE(f.factorize(regularized.data()));
  EXPECT_EQ(f.negativePivots(), 1);
}

TEST(SparseLdlt, ARightHandSideOfZerosGivesZero) {
  const Kkt k = randomKkt(10, 4, 2.0, 3);
  SparseLdlt f;
  f.analyze(k.n + k.m, k.m, static_cast<int>(k.rows.size()), k.rows.data(), k.cols.data());
  ASSERT_TRUE(f.factorize(k.values.data()));
  std::vector<double> x(k.n + k.m, 0.0);
  f.solve(x.data());
  for (double v : x) EXPECT_EQ(v, 0.0);
}

TEST(SparseLdlt, AnEntryOutsideTheMatrixOrTooManyDualRowsThrow) {
  const std::vector<int> rows{0, 3}, cols{0, 1};
  SparseLdlt f;
  EXPECT_THROW(f.analyze(3, 1, 2, rows.data(), cols.data()), Error);
  EXPECT_THROW(f.analyze(3, 4, 1, rows.data(), cols.data()), Error);
}

}  // namespace
}  // namespace spacetime
