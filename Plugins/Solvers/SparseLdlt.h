#pragma once
#include <vector>

namespace spacetime {

class WorkerPool;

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
/// iterative refinement against K itself.
///
/// Inertia: the count of negative pivots (Sylvester's law of inertia), which is K's while delta
/// stays below K's smallest eigenvalue magnitude. A pivot smaller than one rounding unit of the
/// terms summed into it has no sign this factorization can tell, so it counts with its row's sign
/// (primal +, dual -, as in any quasi-definite matrix): AMD eliminates most constraint rows first,
/// with the pivot -delta, so later pivots sum terms of size 1 / delta, and reading the sign of
/// their rounding noise made Ipopt keep a needless regularization to the end. The price: a
/// negative curvature that small is not seen either. The one singularity reported is a row that
/// holds only its diagonal, and that diagonal 0.
///
/// Threads (with a WorkerPool): rows of L in disjoint subtrees of the elimination tree do not
/// depend on each other (row k of L needs only the rows of k's subtree). analyze() splits the
/// tree by proportional mapping (Pothen and Sun 1993, "A mapping algorithm for parallel sparse
/// Cholesky factorization", SIAM J. Sci. Comput. 14): it descends from the roots, moving the
/// heaviest subtree's root into a serial top part, until the subtrees below pack into the pool's
/// blocks with the least estimated time. Each block then computes its subtrees' rows in
/// increasing order, and the caller the top rows after them. The triangular solves split the
/// same way. Every entry is computed by the same operations in the same order as with one
/// thread, so the results are the same to the last bit on any number of threads (tested).
///
/// Why, next to MUMPS: on spacetime problems' KKT systems (hundreds to ten thousand rows) MUMPS
/// spends much of each call in its own bookkeeping, so this is several times faster
/// (Tests/Benchmarks/RESULTS.md); without pivoting it is less robust on ill-conditioned systems.
/// The ordering and the symbolic analysis are SuiteSparse's; the numeric factorization and the
/// solves are LDL's loops written out here (ldl_numeric, ldl_lsolve, ldl_ltsolve), so that they
/// can run over a subset of the rows.
class SparseLdlt {
 public:
  /// `workers`: threads to factorize and solve on (nullptr: the calling thread alone). The pool
  /// must outlive this object, and no one else may run work on it during its calls.
  explicit SparseLdlt(WorkerPool* workers = nullptr) : workers_(workers) {}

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
  /// How many threads the factorization and the solves use (after analyze()): 1 without a
  /// pool, or when the elimination tree does not split usefully or the work is too small.
  int threadsUsed() const { return blockRows_.empty() ? 1 : static_cast<int>(blockRows_.size()); }

 private:
  /// y = K x in the permuted order, from the upper triangle.
  void multiply(const std::vector<double>& x, std::vector<double>& y) const;
  void solveRegularized(std::vector<double>& x) const;
  /// analyze()'s first step: checks the entries, orders K + K^T by AMD (perm_, permInverse_,
  /// sign_) and returns the off-diagonal pattern's column starts (column v has
  /// start[v + 1] - start[v] entries). Throws Error as analyze() does.
  std::vector<int> orderByAmd(int numDual, int nnz, const int* rows, const int* cols);
  /// analyze()'s second step: the permuted upper triangle (ap_, ai_) and where each input entry
  /// goes in it (entryOf_, diagonal_, isolated_, firstAtPosition_, unreached_, kx_).
  void buildPermutedPattern(int nnz, const int* rows, const int* cols, const std::vector<int>& columnStart);
  /// analyze()'s last step: L's pattern (ldl_symbolic, li_), the schedule, the solves' buffers.
  void analyzeFactor();
  /// The parallel schedule: blockRows_ and topRows_, groupEnd_, topColumns_.
  void schedule(const std::vector<double>& rowWork);
  /// ldl_numeric's loop for `rows` (increasing; their subtrees' other rows done already).
  /// Returns false at a zero pivot.
  struct Workspace {
    std::vector<double> y;
    std::vector<int> pattern, flag;
  };
  bool factorRows(const std::vector<int>& rows, Workspace& w);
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
  std::vector<double> kx_;               // K's values in the permuted upper triangle
  std::vector<char> firstAtPosition_;    // input entry: the first to reach its position in kx_
  std::vector<int> unreached_;           // positions of kx_ no input entry reaches
  std::vector<int> lp_, parent_, lnz_, li_;
  std::vector<double> lx_, d_;
  std::vector<char> undetermined_;  // pivots smaller than the rounding error of their sums
  WorkerPool* workers_ = nullptr;
  // The schedule: per pool block, the rows of its subtrees (empty: one thread does everything);
  // the rows of the serial top part (every row with one thread), increasing. Per column of L,
  // where its entries in top rows begin (they follow those in its own block's rows), and the
  // columns with entries in top rows, increasing.
  std::vector<std::vector<int>> blockRows_;
  std::vector<int> topRows_, groupEnd_, topColumns_;
  std::vector<Workspace> workspaces_;  // per block (the top rows use block 0's)
  mutable std::vector<double> b_, x_, best_, residual_, correction_;  // solve()'s, in the permuted order
  mutable double bNorm_ = 0;
};

}  // namespace spacetime
