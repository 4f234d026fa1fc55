#include "Plugins/Solvers/IpoptSparseLdlt.h"

#include <HSLLoader.h>

#include <memory>
#include <mutex>
#include <vector>

#include "Plugins/Solvers/SparseLdlt.h"

namespace spacetime {

struct IpoptSparseLdltScope::Scope {
  int numConstraints = 0;
  WorkerPool* workers = nullptr;
  std::vector<std::unique_ptr<SparseLdlt>> factorizations;
};

namespace {

using Scope = IpoptSparseLdltScope::Scope;
thread_local Scope* current = nullptr;

/// MA27's INFO(1) values that Ipopt reads (HSL MA27 documentation): 0 success, -1 bad N, 3 rank
/// deficient (Ipopt: singular), and INFO(15) the number of negative eigenvalues.
constexpr ipfint kSuccess = 0, kBadInput = -1, kSingular = 3;

SparseLdlt* factorizationAt(ipfint handle) {
  if (!current || handle < 0 || handle >= static_cast<ipfint>(current->factorizations.size())) return nullptr;
  return current->factorizations[handle].get();
}

void ma27id(ipfint* icntl, double* cntl) {
  for (int i = 0; i < 30; ++i) icntl[i] = 0;
  for (int i = 0; i < 5; ++i) cntl[i] = 0;
}

void ma27ad(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, ipfint* /*iw*/, ipfint* /*liw*/,
            ipfint* ikeep, ipfint* /*iw1*/, ipfint* nsteps, ipfint* /*iflag*/, ipfint* /*icntl*/, double* /*cntl*/,
            ipfint* info, double* ops) {
  for (int i = 0; i < 20; ++i) info[i] = 0;
  *ops = 0;
  *nsteps = 1;
  if (!current || *n < 1 || *nz < 0 || current->numConstraints >= *n) {
    info[0] = kBadInput;
    return;
  }
  std::vector<int> rows(*nz), cols(*nz);
  for (int k = 0; k < *nz; ++k) rows[k] = irn[k] - 1, cols[k] = icn[k] - 1;  // Fortran's 1-based indices
  auto f = std::make_unique<SparseLdlt>(current->workers);
  try {
    f->analyze(*n, current->numConstraints, *nz, rows.data(), cols.data());
  } catch (const std::exception&) {
    info[0] = 1;  // MA27: an index out of range
    return;
  }
  ikeep[0] = static_cast<ipfint>(current->factorizations.size());
  current->factorizations.push_back(std::move(f));
  info[4] = 1;  // NRLNEC: Ipopt's real workspace holds only the matrix values (max(nz, 5 NRLNEC))
  info[5] = 1;  // NIRNEC: its integer workspace only our index (IW(1))
}

void ma27bd(ipfint* n, ipfint* /*nz*/, const ipfint* /*irn*/, const ipfint* /*icn*/, double* a, ipfint* /*la*/,
            ipfint* iw, ipfint* /*liw*/, ipfint* ikeep, ipfint* nsteps, ipfint* maxfrt, ipfint* /*iw1*/,
            ipfint* /*icntl*/, double* /*cntl*/, ipfint* info) {
  for (int i = 0; i < 20; ++i) info[i] = 0;
  *nsteps = 1;
  *maxfrt = 1;
  SparseLdlt* f = factorizationAt(ikeep[0]);
  if (!f || f->size() != *n) {
    info[0] = kBadInput;
    return;
  }
  iw[0] = ikeep[0];
  if (!f->factorize(a)) {
    info[0] = kSingular;
    return;
  }
  info[0] = kSuccess;
  info[14] = f->negativePivots();
}

void ma27cd(ipfint* n, double* /*a*/, ipfint* /*la*/, ipfint* iw, ipfint* /*liw*/, double* /*w*/,
            ipfint* /*maxfrt*/, double* rhs, ipfint* /*iw1*/, ipfint* /*nsteps*/, ipfint* /*icntl*/,
            double* /*cntl*/) {
  SparseLdlt* f = factorizationAt(iw[0]);
  if (!f || f->size() != *n) return;  // MA27CD has no status; Ipopt's residual check catches it
  f->solve(rhs);
}

}  // namespace

IpoptSparseLdltScope::IpoptSparseLdltScope(int numConstraints, WorkerPool* workers)
    : scope_(std::make_unique<Scope>()), previous_(current) {
  static std::once_flag installed;
  std::call_once(installed, [] { LSL_setMA27(ma27ad, ma27bd, ma27cd, ma27id); });
  scope_->numConstraints = numConstraints;
  scope_->workers = workers;
  current = scope_.get();
}

IpoptSparseLdltScope::~IpoptSparseLdltScope() { current = previous_; }

}  // namespace spacetime
