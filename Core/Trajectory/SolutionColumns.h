#pragma once
/// @file The names of a solution's columns, written by the problem and read back by the
/// verifier and by warm starts: one definition for both.
#include <string>

#include "Core/Trajectory/Side.h"
#include "Core/Trajectory/Trajectory.h"

namespace spacetime {

/// The column of force component `axis` (0, 1, 2: x, y, z; ground frame, N) that a constraint
/// applies at a marker: `<group>/<marker>/force_<x|y|z>`, `group` being the constraint's
/// Constraint::forceColumnGroup().
std::string markerForceColumn(const std::string& group, const std::string& marker, int axis);

/// A marker force column taken apart.
struct MarkerForceColumn {
  std::string group;   ///< everything before the marker, e.g. the constraint's group
  std::string marker;  ///< the marker's name
  int axis = 0;        ///< 0, 1, 2: x, y, z
};

/// Whether `label` names a marker force: its last segment starts with "force_". When it does,
/// fills `out`. Throws Error when it does but is not `<group>/<marker>/force_{x,y,z}` with a
/// non-empty group and marker.
bool parseMarkerForceColumn(const std::string& label, MarkerForceColumn& out);

/// The time of the row that holds time t on `side` in a solution table: the limit from before a
/// phase boundary is written 1e-9 (tf - t0) before it (solutionTrajectory), so on Side::Before
/// a row less than 1e-8 (tf - t0) before t stands for t. Otherwise t itself.
double rowTimeOnSide(const Trajectory& table, double t, Side side);
/// The same over a table's row times.
double rowTimeOnSide(const std::vector<double>& times, double t, Side side);

}  // namespace spacetime
