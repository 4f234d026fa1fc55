#pragma once
/// @file A value property set from, and read as, its XML text, whatever its type: what a study's
/// sweep and the Python bindings do with a value given as text.
#include <optional>
#include <string>

#include "Core/Component/Property.h"

namespace spacetime {

/// Sets a value property (a number, a flag, a text, a list of them, a path) from its XML text; a
/// relative path then resolves against `folder`. Returns "" when set, else what was expected
/// (the property is then unchanged). A property holding components is not a value: the answer
/// says so.
std::string setPropertyFromText(PropertyBase& property, const std::string& text, const std::string& folder);

/// A value property's XML text (a path's as written); nullopt for a property holding components.
std::optional<std::string> propertyValueText(const PropertyBase& property);

}  // namespace spacetime
