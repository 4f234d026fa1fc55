#pragma once
/// @file Strict reading and writing of components as XML (tinyxml2, which keeps line numbers).
///
/// Reading is strict: an unknown element or attribute, a missing required property, a
/// duplicated property, text where none belongs, a wrong count or an unparsable value is an
/// InputError naming the file, the line, the element path and what was expected, with a
/// "did you mean" for near-miss names.
#include <memory>
#include <string>
#include <vector>

#include "Core/Component/Component.h"

namespace spacetime {

class Registry;

/// The state of one read: which file, which registry, and where in the element tree we are.
class XmlContext {
 public:
  XmlContext(std::string file, const Registry& registry);
  const std::string& file() const { return file_; }
  /// The folder relative paths resolve against.
  const std::string& folder() const { return folder_; }
  const Registry& registry() const { return registry_; }
  /// The current element path, e.g. "SpacetimeTool/objectives/Effort[name=effort]".
  std::string path() const;
  void push(std::string segment) { path_.push_back(std::move(segment)); }
  void pop() { path_.pop_back(); }
  /// An InputError at `element`, with the current path.
  InputError error(const tinyxml2::XMLElement& element, const std::string& message) const;

 private:
  std::string file_;
  std::string folder_;
  const Registry& registry_;
  std::vector<std::string> path_;
};

/// Reads a component from `element`, whose tag must be a registered type of `kind`
/// ("" accepts any kind). Throws InputError.
std::unique_ptr<Component> readComponent(const tinyxml2::XMLElement& element, XmlContext& context,
                                         const std::string& kind);
/// Reads the `name` attribute and every property element of `element` into `component`.
void readProperties(Component& component, const tinyxml2::XMLElement& element, XmlContext& context);

/// Loads an XML file into `document` and returns its one root element. `what` names the file in
/// errors ("file", "setup file"). Throws Error if the file cannot be opened, InputError if it is
/// malformed, empty, or holds more than one root element.
const tinyxml2::XMLElement& loadRootElement(tinyxml2::XMLDocument& document, const std::string& path,
                                           const std::string& what = "file");

/// Parses an XML file and reads its root element as a component of `kind`.
/// Throws Error if the file cannot be opened, InputError for anything wrong inside.
std::unique_ptr<Component> readComponentFile(const std::string& path, const std::string& kind,
                                             const Registry& registry);
/// Parses XML text (named `sourceName` in errors) as a component of `kind`.
std::unique_ptr<Component> readComponentString(const std::string& xml, const std::string& sourceName,
                                               const std::string& kind, const Registry& registry);

/// Appends `component` as a child element of `parent`.
void writeComponent(const Component& component, tinyxml2::XMLElement& parent,
                    tinyxml2::XMLDocument& document);
/// The component as an XML document. With `withDocs`, each property is preceded by a comment
/// giving its doc, type and default (what `print-xml` shows).
std::string toXmlString(const Component& component, bool withDocs = false);
/// Fills an empty `document` with the component as toXmlString does, but for a file in `folder`:
/// each relative file path (PathProperty) rewritten relative to `folder`, so that the file names
/// the same files as the component does.
void writeComponentDocument(const Component& component, tinyxml2::XMLDocument& document, const std::string& folder);
/// The document as XML text.
std::string printDocument(const tinyxml2::XMLDocument& document);
/// Writes the component to a file atomically, its relative file paths rewritten against the
/// file's folder (writeComponentDocument): the file reads back from anywhere as the component.
void writeComponentFile(const Component& component, const std::string& path);

}  // namespace spacetime
