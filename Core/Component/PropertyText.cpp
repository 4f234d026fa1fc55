#include "Core/Component/PropertyText.h"

#include <vector>

namespace spacetime {

namespace {

template <class T>
bool setTypedText(PropertyBase& p, const std::string& text, std::string& problem) {
  auto* typed = dynamic_cast<Property<T>*>(&p);
  if (!typed) return false;
  problem = typed->setFromText(text);
  return true;
}

template <class T>
bool typedText(const PropertyBase& p, std::optional<std::string>& out) {
  const auto* typed = dynamic_cast<const Property<T>*>(&p);
  if (!typed) return false;
  out = typed->text();
  return true;
}

}  // namespace

std::string setPropertyFromText(PropertyBase& p, const std::string& text, const std::string& folder) {
  std::string problem;
  if (setTypedText<double>(p, text, problem) || setTypedText<int>(p, text, problem) ||
      setTypedText<bool>(p, text, problem) || setTypedText<std::string>(p, text, problem) ||
      setTypedText<std::vector<double>>(p, text, problem) || setTypedText<std::vector<int>>(p, text, problem) ||
      setTypedText<std::vector<bool>>(p, text, problem) || setTypedText<std::vector<std::string>>(p, text, problem))
    return problem;
  if (auto* path = dynamic_cast<PathProperty*>(&p)) {
    path->set(text, folder);
    return "";
  }
  return "a value, but '" + p.name() + "' holds components (" + p.typeDescription() + ")";
}

std::optional<std::string> propertyValueText(const PropertyBase& p) {
  std::optional<std::string> out;
  if (typedText<double>(p, out) || typedText<int>(p, out) || typedText<bool>(p, out) ||
      typedText<std::string>(p, out) || typedText<std::vector<double>>(p, out) || typedText<std::vector<int>>(p, out) ||
      typedText<std::vector<bool>>(p, out) || typedText<std::vector<std::string>>(p, out))
    return out;
  if (const auto* path = dynamic_cast<const PathProperty*>(&p)) return path->text();
  return std::nullopt;
}

}  // namespace spacetime
