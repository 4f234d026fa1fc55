#pragma once
#include <memory>

namespace spacetime {

class WorkerPool;

/// SparseLdlt as Ipopt's linear solver, for the duration of one IpoptSolver::solve on this
/// thread.
///
/// Debian's Ipopt 3.11 has MUMPS built in and an HSL loader: `LSL_setMA27` (HSLLoader.h, an
/// installed header) sets the four MA27 entry points Ipopt's `linear_solver ma27` calls. The
/// entry points installed here (once per process) keep no data of their own: MA27AD creates a
/// SparseLdlt in the current scope and writes its index into Ipopt's IKEEP array, MA27BD reads
/// it there and copies it into Ipopt's IW array, MA27CD reads it from IW. Ipopt keeps both
/// arrays for the life of its solver object, so several Ipopt solver objects in one solve (its
/// restoration phase builds its own) each find their own factorization. The SparseLdlt objects
/// live until the scope ends, after Ipopt's own objects are gone.
///
/// While a scope is alive, Ipopt's ma27 means SparseLdlt; with no scope, the entry points report
/// an error to Ipopt (never a crash).
class IpoptSparseLdltScope {
 public:
  /// `numConstraints`: the program's constraints, the last rows of every KKT system Ipopt builds
  /// for it (its restoration phase keeps the same constraints). Not so with Ipopt's
  /// fixed_variable_treatment make_constraint, which adds rows: SparseLdlt then regularizes those
  /// as primal rows, the matrix no longer quasi-definite by construction (it may still
  /// converge, on another path).
  /// `workers`: the threads every SparseLdlt of the scope factorizes and solves on (nullptr: the
  /// calling thread); they must outlive the scope.
  explicit IpoptSparseLdltScope(int numConstraints, WorkerPool* workers = nullptr);
  ~IpoptSparseLdltScope();
  IpoptSparseLdltScope(const IpoptSparseLdltScope&) = delete;
  IpoptSparseLdltScope& operator=(const IpoptSparseLdltScope&) = delete;

  struct Scope;  // the factorizations made in it

 private:
  std::unique_ptr<Scope> scope_;
  Scope* previous_;  // a scope this one is nested in (a solve inside a solve's callback), restored after
};

}  // namespace spacetime
