#pragma once
/// @file Resolving marker names given in a setup against the model, and the marker-height rows
/// that NonPenetration and MarkerHeightBound share.
#include <string>
#include <vector>

#include "Core/Component/Property.h"
#include "Core/Model/Model.h"
#include "Core/Problem/PointState.h"

namespace spacetime {

/// Indices of the named markers. Throws the property's InputError (with "did you mean") for a
/// name the model does not have, or when the list is empty.
inline std::vector<int> resolveMarkers(const Model& model, const Property<std::vector<std::string>>& names) {
  std::vector<int> out;
  for (const std::string& name : names.get()) {
    try {
      out.push_back(model.markerIndex(name));
    } catch (const Error& e) {
      throw names.error(e.what());
    }
  }
  if (out.empty()) throw names.error("expected at least one marker name");
  return out;
}

/// One row per marker: its ground height y at the point.
inline void markerHeights(const PointState& point, const std::vector<int>& markers, Eigen::Ref<Eigen::VectorXd> values) {
  for (size_t m = 0; m < markers.size(); ++m)
    values[static_cast<int>(m)] = point.model.markerPosition(point.data, point.q, markers[m]).y();
}

/// Their Jacobian: the markers' Jacobians' y rows, in the q block.
inline void markerHeightJacobian(const PointState& point, const std::vector<int>& markers, PointJacobian& J) {
  J.resize(static_cast<int>(markers.size()), static_cast<int>(point.q.size()));
  Eigen::MatrixXd markerJ;
  for (size_t m = 0; m < markers.size(); ++m) {
    point.model.markerJacobian(point.data, point.q, markers[m], markerJ);
    J.q.row(static_cast<int>(m)) = markerJ.row(1);
  }
}

/// Their Hessian weighted by the multipliers (one per marker), in the point's stacked inputs
/// (q, q', q'', tau): only the q-q block, sum_m multipliers_m d^2 y_m / dq^2, in closed form.
inline void markerHeightHessian(const PointState& point, const std::vector<int>& markers,
                                const Eigen::VectorXd& multipliers, Eigen::MatrixXd& H) {
  const int n = static_cast<int>(point.q.size());
  H.setZero(4 * n, 4 * n);
  Eigen::MatrixXd markerH;
  for (size_t m = 0; m < markers.size(); ++m) {
    const double lambda = multipliers[static_cast<int>(m)];
    if (lambda == 0) continue;
    point.model.markerPositionHessian(point.data, point.q, markers[m], Eigen::Vector3d(0, lambda, 0), markerH);
    H.topLeftCorner(n, n) += markerH;
  }
}

}  // namespace spacetime
