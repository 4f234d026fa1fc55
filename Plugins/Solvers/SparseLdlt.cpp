#include "Plugins/Solvers/SparseLdlt.h"

#include <suitesparse/amd.h>
extern "C" {  // SuiteSparse 5.12's ldl.h, unlike amd.h, declares no C linkage itself
#include <suitesparse/ldl.h>
}

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "Core/Common/Error.h"
#include "Core/Common/WorkerPool.h"

namespace spacetime {

namespace {

/// The static regularization: larger values change the inertia Ipopt hears too often, smaller
/// ones make the factor grow like 1/delta (AMD eliminates most constraint rows first, with the
/// pivot -delta) until the end game stalls; Tests/Benchmarks/RESULTS.md has the measurements.
constexpr double kDelta = 1e-10;
/// Refinement: at most this many corrections, while each at least halves the residual.
constexpr int kMaxRefinements = 4;
/// Refinement stops once |b - K x| is this small against |b| + |K| |x| (max norms). Ipopt takes
/// the solution as it is (IpoptSolver turns on its fast_step_computation with ldlt); its own
/// check, when on, asks 1e-10 of its whole system.
constexpr double kRefinedResidual = 1e-14;
/// Threads only for a factorization of at least this much work (inner-loop steps, about one
/// multiply-add each: ~50 us), and only where the schedule's estimate is at most this share of
/// one thread's: handing work to a thread and back costs a few microseconds per call.
constexpr double kMinParallelWork = 5e4;
constexpr double kMaxParallelShare = 0.8;
/// The proportional mapping moves at most this many subtree roots into the top part.
constexpr int kMaxMappingSteps = 256;

}  // namespace

void SparseLdlt::analyze(int n, int numDual, int nnz, const int* rows, const int* cols) {
  if (n < 0 || numDual < 0 || numDual > n)
    throw Error("SparseLdlt: " + std::to_string(numDual) + " dual rows of " + std::to_string(n));
  n_ = n;
  const std::vector<int> columnStart = orderByAmd(numDual, nnz, rows, cols);
  buildPermutedPattern(nnz, rows, cols, columnStart);
  analyzeFactor();
}

std::vector<int> SparseLdlt::orderByAmd(int numDual, int nnz, const int* rows, const int* cols) {
  const int n = n_;
  // The pattern of K + K^T without the diagonal, for AMD (compressed columns).
  std::vector<int> count(n + 1, 0);
  for (int k = 0; k < nnz; ++k) {
    if (rows[k] < 0 || rows[k] >= n || cols[k] < 0 || cols[k] >= n)
      throw Error("SparseLdlt: entry " + std::to_string(k) + " at (" + std::to_string(rows[k]) + ", " +
                  std::to_string(cols[k]) + ") is outside a matrix of size " + std::to_string(n));
    if (rows[k] != cols[k]) ++count[rows[k] + 1], ++count[cols[k] + 1];
  }
  for (int j = 0; j < n; ++j) count[j + 1] += count[j];
  std::vector<int> fullP(count), fullI(std::max(count[n], 1));
  for (int k = 0; k < nnz; ++k)
    if (rows[k] != cols[k]) fullI[fullP[cols[k]]++] = rows[k], fullI[fullP[rows[k]]++] = cols[k];
  perm_.assign(n, 0);
  if (n > 0 && amd_order(n, count.data(), fullI.data(), perm_.data(), nullptr, nullptr) < AMD_OK)
    throw Error("SparseLdlt: AMD failed to order a matrix of size " + std::to_string(n));
  permInverse_.assign(n, 0);
  for (int i = 0; i < n; ++i) permInverse_[perm_[i]] = i;
  sign_.assign(n, 1.0);
  for (int i = 0; i < n; ++i)
    if (perm_[i] >= n - numDual) sign_[i] = -1.0;
  return count;
}

void SparseLdlt::buildPermutedPattern(int nnz, const int* rows, const int* cols, const std::vector<int>& columnStart) {
  const int n = n_;
  // The permuted upper triangle: entry (i, j) goes to column max(i', j'), row min(i', j'). Every
  // diagonal is present (the regularization goes there). Duplicates share one position.
  std::vector<std::vector<int>> columnRows(n);
  for (int j = 0; j < n; ++j) columnRows[j].push_back(j);
  for (int k = 0; k < nnz; ++k) {
    const int a = permInverse_[rows[k]], b = permInverse_[cols[k]];
    columnRows[std::max(a, b)].push_back(std::min(a, b));
  }
  ap_.assign(n + 1, 0);
  ai_.clear();
  for (int j = 0; j < n; ++j) {
    auto& r = columnRows[j];
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    ai_.insert(ai_.end(), r.begin(), r.end());
    ap_[j + 1] = static_cast<int>(ai_.size());
  }
  isolated_.assign(n, false);
  for (int v = 0; v < n; ++v) isolated_[permInverse_[v]] = columnStart[v] == columnStart[v + 1];
  diagonal_.assign(n, 0);
  for (int j = 0; j < n; ++j) diagonal_[j] = ap_[j + 1] - 1;  // sorted: the diagonal is last
  entryOf_.assign(nnz, 0);
  for (int k = 0; k < nnz; ++k) {
    const int a = permInverse_[rows[k]], b = permInverse_[cols[k]];
    const int j = std::max(a, b), i = std::min(a, b);
    entryOf_[k] = static_cast<int>(std::lower_bound(ai_.begin() + ap_[j], ai_.begin() + ap_[j + 1], i) - ai_.begin());
  }
  kx_.assign(ai_.size(), 0.0);
  // factorize() assigns each position's first entry and adds the others (no clearing pass), and
  // zeroes the positions no entry reaches (diagonals Ipopt does not give).
  firstAtPosition_.assign(nnz, 0);
  std::vector<char> reached(ai_.size(), 0);
  for (int k = 0; k < nnz; ++k)
    if (!reached[entryOf_[k]]) reached[entryOf_[k]] = 1, firstAtPosition_[k] = 1;
  unreached_.clear();
  for (std::size_t q = 0; q < reached.size(); ++q)
    if (!reached[q]) unreached_.push_back(static_cast<int>(q));
}

void SparseLdlt::analyzeFactor() {
  const int n = n_;
  lp_.assign(n + 1, 0);
  parent_.assign(n, 0);
  lnz_.assign(n, 0);
  std::vector<int> symbolicFlag(n, 0);
  ldl_symbolic(n, ap_.data(), ai_.data(), lp_.data(), parent_.data(), lnz_.data(), symbolicFlag.data(), nullptr, nullptr);
  li_.assign(std::max(lp_[n], 1), 0);
  lx_.assign(std::max(lp_[n], 1), 0.0);
  d_.assign(n, 0.0);
  undetermined_.assign(n, 0);
  // Row k's pattern as ldl_numeric finds it (the etree walks from column k's entries), for the
  // rows of L's entries (ldl_numeric writes the same ones) and for each row's work: the inner
  // loop over column i's entries so far, for every i in the pattern.
  std::vector<int> filled(n, 0), mark(n, -1);
  std::vector<double> rowWork(n, 1.0);
  for (int k = 0; k < n; ++k) {
    mark[k] = k;
    for (int p = ap_[k]; p < ap_[k + 1]; ++p)
      for (int i = ai_[p]; mark[i] != k; i = parent_[i]) {
        mark[i] = k;
        rowWork[k] += filled[i] + 1;
        li_[lp_[i] + filled[i]++] = k;
      }
  }
  schedule(rowWork);
  b_.assign(n, 0.0);
  x_.assign(n, 0.0);
  best_.assign(n, 0.0);
  residual_.assign(n, 0.0);
  correction_.assign(n, 0.0);
}

bool SparseLdlt::factorize(const double* values) {
  for (std::size_t k = 0; k < entryOf_.size(); ++k) {
    double& position = kx_[entryOf_[k]];
    position = firstAtPosition_[k] ? values[k] : position + values[k];
  }
  for (int q : unreached_) kx_[q] = 0.0;
  kNorm_ = 0;
  for (double v : kx_) kNorm_ = std::max(kNorm_, std::abs(v));
  // Marks from the last factorization could equal a row's index where that row's walk reaches
  // columns it did not mark itself (the top rows walk into every block's with block 0's marks).
  for (Workspace& w : workspaces_) std::fill(w.flag.begin(), w.flag.end(), -1);
  bool regular = true;
  if (!blockRows_.empty()) {
    std::vector<char> blockRegular(blockRows_.size(), 1);
    workers_->run([&](int b) { blockRegular[b] = factorRows(blockRows_[b], workspaces_[b]); });
    for (char r : blockRegular) regular = regular && r;
  }
  if (!regular || !factorRows(topRows_, workspaces_[0])) return false;
  // K itself is singular where a row holds only its diagonal and that is 0 (a variable that
  // enters nothing: IpoptSolver's inertia_correction from_last relies on Ipopt hearing so, as
  // MUMPS tells it). The regularization would hide that.
  for (int j = 0; j < n_; ++j)
    if (isolated_[j] && kx_[diagonal_[j]] == 0) return false;
  // The inertia: a pivot below the rounding of the terms summed into it has no sign this
  // factorization can tell; it counts with its row's (primal +, dual -), the sign every pivot has
  // in a KKT matrix of the inertia Ipopt asks for (see the class notes).
  negative_ = 0;
  for (int k = 0; k < n_; ++k) negative_ += undetermined_[k] ? sign_[k] < 0 : d_[k] < 0;
  return true;
}

void SparseLdlt::multiply(const std::vector<double>& x, std::vector<double>& y) const {
  // K from its stored upper triangle, through Eigen's symmetric product.
  const Eigen::Map<const Eigen::SparseMatrix<double, Eigen::ColMajor, int>> upper(
      n_, n_, static_cast<int>(kx_.size()), ap_.data(), ai_.data(), kx_.data());
  Eigen::Map<Eigen::VectorXd>(y.data(), n_).noalias() =
      upper.selfadjointView<Eigen::Upper>() * Eigen::Map<const Eigen::VectorXd>(x.data(), n_);
}

void SparseLdlt::solveRegularized(std::vector<double>& x) const {
  // ldl_lsolve, ldl_dsolve and ldl_ltsolve, with each x[i] updated in the same order as there:
  // L y = b column by column in increasing order, each column's update of a row in its own
  // block first (the blocks at once), then those of the top rows, in increasing column order;
  // L^T x = y row by row in decreasing order, the top rows first (they need only each other),
  // then each block's.
  const bool parallel = !blockRows_.empty();
  if (parallel)
    workers_->run([&](int b) {
      for (int j : blockRows_[b]) {
        const double xj = x[j];
        for (int p = lp_[j]; p < groupEnd_[j]; ++p) x[li_[p]] -= lx_[p] * xj;
      }
    });
  for (int j : topColumns_) {
    const double xj = x[j];
    for (int p = groupEnd_[j]; p < lp_[j + 1]; ++p) x[li_[p]] -= lx_[p] * xj;
  }
  for (int j = 0; j < n_; ++j) x[j] /= d_[j];
  auto backward = [&](const std::vector<int>& rows) {
    for (auto it = rows.rbegin(); it != rows.rend(); ++it) {
      const int j = *it;
      double xj = x[j];
      for (int p = lp_[j]; p < lp_[j + 1]; ++p) xj -= lx_[p] * x[li_[p]];
      x[j] = xj;
    }
  };
  backward(topRows_);
  if (parallel) workers_->run([&](int b) { backward(blockRows_[b]); });
}

bool SparseLdlt::factorRows(const std::vector<int>& rows, Workspace& w) {
  // ldl_numeric (Davis 2005), row k of L from the rows before it in its subtree: y = the upper
  // part of K's column k, then the sparse triangular solve with the rows of L in k's pattern
  // (found by walking the elimination tree up from each entry), in topological order.
  double* y = w.y.data();
  int* pattern = w.pattern.data();
  int* flag = w.flag.data();
  const double* kx = kx_.data();
  for (int k : rows) {
    y[k] = 0.0;
    int top = n_;
    flag[k] = k;
    lnz_[k] = 0;
    for (int p = ap_[k]; p < ap_[k + 1]; ++p) {
      int i = ai_[p];
      y[i] += kx[p];
      int len = 0;
      for (; flag[i] != k; i = parent_[i]) {
        pattern[len++] = i;
        flag[i] = k;
      }
      while (len > 0) pattern[--top] = pattern[--len];
    }
    d_[k] = y[k] + sign_[k] * kDelta;  // the regularization (K's diagonal is column k's only entry in row k)
    double magnitude = std::abs(d_[k]);  // of the terms summed into d_[k]
    y[k] = 0.0;
    for (; top < n_; ++top) {
      const int i = pattern[top];
      const double yi = y[i];
      y[i] = 0.0;
      const int end = lp_[i] + lnz_[i];
      int p = lp_[i];
      for (; p < end; ++p) y[li_[p]] -= lx_[p] * yi;
      const double lki = yi / d_[i];
      d_[k] -= lki * yi;
      magnitude += std::abs(lki * yi);
      li_[p] = k;
      lx_[p] = lki;
      ++lnz_[i];
    }
    if (d_[k] == 0.0) return false;
    // Below one rounding unit of the terms' magnitudes summed: after a dual row's pivot -delta
    // the terms grow like 1 / delta, and the sign of what is left of them is noise.
    undetermined_[k] = std::abs(d_[k]) <= std::numeric_limits<double>::epsilon() * magnitude;
  }
  return true;
}

void SparseLdlt::schedule(const std::vector<double>& rowWork) {
  const int n = n_;
  blockRows_.clear();
  topRows_.clear();
  const int blocks = workers_ ? workers_->size() : 1;
  // Subtree work (children before parents: parent_[j] > j) and the children of each node.
  std::vector<double> subtree(rowWork);
  std::vector<std::vector<int>> children(n);
  std::vector<int> candidates;  // roots of the subtrees below the top part
  for (int j = 0; j < n; ++j) {
    if (parent_[j] >= 0) {
      subtree[parent_[j]] += subtree[j];
      children[parent_[j]].push_back(j);
    } else {
      candidates.push_back(j);
    }
  }
  double total = 0;
  for (double w : rowWork) total += w;
  // Longest-processing-time packing of the candidates into the blocks: their bins, its estimate.
  std::vector<int> bin(n, -1);
  auto pack = [&](std::vector<int>& c, bool assign) {
    std::sort(c.begin(), c.end(), [&](int a, int b) { return subtree[a] > subtree[b] || (subtree[a] == subtree[b] && a < b); });
    std::vector<double> load(blocks, 0.0);
    for (int v : c) {
      const int b = static_cast<int>(std::min_element(load.begin(), load.end()) - load.begin());
      load[b] += subtree[v];
      if (assign) bin[v] = b;
    }
    return *std::max_element(load.begin(), load.end());
  };
  double best = total, topWork = 0;
  std::vector<int> bestCandidates;
  if (blocks > 1 && total >= kMinParallelWork) {
    for (int step = 0; step < kMaxMappingSteps && !candidates.empty(); ++step) {
      const double estimate = topWork + pack(candidates, false);  // sorted: heaviest first
      if (estimate < best) best = estimate, bestCandidates = candidates;
      const int heaviest = candidates.front();
      if (children[heaviest].empty()) break;
      topWork += rowWork[heaviest];
      if (topWork >= best) break;
      candidates.erase(candidates.begin());
      candidates.insert(candidates.end(), children[heaviest].begin(), children[heaviest].end());
    }
  }
  // Each node's block: its subtree root's, -1 for the top part (parents first, so decreasing).
  std::vector<int> owner(n, -1);
  const bool parallel = !bestCandidates.empty() && best <= kMaxParallelShare * total;
  if (parallel) {
    pack(bestCandidates, true);
    for (int j = n - 1; j >= 0; --j) owner[j] = bin[j] >= 0 ? bin[j] : (parent_[j] >= 0 ? owner[parent_[j]] : -1);
    blockRows_.assign(blocks, {});
  }
  for (int j = 0; j < n; ++j) (owner[j] >= 0 ? blockRows_[owner[j]] : topRows_).push_back(j);
  // A column's entries are in increasing row order: its own block's ancestors, then top rows.
  groupEnd_.assign(n, 0);
  topColumns_.clear();
  for (int j = 0; j < n; ++j) {
    int p = lp_[j];
    if (owner[j] >= 0)
      while (p < lp_[j + 1] && owner[li_[p]] >= 0) ++p;
    groupEnd_[j] = p;
    if (p < lp_[j + 1]) topColumns_.push_back(j);
  }
  workspaces_.assign(parallel ? blocks : 1, Workspace{std::vector<double>(n, 0.0), std::vector<int>(n, 0), std::vector<int>(n, -1)});
}

double SparseLdlt::residual(const std::vector<double>& x) const {
  multiply(x, residual_);
  double norm = 0, xNorm = 0;
  for (int i = 0; i < n_; ++i) {
    residual_[i] = b_[i] - residual_[i];
    norm = std::max(norm, std::abs(residual_[i]));
    xNorm = std::max(xNorm, std::abs(x[i]));
  }
  return norm / (bNorm_ + kNorm_ * xNorm);
}

void SparseLdlt::solve(double* rhs) const {
  // Everything in the permuted order: b' = P b, x = P^T x'.
  bNorm_ = 0;
  for (int i = 0; i < n_; ++i) {
    b_[i] = rhs[perm_[i]];
    bNorm_ = std::max(bNorm_, std::abs(b_[i]));
  }
  if (bNorm_ == 0) return;  // x = 0
  x_ = b_;
  solveRegularized(x_);
  // Refinement against K: x += (K + E)^-1 (b - K x), E the regularization.
  double last = INFINITY;
  for (int step = 0;; ++step) {
    const double r = residual(x_);
    if (r <= kRefinedResidual) break;
    if (!(r < 0.5 * last)) {
      if (!(r <= last)) x_ = best_;  // the last correction made it worse
      break;
    }
    if (step == kMaxRefinements) break;
    last = r;
    best_ = x_;
    correction_ = residual_;
    solveRegularized(correction_);
    for (int i = 0; i < n_; ++i) x_[i] += correction_[i];
  }
  for (int i = 0; i < n_; ++i) rhs[perm_[i]] = x_[i];
}

}  // namespace spacetime
