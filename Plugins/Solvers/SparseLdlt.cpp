#include "Plugins/Solvers/SparseLdlt.h"

#include <suitesparse/amd.h>
extern "C" {  // SuiteSparse 5.12's ldl.h, unlike amd.h, declares no C linkage itself
#include <suitesparse/ldl.h>
}

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <string>

#include "Core/Common/Error.h"

namespace spacetime {

namespace {

/// The static regularization. Measured on the Luxo setups (Tests/Benchmarks/RESULTS.md): with
/// 1e-8 (Clarabel's default) the inertia Ipopt hears differs from K's often enough that luxo_jump
/// took 141 iterations to another optimum; with 1e-10 it takes MUMPS's path (51 iterations, the
/// same optimum); with 1e-12 the end game stalls at "acceptable": AMD eliminates most constraint
/// rows before their variables, with the pivot -delta, so the factor grows like 1/delta.
constexpr double kDelta = 1e-10;
/// Refinement: at most this many corrections, while each at least halves the residual.
constexpr int kMaxRefinements = 4;
/// Refinement stops once |b - K x| is this small against |b| + |K| |x| (max norms; Ipopt's own
/// check then asks 1e-10 of its whole system).
constexpr double kRefinedResidual = 1e-14;

}  // namespace

void SparseLdlt::analyze(int n, int numDual, int nnz, const int* rows, const int* cols) {
  if (n < 0 || numDual < 0 || numDual > n)
    throw Error("SparseLdlt: " + std::to_string(numDual) + " dual rows of " + std::to_string(n));
  n_ = n;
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
  for (int v = 0; v < n; ++v) isolated_[permInverse_[v]] = count[v] == count[v + 1];
  diagonal_.assign(n, 0);
  for (int j = 0; j < n; ++j) diagonal_[j] = ap_[j + 1] - 1;  // sorted: the diagonal is last
  entryOf_.assign(nnz, 0);
  for (int k = 0; k < nnz; ++k) {
    const int a = permInverse_[rows[k]], b = permInverse_[cols[k]];
    const int j = std::max(a, b), i = std::min(a, b);
    entryOf_[k] = static_cast<int>(std::lower_bound(ai_.begin() + ap_[j], ai_.begin() + ap_[j + 1], i) - ai_.begin());
  }
  kx_.assign(ai_.size(), 0.0);
  regularizedx_.assign(ai_.size(), 0.0);

  lp_.assign(n + 1, 0);
  parent_.assign(n, 0);
  lnz_.assign(n, 0);
  flag_.assign(n, 0);
  ldl_symbolic(n, ap_.data(), ai_.data(), lp_.data(), parent_.data(), lnz_.data(), flag_.data(), nullptr, nullptr);
  li_.assign(std::max(lp_[n], 1), 0);
  lx_.assign(std::max(lp_[n], 1), 0.0);
  d_.assign(n, 0.0);
  y_.assign(n, 0.0);
  pattern_.assign(n, 0);
  b_.assign(n, 0.0);
  x_.assign(n, 0.0);
  best_.assign(n, 0.0);
  residual_.assign(n, 0.0);
  correction_.assign(n, 0.0);
}

bool SparseLdlt::factorize(const double* values) {
  std::fill(kx_.begin(), kx_.end(), 0.0);
  for (std::size_t k = 0; k < entryOf_.size(); ++k) kx_[entryOf_[k]] += values[k];
  regularizedx_ = kx_;
  kNorm_ = 0;
  for (double v : kx_) kNorm_ = std::max(kNorm_, std::abs(v));
  for (int j = 0; j < n_; ++j) regularizedx_[diagonal_[j]] += sign_[j] * kDelta;
  const int done = ldl_numeric(n_, ap_.data(), ai_.data(), regularizedx_.data(), lp_.data(), parent_.data(),
                               lnz_.data(), li_.data(), lx_.data(), d_.data(), y_.data(), pattern_.data(),
                               flag_.data(), nullptr, nullptr);
  if (done != n_) return false;
  // K itself is singular where a row holds only its diagonal and that is 0 (a variable that
  // enters nothing: IpoptSolver's inertia_correction from_last relies on Ipopt hearing so, as
  // MUMPS tells it). The regularization would hide that.
  for (int j = 0; j < n_; ++j)
    if (isolated_[j] && kx_[diagonal_[j]] == 0) return false;
  negative_ = static_cast<int>(std::count_if(d_.begin(), d_.end(), [](double d) { return d < 0; }));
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
  auto* lp = const_cast<int*>(lp_.data());
  auto* li = const_cast<int*>(li_.data());
  auto* lx = const_cast<double*>(lx_.data());
  ldl_lsolve(n_, x.data(), lp, li, lx);
  ldl_dsolve(n_, x.data(), const_cast<double*>(d_.data()));
  ldl_ltsolve(n_, x.data(), lp, li, lx);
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
