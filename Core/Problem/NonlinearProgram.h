#pragma once
/// @file The transcribed optimization problem as a solver sees it.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "Core/Problem/ConstraintRowInfo.h"

namespace spacetime {

class WorkerPool;

/// Whether a bound bounds anything: magnitudes of 1e19 and above are no bound (Ipopt's convention).
inline bool isFiniteBound(double b) { return b > -1e19 && b < 1e19; }

/// min f(x) s.t. xl <= x <= xu, gl <= g(x) <= gu, with a sparse constraint Jacobian.
class NonlinearProgram {
 public:
  virtual ~NonlinearProgram() = default;
  virtual int numVariables() const = 0;
  virtual int numConstraints() const = 0;
  virtual void variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const = 0;
  virtual void constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const = 0;
  virtual Eigen::VectorXd initialGuess() const = 0;
  virtual double objective(const Eigen::VectorXd& x) = 0;
  virtual void objectiveGradient(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) = 0;
  virtual void constraints(const Eigen::VectorXd& x, Eigen::VectorXd& values) = 0;
  /// The Jacobian's nonzero positions (fixed for the problem).
  virtual void jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const = 0;
  /// The Jacobian's values in the order of jacobianStructure().
  virtual void jacobianValues(const Eigen::VectorXd& x, Eigen::VectorXd& values) = 0;
  /// What hessianValues() computes: without the curvature of the model's dynamics (Gauss-Newton
  /// in the generalized forces) or with it (exact up to differencing error).
  enum class HessianKind { GaussNewton, Exact };
  /// Chooses what hessianValues() computes; a program with one kind only ignores it.
  virtual void setHessianKind(HessianKind kind) {}
  /// Whether hessianStructure()/hessianValues() are provided.
  virtual bool hasHessian() const { return false; }
  /// Lower-triangle nonzero positions (row >= col) of the Hessian of the Lagrangian.
  virtual void hessianStructure(std::vector<int>& rows, std::vector<int>& cols) const {}
  /// Values of objectiveFactor * Hess f + sum_i multipliers_i Hess g_i, in structure order.
  virtual void hessianValues(const Eigen::VectorXd& x, double objectiveFactor, const Eigen::VectorXd& multipliers,
                             Eigen::VectorXd& values) {}
  /// Threads a solver may run its own work on (its linear algebra) between the program's calls:
  /// the program's evaluation threads, or nullptr (one thread). The program never runs work on
  /// them outside its own calls, and they live as long as the program.
  virtual WorkerPool* threads() { return nullptr; }
  /// For diagnostics: the component, quantity and times (on x's own time axis) of a constraint row.
  virtual ConstraintRowInfo describeConstraint(int row, const Eigen::VectorXd& x) const {
    return {"constraint " + std::to_string(row), "", {}, false};
  }
  virtual std::string variableName(int i) const { return "variable " + std::to_string(i); }
  /// The first objective term or constraint row that evaluated to NaN or infinity since the
  /// program was built, by component and time, e.g. "objective 'effort' (PythonObjective)
  /// returned nan at t = 0.35 s"; empty while every value was finite. A solver stops when it
  /// becomes non-empty.
  virtual std::string nonFiniteEvaluation() const { return {}; }
  /// The magnitude the program's force rows are measured in (a model's weight M g, in newtons); 0
  /// when it has none. A solver may scale a much smaller objective up to it (IpoptSolver's
  /// scale_objective).
  virtual double forceScale() const { return 0; }
  /// Whether the initial guess is a solution of a nearby program (the previous solution on a
  /// refined mesh), so that a solver may start as close to the end of its path as that allows.
  virtual bool startsNearSolution() const { return false; }
  /// Multipliers to start from with the initial guess (SolverResult's convention: one lambda per
  /// constraint row, zL and zU per variable), or false when the program has none (the solver
  /// estimates its own). A solver may then start its dual iterate there too.
  virtual bool initialMultipliers(Eigen::VectorXd& lambda, Eigen::VectorXd& zL, Eigen::VectorXd& zU) const {
    return false;
  }
};

}  // namespace spacetime
