#include "Core/Problem/CoordinateNames.h"

#include <set>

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

}  // namespace spacetime
