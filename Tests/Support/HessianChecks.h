#pragma once
// Checks of a NonlinearProgram's Hessian of the Lagrangian, sigma f(x) + lambda^T c(x), against
// its own first derivatives.
#include <Eigen/Dense>

#include "Core/Problem/NonlinearProgram.h"

namespace spacetime::test {

/// n entries drawn uniformly from [-1, 1] with the given seed: a point far from any guess, where
/// derivatives are compared.
Eigen::VectorXd randomPoint(int n, unsigned seed);

/// The program's Hessian at (x, sigma, lambda) as a dense symmetric matrix, from the entries of
/// hessianStructure() and hessianValues(). Adds a test failure for an entry above the diagonal
/// (the structure must be the lower triangle).
Eigen::MatrixXd denseLagrangianHessian(NonlinearProgram& p, const Eigen::VectorXd& x, double sigma,
                                       const Eigen::VectorXd& lambda);

/// The same Hessian by central differences (step h) of the Lagrangian's gradient, built from the
/// program's objectiveGradient() and jacobianValues(): column j differences x_j.
Eigen::MatrixXd lagrangianHessianByDifferences(NonlinearProgram& p, Eigen::VectorXd x, double sigma,
                                               const Eigen::VectorXd& lambda, double h);

}  // namespace spacetime::test
