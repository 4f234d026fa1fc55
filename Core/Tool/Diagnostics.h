#pragma once
/// @file What the tool tells a user about a solve that struggles: the constraints furthest from
/// holding, and derivatives that disagree with differences of the whole program. Both work on
/// any NonlinearProgram and name rows and variables by its describeConstraint()/variableName()
/// (SpacetimeProblem's say component, time on the solution's axis and quantity:
/// "GeneralizedForceBounds 'torque_limits' at t = 0.5 s: q1 generalized force").
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "Core/Problem/NonlinearProgram.h"

namespace spacetime {

/// One constraint row at a point.
struct ConstraintViolation {
  int row = 0;
  ConstraintRowInfo info;  ///< describeConstraint(row, x)
  std::string name;        ///< constraintRowText(info)
  double value = 0, lower = 0, upper = 0;
  double violation = 0;  ///< how far value is outside [lower, upper] (> 0)
};

/// The `count` rows furthest outside their bounds at x, worst first. A row within `tolerance`
/// times max(1, |bound|) of its bounds is left out (the solver accepted it: Ipopt relaxes each
/// bound by its tolerance relative to the bound), so there may be fewer. Bounds of magnitude
/// >= 1e19 are no bounds (Ipopt's convention).
std::vector<ConstraintViolation> worstConstraintViolations(NonlinearProgram& program, const Eigen::VectorXd& x,
                                                           int count = 10, double tolerance = 0);
/// One line per violation: "  1.2e-03  NAME = VALUE (bounds LOWER, UPPER)".
std::string formatViolations(const std::vector<ConstraintViolation>& violations);

/// One entry of the objective gradient (row -1) or of the constraint Jacobian.
struct DerivativeDisagreement {
  int row = -1;  ///< constraint row, or -1 for the objective gradient
  int column = 0;
  std::string rowName;       ///< "objective" or constraintRowText(describeConstraint(row, x))
  std::string variableName;  ///< variableName(column)
  double analytic = 0;       ///< the program's value (0 where its structure has no entry)
  double differenced = 0;    ///< central difference of the whole program in that variable
  double error = 0;          ///< |analytic - differenced| / max(1, |differenced|)
  bool inStructure = true;   ///< false: the Jacobian's structure has no entry there
};

struct DerivativeCheckOptions {
  double relativeStep = 1e-6;  ///< h_j = relativeStep * max(1, |x_j|)
  double tolerance = 1e-5;     ///< largest `error` accepted
  int worstCount = 10;         ///< disagreements reported
};

struct DerivativeCheckReport {
  int numVariables = 0, numConstraints = 0;
  int jacobianEntries = 0;         ///< nonzeros in the program's structure
  int entriesAboveTolerance = 0;   ///< gradient and Jacobian entries (inside or outside the structure)
  double worstGradientError = 0, worstJacobianError = 0;
  std::vector<DerivativeDisagreement> worst;  ///< largest errors first, at most worstCount
  bool passed = true;                         ///< no entry above tolerance
};

/// Compares the program's objective gradient and its Jacobian (values on its declared structure,
/// zero elsewhere) at x with central differences of the whole program, one variable at a time
/// (2 n evaluations of objective and constraints): a wrong term derivative, a wrong chain rule
/// or a structure missing an entry all show as disagreements. Central differences have error
/// about h^2 |f'''| / 6 + eps |f| / h; with h = 1e-6 that is ~1e-10 relative on smooth terms,
/// far below the default tolerance. Throws Error when x has the wrong size.
DerivativeCheckReport checkDerivatives(NonlinearProgram& program, const Eigen::VectorXd& x,
                                       const DerivativeCheckOptions& options = {});
/// The report as text: a summary line, then one line per worst entry.
std::string formatDerivativeCheck(const DerivativeCheckReport& report, double tolerance);

}  // namespace spacetime
