#include "Tests/Support/HessianChecks.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace spacetime::test {

Eigen::VectorXd randomPoint(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = u(rng);
  return x;
}

Eigen::MatrixXd denseLagrangianHessian(NonlinearProgram& p, const Eigen::VectorXd& x, double sigma,
                                       const Eigen::VectorXd& lambda) {
  std::vector<int> rows, cols;
  p.hessianStructure(rows, cols);
  Eigen::VectorXd values;
  p.hessianValues(x, sigma, lambda, values);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(p.numVariables(), p.numVariables());
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_GE(rows[k], cols[k]) << "Hessian entry " << k << " is above the diagonal";
    H(rows[k], cols[k]) += values[k];
    if (rows[k] != cols[k]) H(cols[k], rows[k]) += values[k];
  }
  return H;
}

Eigen::MatrixXd lagrangianHessianByDifferences(NonlinearProgram& p, Eigen::VectorXd x, double sigma,
                                               const Eigen::VectorXd& lambda, double h) {
  std::vector<int> jr, jc;
  p.jacobianStructure(jr, jc);
  auto gradient = [&](const Eigen::VectorXd& at) {
    Eigen::VectorXd g, jv;
    p.objectiveGradient(at, g);
    g *= sigma;
    p.jacobianValues(at, jv);
    for (size_t k = 0; k < jr.size(); ++k) g[jc[k]] += lambda[jr[k]] * jv[k];
    return g;
  };
  const int n = p.numVariables();
  Eigen::MatrixXd H(n, n);
  for (int j = 0; j < n; ++j) {
    const double xj = x[j];
    x[j] = xj + h;
    const Eigen::VectorXd plus = gradient(x);
    x[j] = xj - h;
    const Eigen::VectorXd minus = gradient(x);
    x[j] = xj;
    H.col(j) = (plus - minus) / (2 * h);
  }
  return H;
}

}  // namespace spacetime::test
