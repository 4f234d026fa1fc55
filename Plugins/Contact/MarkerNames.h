#pragma once
/// @file Resolving marker names given in a setup against the model, the marker-height rows that
/// NonPenetration and MarkerHeightBound share, and the weighted second derivatives of marker
/// positions that the contact rows (ContactPhase, ContactTouchdown) share.
#include <algorithm>
#include <string>
#include <utility>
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

/// One row per marker: its height above the ground at the point, p . up (Model::up()).
inline void markerHeights(const PointState& point, const std::vector<int>& markers, Eigen::Ref<Eigen::VectorXd> values) {
  const Eigen::Vector3d up = point.model.up();
  for (size_t m = 0; m < markers.size(); ++m)
    values[static_cast<int>(m)] = point.model.markerPosition(point.data, point.q, markers[m]).dot(up);
}

/// Their Jacobian: up^T times the markers' Jacobians, in the q block.
inline void markerHeightJacobian(const PointState& point, const std::vector<int>& markers, PointJacobian& J) {
  J.resize(static_cast<int>(markers.size()), static_cast<int>(point.q.size()));
  const Eigen::Vector3d up = point.model.up();
  Eigen::MatrixXd markerJ;
  for (size_t m = 0; m < markers.size(); ++m) {
    point.model.markerJacobian(point.data, point.q, markers[m], markerJ);
    J.q.row(static_cast<int>(m)) = up.transpose() * markerJ;
  }
}

/// Per marker, a ground-frame weight: the multipliers of its rows summed per axis, markers in
/// the order their first row came.
using MarkerWeights = std::vector<std::pair<int, Eigen::Vector3d>>;

/// Adds `value` to the weight of `marker` along `direction` (a unit vector in ground).
inline void addMarkerWeight(MarkerWeights& weights, int marker, const Eigen::Vector3d& direction, double value) {
  for (auto& [m, w] : weights)
    if (m == marker) {
      w += direction * value;
      return;
    }
  weights.emplace_back(marker, direction * value);
}

/// P = sum_m w_m . d^2 p_m / dq^2 at q, n x n, in closed form (Model::markerPositionHessian).
inline void weightedPositionHessian(const PointState& point, const Eigen::VectorXd& q, const MarkerWeights& weights,
                                    Eigen::MatrixXd& P) {
  const int n = static_cast<int>(q.size());
  P.setZero(n, n);
  Eigen::MatrixXd markerP;
  for (const auto& [marker, w] : weights) {
    if (w.isZero(0)) continue;
    point.model.markerPositionHessian(point.data, q, marker, w, markerP);
    P += markerP;
  }
}

/// The coordinates that turn the weighted markers, ascending: the union of their
/// Model::markerTurningCoordinates. P (above) and the markers' velocities' and accelerations'
/// derivatives depend on these alone.
inline std::vector<int> turningCoordinates(const PointState& point, const MarkerWeights& weights) {
  std::vector<int> used;
  for (const auto& [marker, w] : weights) {
    const std::vector<int>& c = point.model.markerTurningCoordinates(marker);
    used.insert(used.end(), c.begin(), c.end());
  }
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  return used;
}

/// d(P q')/dq, n x n (column i: d(P q')/dq_i), by central differences of P in the `turning`
/// coordinates; the other columns are exactly zero.
inline Eigen::MatrixXd positionHessianSpeedDerivative(const PointState& point, const MarkerWeights& weights,
                                                      const std::vector<int>& turning) {
  const int n = static_cast<int>(point.q.size());
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n), plus, minus;
  Eigen::VectorXd q = point.q;
  for (int i : turning) {
    const double h = 6e-6 * std::max(1.0, std::abs(point.q[i]));
    q[i] = point.q[i] + h;
    weightedPositionHessian(point, q, weights, plus);
    q[i] = point.q[i] - h;
    weightedPositionHessian(point, q, weights, minus);
    q[i] = point.q[i];
    D.col(i) = (plus - minus) * point.qd / (2 * h);
  }
  return D;
}

/// The height rows' Hessian weighted by the multipliers (one per marker), in the point's stacked
/// inputs (q, q', q'', tau): only the q-q block, sum_m multipliers_m d^2 (up . p_m) / dq^2.
inline void markerHeightHessian(const PointState& point, const std::vector<int>& markers,
                                const Eigen::VectorXd& multipliers, Eigen::MatrixXd& H) {
  const int n = static_cast<int>(point.q.size());
  MarkerWeights weights;
  const Eigen::Vector3d up = point.model.up();
  for (size_t m = 0; m < markers.size(); ++m) addMarkerWeight(weights, markers[m], up, multipliers[static_cast<int>(m)]);
  Eigen::MatrixXd P;
  weightedPositionHessian(point, point.q, weights, P);
  H.setZero(4 * n, 4 * n);
  H.topLeftCorner(n, n) = P;
}

}  // namespace spacetime
