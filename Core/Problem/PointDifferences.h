#pragma once
/// @file Central differences of a function of one point's inputs (q, qd, qdd, tau).
///
/// The fallback derivative for terms that do not give their own: it perturbs only one point's
/// 4n inputs, never the whole decision vector (the seed's mistake).
#include <functional>

#include "Core/Problem/PointState.h"

namespace spacetime {

/// Fills J (rows x n per block) with central differences of f over the inputs that `mask` marks
/// (nullptr: all). f writes `rows` values for a point.
void centralDifferences(const PointState& point, int rows,
                        const std::function<void(const PointState&, Eigen::Ref<Eigen::VectorXd>)>& f,
                        const PointSparsity* mask, PointJacobian& J);

/// Fills H (4n x 4n over the stacked inputs q, qd, qdd, tau) with central differences of a
/// gradient given as a 1-row PointJacobian, symmetrized.
/// Inputs no row depends on (per `mask`, when given) are not perturbed: their rows and columns
/// of H are zero.
void hessianByDifferences(const PointState& point,
                          const std::function<void(const PointState&, PointJacobian&)>& gradient,
                          Eigen::MatrixXd& H, const PointSparsity* mask = nullptr);

}  // namespace spacetime
