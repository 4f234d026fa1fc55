#pragma once
#include <vector>

namespace spacetime {

/// Sparse LDL^T factorization of an interior-point KKT matrix K = [H J^T; J -C] (symmetric
/// indefinite), for Ipopt's Newton steps.
///
/// Method: an approximate minimum degree ordering of K's pattern (Amestoy, Davis and Duff 1996,
/// SuiteSparse AMD), then the up-looking LDL^T of Davis (2005, "Algorithm 849: a concise sparse
/// Cholesky factorization package", ACM TOMS 31; SuiteSparse LDL) with 1x1 pivots in that fixed
/// order. No pivoting is needed because the matrix factorized is quasi-definite (Vanderbei 1995,
/// "Symmetric quasidefinite matrices", SIAM J. Optim. 5): a static regularization +delta on the
/// primal rows and -delta on the dual rows (the last `numDual` rows, where Ipopt puts the
/// constraints), as in OSQP's QDLDL and Clarabel. solve() takes the regularization out again by
/// iterative refinement against K itself. The inertia (negative pivots, Sylvester's law of
/// inertia) is that of the regularized matrix, which is K's while delta stays below K's
/// smallest eigenvalue magnitude. The one singularity reported is the one the regularization
/// would hide for sure: a row that holds only its diagonal, and that diagonal 0.
///
/// Why, next to MUMPS: on spacetime problems' KKT systems (hundreds to ten thousand rows) MUMPS
/// spends much of each call in its own bookkeeping (allocation, string compares, arrowhead
/// distribution), and it pivots. Here a factorization of luxo_jump's KKT system takes about
/// 1.8 ms against MUMPS's 5.6 ms (Tests/Benchmarks/RESULTS.md). Without pivoting, though, it is
/// less robust: the price is paid on hard problems, where the path Ipopt takes differs.
/// The factorization proper is SuiteSparse's; what is here is the mapping from Ipopt's triplets,
/// the regularization and the refinement.
class SparseLdlt {
 public:
  /// The pattern: `nnz` entries (rows[k], cols[k]), 0-based, in either triangle, duplicates
  /// allowed (they are summed). The last `numDual` of the n rows are dual rows.
  /// Throws Error for an index out of range or numDual outside [0, n].
  void analyze(int n, int numDual, int nnz, const int* rows, const int* cols);

  /// Factorizes K + diag(+delta primal, -delta dual) for the values parallel to the pattern.
  /// Returns false (singular) if a pivot is exactly zero, or a row holding only its diagonal has
  /// the value 0 there.
  bool factorize(const double* values);

  /// Number of negative pivots of the last successful factorization.
  int negativePivots() const { return negative_; }

  /// Solves K x = b in place (b in, x out), refining the regularized solve against K. Uses
  /// scratch of the object's own: one solve at a time per object.
  void solve(double* rhs) const;

  int size() const { return n_; }
  /// Entries of L below the diagonal (after analyze()).
  int factorEntries() const { return lp_.empty() ? 0 : lp_[n_]; }

 private:
  /// y = K x in the permuted order, from the upper triangle.
  void multiply(const std::vector<double>& x, std::vector<double>& y) const;
  void solveRegularized(std::vector<double>& x) const;
  /// residual_ = b_ - K x; returns |residual_| / (|b_| + |K| |x|), max norms.
  double residual(const std::vector<double>& x) const;

  int n_ = 0;
  int negative_ = 0;
  double kNorm_ = 0;  // largest |K_ij|
  std::vector<int> perm_, permInverse_;  // perm_[new] = old
  std::vector<int> ap_, ai_;             // permuted upper triangle (with every diagonal), CSC
  std::vector<int> entryOf_;             // input entry -> position in ai_
  std::vector<int> diagonal_;            // column -> position of its diagonal in ai_
  std::vector<bool> isolated_;           // a row with its diagonal only
  std::vector<double> sign_;             // +1 primal, -1 dual, in the permuted order
  std::vector<double> kx_, regularizedx_;
  std::vector<int> lp_, parent_, lnz_, li_;
  std::vector<double> lx_, d_;
  std::vector<double> y_;  // ldl_numeric's workspace, with pattern_ and flag_
  std::vector<int> pattern_, flag_;
  mutable std::vector<double> b_, x_, best_, residual_, correction_;  // solve()'s, in the permuted order
  mutable double bNorm_ = 0;
};

}  // namespace spacetime
