#pragma once
/// @file The base of everything a setup file is made of.
#include <string>
#include <vector>

#include "Core/Component/Property.h"

namespace spacetime {

/// A named, typed piece of a setup, read from and written to XML.
///
/// A concrete component: derives from one kind (Objective, Constraint,
/// TrajectoryParameterization, Solver, or the tool itself), declares its properties as members
/// (see Property.h), returns its XML tag from typeName(), and is registered under that tag
/// (see Registry.h). Its XML is `<TypeName name="..."> <property>value</property> ... </TypeName>`.
class Component {
 public:
  Component();
  virtual ~Component();
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  /// The XML tag (= C++ class name), e.g. "IpoptSolver".
  virtual std::string typeName() const = 0;
  /// The kind it is registered as, e.g. "Solver".
  virtual std::string kind() const = 0;

  /// The `name` attribute; defaults to the type name with its first letter lower-cased.
  const std::string& name() const;
  void setName(std::string name);

  /// Properties in declaration order (the order they are written in).
  const std::vector<PropertyBase*>& properties() const { return properties_; }
  /// The property with that XML name, or nullptr.
  PropertyBase* findProperty(const std::string& name) const;

  /// Where this component was read from (empty when built in code).
  const SourceLocation& source() const { return source_; }
  void setSource(SourceLocation source) { source_ = std::move(source); }
  /// An InputError located at this component's element.
  InputError error(const std::string& message) const;

  /// Checks what single properties cannot (consistency between them). Called after reading;
  /// throws InputError. The default checks nothing.
  virtual void validate() const {}

 private:
  friend class PropertyBase;
  void addProperty(PropertyBase* property);
  std::vector<PropertyBase*> properties_;
  mutable std::string name_;
  SourceLocation source_;
};

/// Every kind's base derives from this so that `kind()` and the registry's kind checks agree:
///     class Objective : public ComponentOfKind<Objective> { static constexpr const char* kKind = ...
template <class Kind>
class ComponentOfKind : public Component {
 public:
  std::string kind() const override { return Kind::kKind; }
};

}  // namespace spacetime
