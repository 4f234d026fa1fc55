#pragma once
/// @file Checks shared by the parameterization tests: maps against known functions, quadrature
/// exactness, fit errors.
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "Core/Problem/TrajectoryParameterization.h"

namespace spacetime::test {

/// q(s), dq/ds, d2q/ds2 of a test function of two coordinates.
struct TestFunction {
  std::function<Eigen::VectorXd(double)> q, v, a;
};

/// Two polynomials of the given degree (different coefficients per coordinate).
TestFunction polynomial(int degree);
/// A smooth non-polynomial pair: sin(3 s + 0.2), exp(s).
TestFunction smooth();

/// Largest errors of the maps applied to x against the function, at each evaluation point
/// (evaluationMaps) and on a dense grid including the ends (mapsAt). Index 0: q, 1: q', 2: q''.
struct MapErrors {
  double evaluation[3] = {0, 0, 0};
  double anywhere[3] = {0, 0, 0};
  double worst() const;
};
MapErrors mapErrors(const TrajectoryParameterization& p, const Eigen::VectorXd& x, const TestFunction& f);

/// |sum_k w_k s_k^d - 1 / (d + 1)|.
double quadratureError(const TrajectoryParameterization& p, int degree);

/// Largest |A x| of the parameterization's linear constraints (0 if it has none).
double linearViolation(const TrajectoryParameterization& p, const Eigen::VectorXd& x);

/// log2(e_coarse / e_fine) for a halved mesh.
double observedOrder(double coarse, double fine);

}  // namespace spacetime::test
