// SparseLdlt: solves KKT systems to rounding, reports their inertia, takes Ipopt's triplets as
// they come (either triangle, duplicates), says "singular" only for a row that is all zero, and
// gives the same bits on any number of threads; a pivot whose sign is rounding noise counts with
// its row's sign.
#include "Plugins/Solvers/SparseLdlt.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "Core/Common/Error.h"
#include "Core/Common/WorkerPool.h"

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

/// Variables v (Hessian diagonal h) and f (none: a contact force), three more w coupled to both
/// (to f by 0.1 + s (i - 1)), and one constraint v + f: AMD takes the constraint row first (the
/// least degree), with the pivot -delta, and f's pivot then sums terms of 1 / delta = 1e10.
Kkt growthKkt(double h, double s) {
  Kkt k;
  k.n = 5, k.m = 1;
  k.dense = Eigen::MatrixXd::Zero(6, 6);
  k.add(0, 0, h);
  k.add(1, 1, 0.0);
  for (int i = 2; i < 5; ++i) {
    k.add(i, i, 1.0);
    for (int j = 2; j < i; ++j) k.add(i, j, 0.1);
    k.add(i, 0, 0.1);
    k.add(i, 1, 0.1 + s * (i - 1));
  }
  k.add(5, 0, 1.0);
  k.add(5, 1, 1.0);
  k.add(5, 5, 0.0);
  return k;
}

TEST(SparseLdlt, APivotBelowItsTermsRoundingCountsWithItsRowsSign) {
  // K's smallest eigenvalue is 5e-8 and positive: the inertia Ipopt wants (one negative, the
  // constraint's). f's pivot comes out -1.2e-11, against terms of 2e10: by its own sign the
  // inertia would be wrong (as it was here before the rule), by its row's it is K's.
  const Kkt flat = growthKkt(1e-7, 1e-6);
  ASSERT_EQ(negativeEigenvalues(flat.dense), 1);
  SparseLdlt f;
  f.analyze(6, 1, static_cast<int>(flat.rows.size()), flat.rows.data(), flat.cols.data());
  ASSERT_TRUE(f.factorize(flat.values.data()));
  EXPECT_EQ(f.negativePivots(), 1);
  // A negative curvature above the rounding is still seen: K's eigenvalue -6e-6, f's pivot -1.2e-5.
  const Kkt curved = growthKkt(1e-8, 1e-3);
  ASSERT_EQ(negativeEigenvalues(curved.dense), 2);
  ASSERT_TRUE(f.factorize(curved.values.data()));
  EXPECT_EQ(f.negativePivots(), 2);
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

/// A KKT matrix shaped like a transcription's, three times over: each of `chains` chains has
/// `points` blocks of `size` variables along time, each coupled to the next by `constraints` rows
/// per block (what defects and path constraints look like); `ties` more rows tie the chains'
/// last four blocks together (each on all their variables: so many that the ordering takes them
/// last). As
/// triplets of the lower triangle. Its elimination tree has one subtree per chain under the
/// ties, which the threads can take apart.
Kkt chainKkt(int chains, int points, int size, int constraints, int ties, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const int blocks = chains * points;
  Kkt k;
  k.n = blocks * size, k.m = blocks * constraints + ties;
  k.dense = Eigen::MatrixXd::Zero(k.n + k.m, k.n + k.m);
  for (int t = 0; t < blocks; ++t)
    for (int a = 0; a < size; ++a) {
      const int i = t * size + a;
      k.add(i, i, 2.0 + u(rng));
      for (int b = 0; b < a; ++b) k.add(i, t * size + b, 0.2 * u(rng));
    }
  for (int t = 0; t < blocks; ++t) {
    const int next = (t + 1) % points == 0 ? t : t + 1;  // the same chain's next block
    for (int c = 0; c < constraints; ++c) {
      const int row = k.n + t * constraints + c;
      k.add(row, t * size + c % size, 1 + 0.5 * u(rng));
      for (int a = 0; a < size; a += 2) k.add(row, next * size + a, u(rng));
      k.add(row, row, 0.0);
    }
  }
  for (int r = 0; r < ties; ++r) {
    const int tie = k.n + blocks * constraints + r;
    for (int chain = 0; chain < chains; ++chain)
      for (int a = 0; a < 4 * size; ++a) k.add(tie, ((chain + 1) * points - 4) * size + a, u(rng));
    k.add(tie, tie, 0.0);
  }
  return k;
}

TEST(SparseLdlt, OnThreadsGivesTheSameBitsAsOnOneThread) {
  // Large enough for the elimination tree to be split (luxo_jump's KKT system has 5626 rows).
  const Kkt k = chainKkt(3, 60, 12, 8, 3, 5);
  const int size = k.n + k.m;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(size, -1, 2);
  SparseLdlt serial;
  serial.analyze(size, k.m, static_cast<int>(k.rows.size()), k.rows.data(), k.cols.data());
  EXPECT_EQ(serial.threadsUsed(), 1);
  ASSERT_TRUE(serial.factorize(k.values.data()));
  Eigen::VectorXd expected = b;
  serial.solve(expected.data());
  EXPECT_LT((k.dense * expected - b).lpNorm<Eigen::Infinity>(), 1e-12 * (1 + expected.lpNorm<Eigen::Infinity>()));
  for (const int threads : {2, 3}) {
    SCOPED_TRACE(threads);
    WorkerPool pool(threads);
    SparseLdlt parallel(&pool);
    parallel.analyze(size, k.m, static_cast<int>(k.rows.size()), k.rows.data(), k.cols.data());
    EXPECT_EQ(parallel.threadsUsed(), threads);  // the point of the test: the tree was split
    // Twice: the second factorization must not see the first one's marks.
    for (int repeat = 0; repeat < 2; ++repeat) {
      ASSERT_TRUE(parallel.factorize(k.values.data()));
      EXPECT_EQ(parallel.negativePivots(), serial.negativePivots());
      Eigen::VectorXd x = b;
      parallel.solve(x.data());
      for (int i = 0; i < size; ++i) ASSERT_EQ(x[i], expected[i]) << "entry " << i;
    }
  }
}

TEST(SparseLdlt, ASmallSystemStaysOnOneThread) {
  // Handing rows to a thread costs more than a small factorization takes.
  const Kkt k = randomKkt(40, 15, 3.0, 7);
  WorkerPool pool(2);
  SparseLdlt f(&pool);
  f.analyze(k.n + k.m, k.m, static_cast<int>(k.rows.size()), k.rows.data(), k.cols.data());
  EXPECT_EQ(f.threadsUsed(), 1);
}

TEST(SparseLdlt, AnEntryOutsideTheMatrixOrTooManyDualRowsThrow) {
  const std::vector<int> rows{0, 3}, cols{0, 1};
  SparseLdlt f;
  EXPECT_THROW(f.analyze(3, 1, 2, rows.data(), cols.data()), Error);
  EXPECT_THROW(f.analyze(3, 4, 1, rows.data(), cols.data()), Error);
}

}  // namespace
}  // namespace spacetime
