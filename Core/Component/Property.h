#pragma once
/// @file Typed properties of a Component, each declared once, as a member, with its XML name,
/// default and one-line doc:
///
///     Property<double> weight{this, "weight", 1.0, "Multiplies the objective."};
///     Property<std::vector<std::string>> coordinates{this, "coordinates", {}, "Which ...",
///         Required::Yes};
///
/// The property registers itself with its owner, so reading, writing, `print-xml` and
/// `list-types` all see it without any further list to keep in step (no macros, unlike
/// OpenSim's). Components are therefore neither copyable nor movable.
#include <memory>
#include <string>
#include <vector>

#include "Core/Common/Error.h"

namespace tinyxml2 {
class XMLElement;
class XMLDocument;
}  // namespace tinyxml2

namespace spacetime {

class Component;
class XmlContext;

/// Whether a property must be given in the XML.
enum class Required { No, Yes };

/// Where something was read from, for errors found after reading.
struct SourceLocation {
  std::string file;
  int line = 0;
  std::string elementPath;
};

/// What every property can do; see Property<T>, ComponentProperty<T>, ComponentListProperty<T>.
class PropertyBase {
 public:
  PropertyBase(Component* owner, std::string name, std::string doc, Required required);
  virtual ~PropertyBase() = default;
  PropertyBase(const PropertyBase&) = delete;
  PropertyBase& operator=(const PropertyBase&) = delete;

  const std::string& name() const { return name_; }
  const std::string& doc() const { return doc_; }
  bool required() const { return required_ == Required::Yes; }
  /// True once given in XML or assigned in code.
  bool isSet() const { return set_; }
  /// Where it was read from (empty file when set in code).
  const SourceLocation& source() const { return source_; }
  /// An InputError located at this property's element (or at its owner when not read).
  InputError error(const std::string& message) const;

  /// Human-readable type, e.g. "number", "3 numbers", "list of strings", "one Solver".
  virtual std::string typeDescription() const = 0;
  /// Reads the property's element (its text, or its child components). Throws InputError.
  virtual void read(const tinyxml2::XMLElement& element, XmlContext& context) = 0;
  /// Appends the property's element to `parent`.
  virtual void write(tinyxml2::XMLElement& parent, tinyxml2::XMLDocument& document) const = 0;

 protected:
  void markSet() { set_ = true; }
  void recordSource(const tinyxml2::XMLElement& element, const XmlContext& context);
  Component* owner_;

 private:
  std::string name_;
  std::string doc_;
  Required required_;
  bool set_ = false;
  SourceLocation source_;
};

namespace detail {
// Text codecs of the value types (Property.cpp). Each returns "" or what was expected.
std::string fromText(const std::string& text, double& out, int size);
std::string fromText(const std::string& text, int& out, int size);
std::string fromText(const std::string& text, bool& out, int size);
std::string fromText(const std::string& text, std::string& out, int size);
std::string fromText(const std::string& text, std::vector<double>& out, int size);
std::string fromText(const std::string& text, std::vector<int>& out, int size);
std::string fromText(const std::string& text, std::vector<bool>& out, int size);
std::string fromText(const std::string& text, std::vector<std::string>& out, int size);
std::string toText(double v);
std::string toText(int v);
std::string toText(bool v);
std::string toText(const std::string& v);
std::string toText(const std::vector<double>& v);
std::string toText(const std::vector<int>& v);
std::string toText(const std::vector<bool>& v);
std::string toText(const std::vector<std::string>& v);
std::string describe(const double*, int size);
std::string describe(const int*, int size);
std::string describe(const bool*, int size);
std::string describe(const std::string*, int size);
std::string describe(const std::vector<double>*, int size);
std::string describe(const std::vector<int>*, int size);
std::string describe(const std::vector<bool>*, int size);
std::string describe(const std::vector<std::string>*, int size);
/// The text of a value element (child elements or attributes are an InputError).
std::string readValueText(const tinyxml2::XMLElement& element, XmlContext& context);
InputError valueError(const tinyxml2::XMLElement& element, const XmlContext& context, const std::string& problem);
void writeValueText(const std::string& name, const std::string& text, tinyxml2::XMLElement& parent,
                    tinyxml2::XMLDocument& document);
}  // namespace detail

/// A property whose XML is text: a number, int, bool, string, or a space-separated list of them.
/// Supported T: double, int, bool, std::string, std::vector<double>, std::vector<int>,
/// std::vector<bool>, std::vector<std::string>.
template <class T>
class Property : public PropertyBase {
 public:
  /// @param size for list types, the exact count required (-1: any count).
  Property(Component* owner, std::string name, T defaultValue, std::string doc,
           Required required = Required::No, int size = -1)
      : PropertyBase(owner, std::move(name), std::move(doc), required),
        value_(defaultValue),
        default_(std::move(defaultValue)),
        size_(size) {}

  const T& get() const { return value_; }
  operator const T&() const { return value_; }
  void set(T value) {
    value_ = std::move(value);
    markSet();
  }
  Property& operator=(T value) {
    set(std::move(value));
    return *this;
  }
  const T& defaultValue() const { return default_; }
  int requiredSize() const { return size_; }

