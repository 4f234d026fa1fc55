#pragma once
/// @file The names of a solution's columns, written by the problem and read back by the
/// verifier and by warm starts: one definition for both.
#include <string>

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

}  // namespace spacetime
