#pragma once
/// @file Template bodies of the component properties (included by Property.h).
#include "Core/Component/XmlIO.h"

namespace spacetime {
namespace detail {
/// Reads the single child component of a <property> element (must be exactly one).
std::unique_ptr<Component> readSingleChild(const tinyxml2::XMLElement& element, XmlContext& context,
                                           const std::string& kind, const std::string& propertyName);
/// Reads each child component of a <property> element; checks names are unique.
std::vector<std::unique_ptr<Component>> readChildren(const tinyxml2::XMLElement& element,
                                                     XmlContext& context, const std::string& kind);
/// Writes <propertyName> with the given components as children.
void writeChildren(const std::string& propertyName, const std::vector<const Component*>& children,
                   tinyxml2::XMLElement& parent, tinyxml2::XMLDocument& document);
/// The InputError for a component of the wrong C++ type (a registered kind mismatch).
InputError wrongType(const tinyxml2::XMLElement& element, XmlContext& context, const Component& c,
                     const std::string& kind);
}  // namespace detail

template <class T>
std::vector<Component*> ComponentProperty<T>::components() const {
  if (!value_) return {};
  return {value_.get()};
}

template <class T>
void ComponentProperty<T>::read(const tinyxml2::XMLElement& element, XmlContext& context) {
  recordSource(element, context);
  std::unique_ptr<Component> c = detail::readSingleChild(element, context, T::kKind, name());
  T* typed = dynamic_cast<T*>(c.get());
  if (!typed) throw detail::wrongType(element, context, *c, T::kKind);
  c.release();
  value_.reset(typed);
  markSet();
}

template <class T>
void ComponentProperty<T>::write(tinyxml2::XMLElement& parent, tinyxml2::XMLDocument& document) const {
  std::vector<const Component*> children;
  if (value_) children.push_back(value_.get());
  detail::writeChildren(name(), children, parent, document);
}

template <class T>
std::vector<Component*> ComponentListProperty<T>::components() const {
  std::vector<Component*> out;
  for (const auto& item : items_) out.push_back(item.get());
  return out;
}

template <class T>
void ComponentListProperty<T>::read(const tinyxml2::XMLElement& element, XmlContext& context) {
  recordSource(element, context);
  items_.clear();
  for (auto& c : detail::readChildren(element, context, T::kKind)) {
    T* typed = dynamic_cast<T*>(c.get());
    if (!typed) throw detail::wrongType(element, context, *c, T::kKind);
    c.release();
    items_.emplace_back(typed);
  }
  markSet();
}

template <class T>
void ComponentListProperty<T>::write(tinyxml2::XMLElement& parent, tinyxml2::XMLDocument& document) const {
  std::vector<const Component*> children;
  for (const auto& item : items_) children.push_back(item.get());
  detail::writeChildren(name(), children, parent, document);
}


}  // namespace spacetime
