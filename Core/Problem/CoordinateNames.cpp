#include "Core/Problem/CoordinateNames.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "Core/Common/Text.h"
#include "Core/Model/Model.h"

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

void checkWithinRanges(const Model& model, const std::vector<int>& indices, const Property<std::vector<double>>& values,
                       const std::string& what) {
  for (size_t k = 0; k < values.get().size() && k < indices.size(); ++k) {
    const CoordinateInfo& c = model.coordinates()[indices[k]];
    const double v = values.get()[k];
    if (!std::isfinite(v)) continue;  // an infinite bound bounds nothing
    // A little slack: a value written to the digits shown (pi as 3.14159265) is the range's end.
    const double slack = 1e-9 * std::max(1.0, std::abs(v));
    if (!(v < c.rangeMin - slack || v > c.rangeMax + slack)) continue;
    const char* unit = c.rotational ? " rad" : " m";
    std::string message = what + " " + formatDouble(v) + " of coordinate '" + c.name + "' is outside its range [" +
                          formatDouble(c.rangeMin) + ", " + formatDouble(c.rangeMax) + "]" + unit + " in the model";
    const double radians = v * M_PI / 180;
    if (c.rotational && radians >= c.rangeMin && radians <= c.rangeMax) {
      message += "; did you mean radians? " + formatDouble(v) + " degrees is " + formatShort(radians) + " rad";
    }
    throw values.error(message);
  }
}

}  // namespace spacetime
