#pragma once
/// @file The curvature of inverse dynamics at one point, weighted by the Lagrangian's weight on
/// tau there: what the exact Hessian adds to the Gauss-Newton one.
#include <vector>

#include <Eigen/Dense>

#include "Core/Model/Model.h"
#include "Core/Problem/EvaluationPoints.h"
#include "Core/Problem/PointEvaluation.h"
#include "Core/Problem/PointState.h"

namespace spacetime {

/// What the Hessian computes per point, kept between calls: its matrices are allocated once,
/// not on every call (Eigen's temporaries inside expressions still are).
struct PointHessian {
  Eigen::MatrixXd G;     // d(q, q', q'', tau) / d x[cols]: 4n x cols
  Eigen::MatrixXd Lin;   // the Lagrangian's Hessian over (q, q', q'', tau)
  Eigen::MatrixXd Hx;    // the point's Hessian over x[cols]
  Eigen::MatrixXd LinG;  // Lin G
  Eigen::VectorXd mu;    // the Lagrangian's weight on inverse dynamics (exact Hessian)
  Eigen::MatrixXd dynamicsWeight;  // a row block's weight on it (ChainRule.h's dynamicsWeight)
  // A term's own block and gradient, the dynamics' curvature and its force cross term.
  Eigen::MatrixXd term, curvature, cross, crossHalf;
  PointJacobian gradient;
  // dynamicsCurvature's moved q, its gradients ([0] at the moved q, [1] at the point), its q'-q'
  // block and the q-q block before symmetrizing.
  Eigen::VectorXd wq, gq[2], gqd[2], gqdd[2];
  std::vector<Eigen::Vector3d> gF[2];
  Eigen::MatrixXd velocityCurvature, Hqq;
};

/// The curvature of mu^T tau at point p (mu = w.mu): w.curvature = d^2 / dz^2 over
/// z = (q, q', q'') (3n x 3n) and, with marker forces, w.cross = d^2 / dq d x[cols] through them
/// (n x cols; empty without). Forward differences in q of Model::inverseDynamicsGradient
/// (analytic, reverse mode) and Model::inverseDynamicsVelocityCurvature for the q'-q' block:
/// O(n^2) per point. Exact in q'' and F, where tau is linear.
void dynamicsCurvature(const Model& model, const EvaluationPoint& p, const PointValues& v, PointHessian& w,
                       ModelData& data);

}  // namespace spacetime
