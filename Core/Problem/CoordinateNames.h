#pragma once
/// @file Resolving coordinate names given in a setup against the model.
#include <string>
#include <vector>

#include "Core/Component/Property.h"

namespace spacetime {

class Model;

/// Indices of the named coordinates (by name or path). Throws the property's InputError, with a
/// "did you mean", for a name the model does not have, or for a name given twice.
std::vector<int> resolveCoordinates(const Model& model, const Property<std::vector<std::string>>& names);
/// All actuated coordinates when `names` is empty, else resolveCoordinates().
std::vector<int> resolveCoordinatesOrActuated(const Model& model, const Property<std::vector<std::string>>& names);

}  // namespace spacetime
