#include "Core/Component/Component.h"

#include <cctype>

namespace spacetime {

Component::Component() = default;
Component::~Component() = default;

const std::string& Component::name() const {
  if (name_.empty()) {
    name_ = typeName();
    if (!name_.empty()) name_[0] = static_cast<char>(std::tolower(name_[0]));
  }
  return name_;
}

void Component::setName(std::string name) { name_ = std::move(name); }

PropertyBase* Component::findProperty(const std::string& name) const {
  for (PropertyBase* p : properties_)
    if (p->name() == name) return p;
  return nullptr;
}

InputError Component::error(const std::string& message) const {
  return InputError(source_.file, source_.line,
                    source_.elementPath.empty() ? typeName() + "[name=" + name() + "]" : source_.elementPath,
                    message);
}

void Component::addProperty(PropertyBase* property) { properties_.push_back(property); }

}  // namespace spacetime
