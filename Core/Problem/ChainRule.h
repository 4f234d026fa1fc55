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
};

/// A term's local derivatives at a point and their chain to the columns, kept between calls.
struct PointGradient {
  PointJacobian gradient;
  Chained chained;
  double integrand = 0;
};

/// Into `out` (whose storage is reused: no allocation once the sizes are known):
/// J's rows by x[cols] = (J_q + J_tau dtau/dq) P + (J_q' + J_tau dtau/dq') V / D + (J_q'' + J_tau M) A / D^2
/// (+ J_tau dtau/dx through the marker forces), and with a free final time their tf derivative.
void chainRule(const EvaluationPoint& p, const PointValues& v, const PointJacobian& J, double D, int numCoordinates,
               bool freeFinalTime, Chained& out);
/// d(q, q', q'', tau) / d x[cols] at a point: 4n x cols, into G.
void inputsByColumns(const EvaluationPoint& p, const PointValues& v, double D, int numCoordinates, Eigen::MatrixXd& G);

}  // namespace spacetime
