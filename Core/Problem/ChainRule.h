#pragma once
/// @file One place that carries a term's local derivatives at a point (w.r.t. q, q', q'', tau)
/// to the point's variables, through inverse dynamics and the parameterization's maps.
#include <Eigen/Dense>

#include "Core/Problem/EvaluationPoints.h"
#include "Core/Problem/PointEvaluation.h"
#include "Core/Problem/PointState.h"

namespace spacetime {

/// The columns of a term's rows at a point (rows x cols), and their derivative in tf.
struct Chained {
  Eigen::MatrixXd columns;
  Eigen::VectorXd finalTime;
  Eigen::MatrixXd eq, eqd, eqdd;  // scratch: the rows' derivatives in (q, q', q'') through tau
  Eigen::MatrixXd dynamicsWeight;  // scratch: the rows' derivatives in inverse dynamics, where they differ from tau's
};

/// The rows' derivatives in the point's inverse dynamics: J.tau's, except where tau is a force
/// variable (EvaluationPoint::forceVariables), plus J.inverseDynamics. A reference to J.tau where
/// that is all (no force variables at the point), else to `scratch`.
const Eigen::MatrixXd& dynamicsWeight(const EvaluationPoint& p, const PointJacobian& J, Eigen::MatrixXd& scratch);

/// A term's local derivatives at a point and their chain to the columns, kept between calls.
struct PointGradient {
  PointJacobian gradient;
  Chained chained;
  double integrand = 0;
};

/// Into `out` (whose storage is reused: no allocation once the sizes are known):
/// J's rows by x[cols] = (J_q + J_tau dtau/dq) P + (J_q' + J_tau dtau/dq') V / D + (J_q'' + J_tau M) A / D^2
/// (+ J_tau dtau/dx through the marker forces), and with a free final time their tf derivative;
/// where tau holds force variables, J_tau's columns for them go to the variables' columns, and
/// the weight on inverse dynamics is dynamicsWeight()'s.
void chainRule(const EvaluationPoint& p, const PointValues& v, const PointJacobian& J, double D, int numCoordinates,
               bool freeFinalTime, Chained& out);
/// d(q, q', q'', tau) / d x[cols] at a point: 4n x cols, into G (a force variable's tau row a unit).
void inputsByColumns(const EvaluationPoint& p, const PointValues& v, double D, int numCoordinates, Eigen::MatrixXd& G);

}  // namespace spacetime
