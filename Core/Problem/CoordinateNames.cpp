#include "Core/Problem/CoordinateNames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "Core/Common/Text.h"
#include "Core/Model/Model.h"
#include "Core/Trajectory/Trajectory.h"

namespace spacetime {

std::vector<int> resolveCoordinates(const Model& model, const Property<std::vector<std::string>>& names) {
  std::vector<int> out;
  std::set<int> seen;
  for (const std::string& name : names.get()) {
    int index = -1;
    try {
      index = model.coordinateIndex(name);
    } catch (const Error& e) {
      throw names.error(e.what());
    }
    if (!seen.insert(index).second) throw names.error("coordinate '" + name + "' named twice");
    out.push_back(index);
  }
  return out;
}

std::vector<int> resolveCoordinatesOrActuated(const Model& model, const Property<std::vector<std::string>>& names) {
  if (!names.get().empty()) return resolveCoordinates(model, names);
  std::vector<int> out;
  for (int i = 0; i < model.numCoordinates(); ++i)
    if (model.coordinates()[i].actuated) out.push_back(i);
  return out;
}

namespace {

/// A little slack: a value written to the digits shown (pi as 3.14159265) is the range's end.
constexpr double kWrittenValueSlack = 1e-9;
/// A solution keeps its bounds only to the solver's tolerance (1e-8 with Ipopt's defaults), so a
/// solution.sto given as a guess may leave a range by that much.
constexpr double kSolutionSlack = 1e-6;

/// Why `v` lies outside coordinate `c`'s range by more than `relativeSlack` ("" when it does
/// not), with the radians hint.
std::string outsideRange(const CoordinateInfo& c, double v, const std::string& what, double relativeSlack) {
  if (!std::isfinite(v)) return "";  // an infinite bound bounds nothing
  const double slack = relativeSlack * std::max(1.0, std::abs(v));
  if (!(v < c.rangeMin - slack || v > c.rangeMax + slack)) return "";
  const char* unit = c.rotational ? " rad" : " m";
  std::string message = what + " " + formatDouble(v) + " of coordinate '" + c.name + "' is outside its range [" +
                        formatDouble(c.rangeMin) + ", " + formatDouble(c.rangeMax) + "]" + unit + " in the model";
  const double radians = v * M_PI / 180;
  if (c.rotational && radians >= c.rangeMin && radians <= c.rangeMax)
    message += "; did you mean radians? " + formatDouble(v) + " degrees is " + formatShort(radians) + " rad";
  return message;
}

}  // namespace

void checkWithinRanges(const Model& model, const std::vector<int>& indices, const Property<std::vector<double>>& values,
                       const std::string& what) {
  for (size_t k = 0; k < values.get().size() && k < indices.size(); ++k)
    if (const std::string message = outsideRange(model.coordinates()[indices[k]], values.get()[k], what, kWrittenValueSlack);
        !message.empty())
      throw values.error(message);
}

void checkTrajectoryWithinRanges(const Model& model, const Trajectory& trajectory, const std::string& path) {
  for (const CoordinateInfo& c : model.coordinates()) {
    const std::string label = c.path + "/value";
    if (!c.clamped || !trajectory.hasColumn(label)) continue;
    const int column = trajectory.columnIndex(label);
    for (int row = 0; row < trajectory.numRows(); ++row)
      if (const std::string message = outsideRange(c, trajectory.value(row, column), "value", kSolutionSlack);
          !message.empty()) {
        const int line = row < static_cast<int>(trajectory.rowLines.size()) ? trajectory.rowLines[row] : 0;
        throw InputError(path, line, "", "at t = " + formatDouble(trajectory.times()[row]) + " s, " + message +
                                             " (a clamped coordinate: the solve keeps it within its range)");
      }
  }
}

}  // namespace spacetime
