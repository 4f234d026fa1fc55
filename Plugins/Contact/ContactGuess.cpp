#include "Plugins/Contact/ContactGuess.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "Core/Model/Model.h"
#include "Core/Trajectory/SolutionColumns.h"
#include "Core/Trajectory/Trajectory.h"

namespace spacetime {

namespace {

/// Flight intervals (between contact phases) and the vertical floating coordinate.
struct Flight {
  std::vector<std::pair<double, double>> gaps;
  int vertical = -1;
  double start = 0, end = 1;
  /// Time as seen by a body that moves only in flight: total flight before t, scaled to the span.
  double progress(double t) const {
    double before = 0, total = 0;
    for (const auto& [a, b] : gaps) {
      total += b - a;
      before += std::clamp(t, a, b) - a;
    }
    return start + (end - start) * before / total;
  }
};

/// The unactuated coordinate that moves `marker` straight up at unit rate at the default pose.
int verticalCoordinate(const Model& model, int marker) {
  const int n = model.numCoordinates();
  const Eigen::Vector3d up = model.up();
  auto data = model.createData();
  Eigen::MatrixXd J;
  Eigen::VectorXd q0(n);
  for (int i = 0; i < n; ++i) q0[i] = model.coordinates()[i].defaultValue;
  model.markerJacobian(*data, q0, marker, J);
  int vertical = -1;
  for (int i = 0; i < n; ++i)
    if (!model.coordinates()[i].actuated && (J.col(i) - up).norm() < 1e-9) vertical = i;
  return vertical;
}

Flight findFlight(const GuessContext& context) {
  Flight flight;
  flight.start = context.initialTime;
  flight.end = context.finalTime;
  // Contact at the evaluation points, in time order.
  std::vector<std::pair<double, bool>> contact;
  int marker = -1;
  std::vector<MarkerForceMap> maps;
  for (double t : context.evaluationTimes) {
    bool any = false;
    for (const Constraint* c : context.constraints) {
      const ForceVariables* own = c->forceVariables();
      if (!own || own->numOwnVariables() == 0) continue;
      maps.clear();
      own->markerForces(t, Side::Either, maps);  // in contact at the boundary too: the arc starts there
      if (!maps.empty()) {
        any = true;
        marker = maps.front().marker;
      }
    }
    contact.emplace_back(t, any);
  }
  if (marker < 0) return flight;
  std::sort(contact.begin(), contact.end());
  // Flight: a run of points without contact that has contact on both sides.
  for (size_t k = 1; k < contact.size(); ++k) {
    if (!(contact[k - 1].second && !contact[k].second)) continue;
    size_t j = k;
    while (j < contact.size() && !contact[j].second) ++j;
    if (j < contact.size()) flight.gaps.emplace_back(contact[k - 1].first, contact[j].first);
  }
  if (flight.gaps.empty()) return flight;
  flight.vertical = verticalCoordinate(context.model, marker);
  return flight;
}

}  // namespace

void shapeGuessForFlight(const GuessContext& context, GuessMotion& motion) {
  const Flight flight = findFlight(context);
  if (flight.gaps.empty()) return;
  // Unactuated coordinates move only in flight, and stand still while their markers are held on
  // the ground.
  const Model& model = context.model;
  const double t0 = context.initialTime;
  const double D = context.finalTime - context.initialTime;
  motion = [placed = std::move(motion), flight, t0, D, &model](double s) {
    const double t = t0 + s * D;
    Eigen::VectorXd out = placed(s);
    const Eigen::VectorXd floating = placed((flight.progress(t) - t0) / D);
    for (int i = 0; i < model.numCoordinates(); ++i)
      if (!model.coordinates()[i].actuated) out[i] = floating[i];
    // The vertical one rises as high as a free-fall arc of the flight would, on a bump that leaves
    // and lands at rest, as a marker held on the ground requires: the arc itself takes off at a
    // speed the stance side does not have, an impulse no contact force balances.
    if (flight.vertical >= 0)
      for (const auto& [a, b] : flight.gaps)
        if (t > a && t < b)
          out[flight.vertical] += model.gravity().norm() * (b - a) * (b - a) / 16 *
                                  (1 - std::cos(2 * M_PI * (t - a) / (b - a)));
    return out;
  };
}

void fitMarkerForcesToTrajectory(const ForceVariables& forces, const GuessContext& context,
                                 const Trajectory& trajectory, Eigen::VectorXd& y) {
  const int m = static_cast<int>(y.size());
  Eigen::MatrixXd normal = 1e-6 * Eigen::MatrixXd::Identity(m, m);
  Eigen::VectorXd rhs = 1e-6 * y;
  bool any = false;
  std::vector<MarkerForceMap> maps;
  for (size_t k = 0; k < context.evaluationTimes.size(); ++k) {
    const double t = context.evaluationTimes[k];
    maps.clear();
    forces.markerForces(t, context.evaluationSides[k], maps);
    for (const MarkerForceMap& f : maps) {
      Eigen::Vector3d F;
      bool found = true;
      for (int axis = 0; axis < 3 && found; ++axis) {
        const std::string label =
            markerForceColumn(forces.forceColumnGroup(), context.model.markers()[f.marker].name, axis);
        found = trajectory.hasColumn(label);
        if (found)
          F[axis] = trajectory.interpolate(trajectory.columnIndex(label),
                                           rowTimeOnSide(trajectory, t, context.evaluationSides[k]));
      }
      if (!found) continue;
      any = true;
      normal += f.map.transpose() * f.map;
      rhs += f.map.transpose() * F;
    }
  }
  if (any) y = normal.ldlt().solve(rhs);
}

}  // namespace spacetime