  std::string typeDescription() const override { return detail::describe(static_cast<const T*>(nullptr), size_); }
  void read(const tinyxml2::XMLElement& element, XmlContext& context) override {
    recordSource(element, context);
    const std::string problem = setFromText(detail::readValueText(element, context));
    if (!problem.empty()) throw detail::valueError(element, context, problem);
  }
  void write(tinyxml2::XMLElement& parent, tinyxml2::XMLDocument& document) const override {
    detail::writeValueText(name(), text(), parent, document);
  }
  /// The value as the XML text it is written as.
  std::string text() const { return detail::toText(value_); }
  /// Sets the value from XML text; returns "" on success or what was expected.
  std::string setFromText(const std::string& text) {
    T parsed;
    std::string problem = detail::fromText(text, parsed, size_);
    if (problem.empty()) set(std::move(parsed));
    return problem;
  }

 private:
  T value_;
  T default_;
  int size_;
};

/// A file path, written as given and resolved against the folder of the file that names it
/// (not the working directory).
class PathProperty : public PropertyBase {
 public:
  PathProperty(Component* owner, std::string name, std::string defaultValue, std::string doc,
               Required required = Required::No);
  /// The text as written in the file.
  const std::string& text() const { return text_; }
  /// The absolute path: the text resolved against the base folder ("" if the text is empty).
  std::string resolved() const;
  /// Sets the path; relative paths then resolve against `baseFolder` (default: working dir).
  void set(const std::string& text, const std::string& baseFolder = "");
  /// The text to write in a file in `folder` so that it names the same file: a relative path
  /// rewritten relative to `folder`, an absolute one as it is.
  std::string textFrom(const std::string& folder) const;
  std::string typeDescription() const override { return "file path"; }
  void read(const tinyxml2::XMLElement& element, XmlContext& context) override;
  void write(tinyxml2::XMLElement& parent, tinyxml2::XMLDocument& document) const override;

 private:
  std::string text_;
  std::string baseFolder_;
};

/// A path `text` that is relative to `fromFolder`, rewritten relative to `toFolder` (both absolute)
/// so that it names the same file; an absolute or empty text is returned as it is.
std::string rebasePath(const std::string& text, const std::string& fromFolder, const std::string& toFolder);

/// Common part of properties holding components.
class ComponentPropertyBase : public PropertyBase {
 public:
  using PropertyBase::PropertyBase;
  /// The kind of component accepted ("Objective", "Solver", ...).
  virtual std::string kind() const = 0;
  /// The components held, for walking the tree.
  virtual std::vector<Component*> components() const = 0;
  /// True for a list of components, false for exactly one.
  virtual bool isList() const = 0;
};

/// Exactly one nested component of kind T (any registered type derived from T), written as
///     <solver> <IpoptSolver name="ipopt"> ... </IpoptSolver> </solver>
template <class T>
class ComponentProperty : public ComponentPropertyBase {
 public:
  ComponentProperty(Component* owner, std::string name, std::string doc,
                    Required required = Required::Yes)
      : ComponentPropertyBase(owner, std::move(name), std::move(doc), required) {}
  bool has() const { return static_cast<bool>(value_); }
  T& get() const {
    if (!value_) throw error("no " + std::string(T::kKind) + " given in <" + name() + ">");
    return *value_;
  }
  T* operator->() const { return &get(); }
  void set(std::unique_ptr<T> value) {
    value_ = std::move(value);
    markSet();
  }
  /// Hands the component to the caller, leaving none (a required one must be set again).
  std::unique_ptr<T> take() { return std::move(value_); }
  std::string kind() const override { return T::kKind; }
  std::vector<Component*> components() const override;
  bool isList() const override { return false; }
  std::string typeDescription() const override { return std::string("one ") + T::kKind; }
  void read(const tinyxml2::XMLElement& element, XmlContext& context) override;
  void write(tinyxml2::XMLElement& parent, tinyxml2::XMLDocument& document) const override;

 private:
  std::unique_ptr<T> value_;
};

/// A list of nested components of kind T, written as
///     <objectives> <Effort name="effort"/> <FinalTime name="time"/> </objectives>
/// Names must be unique within the list.
template <class T>
class ComponentListProperty : public ComponentPropertyBase {
 public:
  ComponentListProperty(Component* owner, std::string name, std::string doc,
                        Required required = Required::No)
      : ComponentPropertyBase(owner, std::move(name), std::move(doc), required) {}
  int size() const { return static_cast<int>(items_.size()); }
  T& operator[](int i) const { return *items_.at(i); }
  const std::vector<std::unique_ptr<T>>& items() const { return items_; }
  void add(std::unique_ptr<T> item) {
    items_.push_back(std::move(item));
    markSet();
  }
  /// Removes the item at `i` and hands it to the caller.
  std::unique_ptr<T> take(int i) {
    std::unique_ptr<T> item = std::move(items_.at(i));
    items_.erase(items_.begin() + i);
    return item;
  }
  std::string kind() const override { return T::kKind; }
  std::vector<Component*> components() const override;
  bool isList() const override { return true; }
  std::string typeDescription() const override { return std::string("list of ") + T::kKind; }
  void read(const tinyxml2::XMLElement& element, XmlContext& context) override;
  void write(tinyxml2::XMLElement& parent, tinyxml2::XMLDocument& document) const override;

 private:
  std::vector<std::unique_ptr<T>> items_;
};

}  // namespace spacetime

#include "Core/Component/PropertyImpl.h"
