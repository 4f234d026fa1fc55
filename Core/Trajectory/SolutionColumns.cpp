#include "Core/Trajectory/SolutionColumns.h"

#include <algorithm>

#include "Core/Common/Error.h"

namespace spacetime {

namespace {

const char* const kForcePrefix = "force_";
const char* const kAxes = "xyz";

}  // namespace

std::string markerForceColumn(const std::string& group, const std::string& marker, int axis) {
  return group + "/" + marker + "/" + kForcePrefix + std::string(1, kAxes[axis]);
}

bool parseMarkerForceColumn(const std::string& label, MarkerForceColumn& out) {
  const std::string prefix = kForcePrefix;
  const auto last = label.rfind('/');
  const std::string component = last == std::string::npos ? label : label.substr(last + 1);
  if (component.rfind(prefix, 0) != 0) return false;
  const auto markerStart = last == std::string::npos || last == 0 ? std::string::npos : label.rfind('/', last - 1);
  const std::string axis = component.substr(prefix.size());
  const auto which = std::string(kAxes).find(axis);
  if (markerStart == std::string::npos || markerStart == 0 || markerStart + 1 == last || axis.size() != 1 ||
      which == std::string::npos)
    throw Error("column '" + label + "': expected <group>/<marker>/force_x, force_y or force_z");
  out.group = label.substr(0, markerStart);
  out.marker = label.substr(markerStart + 1, last - markerStart - 1);
  out.axis = static_cast<int>(which);
  return true;
}

double rowTimeOnSide(const Trajectory& table, double t, Side side) { return rowTimeOnSide(table.times(), t, side); }

double rowTimeOnSide(const std::vector<double>& times, double t, Side side) {
  if (side != Side::Before || times.size() < 2) return t;
  const auto at = std::lower_bound(times.begin(), times.end(), t);
  if (at == times.begin()) return t;
  const double before = *std::prev(at), span = times.back() - times.front();
  return t - before < 1e-8 * span ? before : t;
}

}  // namespace spacetime
