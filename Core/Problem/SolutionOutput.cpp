#include "Core/Problem/SolutionOutput.h"

#include <algorithm>
#include <utility>

#include "Core/Trajectory/SolutionColumns.h"

namespace spacetime {

std::vector<AppliedMarkerForce> markerForcesAt(const Transcription& t, const Eigen::VectorXd& x, double time,
                                               Side side) {
  std::vector<AppliedMarkerForce> out;
  std::vector<MarkerForceMap> maps;
  for (size_t ci = 0; ci < t.constraints.size(); ++ci) {
    const ForceVariables* own = t.layout.ownVariables(ci);
    if (!own) continue;
    const int m = own->numOwnVariables();
    maps.clear();
    own->markerForces(time, side, maps);
    for (const MarkerForceMap& f : maps)
      out.push_back({static_cast<int>(ci), f.marker, f.map * x.segment(t.layout.ownFirst(ci), m)});
  }
  return out;
}

void motionAtNormalized(const Transcription& t, const Eigen::VectorXd& x, double s, Side side, ModelData& data,
                        MotionInstant& out) {
  const double D = t.duration(x);
  out.time = t.times.pointTime(s, D);
  const Eigen::VectorXd xt = x.head(t.layout.numTrajectoryVariables());
  const KinematicMaps maps = t.parameterization.mapsAt(s, side);
  out.q = maps.position * xt;
  out.qd = maps.velocity * xt / D;
  out.qdd = maps.acceleration * xt / (D * D);
  out.forces = markerForcesAt(t, x, out.time, side);
  out.markerForces.clear();
  for (const AppliedMarkerForce& f : out.forces) out.markerForces.push_back(MarkerForce{f.marker, f.force});
  t.model.inverseDynamics(data, out.q, out.qd, out.qdd, out.markerForces, out.tau);
}

namespace {

/// Every (constraint, marker) that applies a force at some output time, in the order first met.
std::vector<std::pair<int, int>> forcedMarkers(const Transcription& t, const Eigen::VectorXd& x,
                                               const std::vector<double>& times) {
  std::vector<std::pair<int, int>> out;
  const double D = t.duration(x);
  for (double s : times)
    for (const AppliedMarkerForce& f : markerForcesAt(t, x, t.times.pointTime(s, D), Side::After))
      if (std::find(out.begin(), out.end(), std::make_pair(f.constraint, f.marker)) == out.end())
        out.emplace_back(f.constraint, f.marker);
  return out;
}

std::vector<std::string> solutionLabels(const Transcription& t, const std::vector<std::pair<int, int>>& forced) {
  const auto& coordinates = t.model.coordinates();
  std::vector<std::string> labels;
  for (const auto& c : coordinates) labels.push_back(c.path + "/value");
  for (const auto& c : coordinates) labels.push_back(c.path + "/speed");
  for (const auto& c : coordinates) labels.push_back(c.path + "/accel");
  for (const auto& c : coordinates) labels.push_back(c.path + "/generalized_force");
  for (const auto& c : coordinates)
    if (c.actuated) labels.push_back("/forceset/" + c.actuator);
  for (const auto& [ci, marker] : forced)
    for (int axis = 0; axis < 3; ++axis)
      labels.push_back(markerForceColumn(t.layout.ownVariables(ci)->forceColumnGroup(), t.model.markers()[marker].name, axis));
  return labels;
}

/// The solution table's row of the motion at one instant, in solutionLabels() order.
Eigen::VectorXd solutionRow(const Transcription& t, const std::vector<std::pair<int, int>>& forced, int numLabels,
                            const MotionInstant& m) {
  const auto& coordinates = t.model.coordinates();
  const int n = t.n;
  Eigen::VectorXd row = Eigen::VectorXd::Zero(numLabels);
  int j = 0;
  for (int i = 0; i < n; ++i) row[j++] = m.q[i];
  for (int i = 0; i < n; ++i) row[j++] = m.qd[i];
  for (int i = 0; i < n; ++i) row[j++] = m.qdd[i];
  for (int i = 0; i < n; ++i) row[j++] = m.tau[i];
  for (int i = 0; i < n; ++i)
    if (coordinates[i].actuated) row[j++] = m.tau[i] / coordinates[i].optimalForce;
  for (const AppliedMarkerForce& f : m.forces) {
    const auto at = std::find(forced.begin(), forced.end(), std::make_pair(f.constraint, f.marker));
    row.segment(j + 3 * static_cast<int>(at - forced.begin()), 3) += f.force;
  }
  return row;
}

}  // namespace

Trajectory solutionTrajectory(const Transcription& t, const Eigen::VectorXd& x, ModelData& data) {
  return solutionTrajectory(t, x, data, t.parameterization.outputTimes());
}

Trajectory solutionTrajectory(const Transcription& t, const Eigen::VectorXd& x, ModelData& data,
                              std::vector<double> times) {
  times.erase(std::unique(times.begin(), times.end()), times.end());  // a phase boundary's two points
  const std::vector<std::pair<int, int>> forced = forcedMarkers(t, x, times);
  const std::vector<std::string> labels = solutionLabels(t, forced);
  Trajectory out(labels);
  out.name = "solution";
  MotionInstant m;
  const std::vector<double>& boundaries = t.parameterization.phaseBoundaries();
  for (double s : times) {
    if (std::find(boundaries.begin(), boundaries.end(), s) != boundaries.end()) {
      // A file's times must increase: the limit from before a phase boundary is written a
      // nanosecond per second of the motion earlier, so a replay of the file sees the jump.
      motionAtNormalized(t, x, s, Side::Before, data, m);
      out.appendRow(m.time - 1e-9 * t.duration(x), solutionRow(t, forced, static_cast<int>(labels.size()), m));
    }
    motionAtNormalized(t, x, s, Side::After, data, m);
    out.appendRow(m.time, solutionRow(t, forced, static_cast<int>(labels.size()), m));
  }
  return out;
}

}  // namespace spacetime
