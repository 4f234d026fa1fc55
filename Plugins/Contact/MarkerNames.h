#pragma once
/// @file Resolving marker names given in a setup against the model.
#include <string>
#include <vector>

#include "Core/Component/Property.h"
#include "Core/Model/Model.h"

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

}  // namespace spacetime
