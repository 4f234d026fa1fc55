#include "Core/Component/XmlIO.h"

#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "Core/Common/Text.h"
#include "Core/Common/XmlError.h"
#include "Core/Component/Registry.h"
#include "Core/Common/AtomicFile.h"

namespace spacetime {

XmlContext::XmlContext(std::string file, const Registry& registry)
    : file_(std::move(file)), registry_(registry) {
  std::error_code ec;
  const auto absolute = std::filesystem::absolute(file_, ec);
  folder_ = absolute.parent_path().string();
}

std::string XmlContext::path() const { return joinNames(path_, "/"); }

InputError XmlContext::error(const tinyxml2::XMLElement& element, const std::string& message) const {
  return InputError(file_, element.GetLineNum(), path(), message);
}

namespace {

std::string segmentFor(const tinyxml2::XMLElement& element) {
  std::string s = element.Name();
  if (const char* n = element.Attribute("name")) s += std::string("[name=") + n + "]";
  return s;
}

std::vector<std::string> propertyNames(const Component& c) {
  std::vector<std::string> names;
  for (const auto* p : c.properties()) names.push_back(p->name());
  return names;
}

/// "a Solver", "an Objective".
std::string withArticle(const std::string& kind) {
  const bool vowel = !kind.empty() && std::string("AEIOUaeiou").find(kind[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + kind;
}

}  // namespace

void readProperties(Component& component, const tinyxml2::XMLElement& element, XmlContext& context) {
  for (const auto* a = element.FirstAttribute(); a; a = a->Next()) {
    const std::string attribute = a->Name();
    if (attribute != "name")
      throw context.error(element, "unknown attribute '" + attribute + "' on <" + element.Name() +
                                       ">; the only attribute is 'name'" +
                                       (component.findProperty(attribute)
                                            ? " (write the property as an element: <" + attribute + ">" +
                                                  a->Value() + "</" + attribute + ">)"
                                            : didYouMean(attribute, {"name"})));
  }
  if (const char* n = element.Attribute("name")) {
    if (trim(n).empty()) throw context.error(element, "empty name attribute");
    component.setName(n);
  }
  component.setSource(SourceLocation{context.file(), element.GetLineNum(), context.path()});

  // Text directly inside a component is almost always a misplaced value.
  for (const auto* node = element.FirstChild(); node; node = node->NextSibling()) {
    if (const auto* text = node->ToText()) {
      if (!trim(text->Value()).empty())
        throw context.error(element, "unexpected text '" + trim(text->Value()) + "' inside <" +
                                         element.Name() + ">; values go inside property elements");
    }
  }

  std::set<std::string> seen;
  for (const auto* child = element.FirstChildElement(); child; child = child->NextSiblingElement()) {
    const std::string tag = child->Name();
    PropertyBase* property = component.findProperty(tag);
    if (!property) {
      std::string hint = didYouMean(tag, propertyNames(component));
      if (hint.empty() && context.registry().find(tag))
        hint = " (a <" + tag + "> goes inside a property such as <objectives> or <solver>)";
      throw context.error(*child, "unknown element <" + tag + "> in <" + element.Name() + ">" + hint +
                                      "; expected one of: " + joinNames(propertyNames(component)));
    }
    if (!seen.insert(tag).second) throw context.error(*child, "<" + tag + "> given twice");
    context.push(tag);
    property->read(*child, context);
    context.pop();
  }
  for (const auto* p : component.properties())
    if (p->required() && !p->isSet())
      throw context.error(element, "missing required property <" + p->name() + "> (" +
                                       p->typeDescription() + ": " + p->doc() + ")");
  component.validate();
}

std::unique_ptr<Component> readComponent(const tinyxml2::XMLElement& element, XmlContext& context,
                                         const std::string& kind) {
  const std::string tag = element.Name();
  context.push(segmentFor(element));
  const Registry::Entry* entry = context.registry().find(tag);
  if (!entry) {
    const auto candidates = context.registry().typeNames(kind);
    std::string hint = didYouMean(tag, candidates);
    if (hint.empty()) hint = didYouMean(tag, context.registry().typeNames());
    const std::string expected = kind.empty() ? "" : "; expected " + withArticle(kind) + ": " + joinNames(candidates);
    throw context.error(element, "unknown component type <" + tag + ">" + hint + expected +
                                     " (a plugin may be missing: see <plugins> and --library)");
  }
  if (!kind.empty() && entry->kind != kind)
    throw context.error(element, "<" + tag + "> is " + withArticle(entry->kind) + ", but " + withArticle(kind) +
                                     " is expected here: " + joinNames(context.registry().typeNames(kind)));
  auto component = entry->create();
  readProperties(*component, element, context);
  context.pop();
  return component;
}

namespace {
/// The one root element of a parsed document (file names the source in errors).
const tinyxml2::XMLElement& checkedRoot(const tinyxml2::XMLDocument& document, const std::string& file) {
  if (document.Error()) throw InputError(file, document.ErrorLineNum(), "", xmlErrorMessage(document));
  const auto* root = document.RootElement();
  if (!root) throw InputError(file, 0, "", "no root element");
  if (const auto* second = root->NextSiblingElement())
    throw InputError(file, second->GetLineNum(), "",
                     std::string("a second root element <") + second->Name() + "> after <" + root->Name() +
                         ">; a file holds one");
  return *root;
}
}  // namespace

const tinyxml2::XMLElement& loadRootElement(tinyxml2::XMLDocument& document, const std::string& path,
                                           const std::string& what) {
  if (!std::filesystem::is_regular_file(path))
    throw Error(path + ": error: " + what + " does not exist or is not a regular file");
  document.LoadFile(path.c_str());
  return checkedRoot(document, path);
}

std::unique_ptr<Component> readComponentFile(const std::string& path, const std::string& kind,
                                             const Registry& registry) {
  tinyxml2::XMLDocument document;
  const auto& root = loadRootElement(document, path);
  XmlContext context(path, registry);
  return readComponent(root, context, kind);
}

std::unique_ptr<Component> readComponentString(const std::string& xml, const std::string& sourceName,
                                               const std::string& kind, const Registry& registry) {
  tinyxml2::XMLDocument document;
  document.Parse(xml.c_str(), xml.size());
  const auto& root = checkedRoot(document, sourceName);
  XmlContext context(sourceName, registry);
  return readComponent(root, context, kind);
}

namespace {
/// Appends the component's element to `parent`. With a `pathsFolder`, file paths are written
/// relative to it (see writeComponentDocument); empty: as they are.
void writeElement(const Component& component, tinyxml2::XMLElement& parent, tinyxml2::XMLDocument& document,
                  bool withDocs, const std::string& pathsFolder) {
  auto* e = document.NewElement(component.typeName().c_str());
  e->SetAttribute("name", component.name().c_str());
  for (const auto* p : component.properties()) {
    const auto* nested = dynamic_cast<const ComponentPropertyBase*>(p);
    if (nested && !nested->isList() && nested->components().empty())
      continue;  // an unset optional single component: nothing to write
    if (withDocs) {
      std::string comment = " " + p->doc() + " [" + p->typeDescription() + (p->required() ? ", required" : "") + "] ";
      e->InsertEndChild(document.NewComment(comment.c_str()));
    }
    const auto* path = dynamic_cast<const PathProperty*>(p);
    if ((withDocs || !pathsFolder.empty()) && nested) {
      // The children written here rather than by the property, to pass the options on.
      auto* holder = document.NewElement(p->name().c_str());
      for (const Component* c : nested->components()) writeElement(*c, *holder, document, withDocs, pathsFolder);
      e->InsertEndChild(holder);
    } else if (path && !pathsFolder.empty()) {
      detail::writeValueText(p->name(), path->textFrom(pathsFolder), *e, document);
    } else {
      p->write(*e, document);
    }
  }
  parent.InsertEndChild(e);
}

/// Fills an empty `document` with the declaration and the component as its root element.
void fillDocument(const Component& component, tinyxml2::XMLDocument& document, bool withDocs,
                  const std::string& pathsFolder) {
  document.InsertEndChild(document.NewDeclaration());
  // A temporary holder, since writeElement appends to a parent element.
  auto* holder = document.NewElement("holder");
  writeElement(component, *holder, document, withDocs, pathsFolder);
  document.InsertEndChild(holder->FirstChild()->DeepClone(&document));
  document.DeleteNode(holder);
}
}  // namespace

void writeComponent(const Component& component, tinyxml2::XMLElement& parent,
                    tinyxml2::XMLDocument& document) {
  writeElement(component, parent, document, false, "");
}

std::string printDocument(const tinyxml2::XMLDocument& document) {
  tinyxml2::XMLPrinter printer;
  document.Print(&printer);
  return printer.CStr();
}

std::string toXmlString(const Component& component, bool withDocs) {
  tinyxml2::XMLDocument document;
  fillDocument(component, document, withDocs, "");
  return printDocument(document);
}

void writeComponentDocument(const Component& component, tinyxml2::XMLDocument& document, const std::string& folder) {
  fillDocument(component, document, false, std::filesystem::absolute(folder).lexically_normal().string());
}

void writeComponentFile(const Component& component, const std::string& path) {
  tinyxml2::XMLDocument document;
  writeComponentDocument(component, document, std::filesystem::absolute(path).parent_path().string());
  writeFileAtomically(path, printDocument(document));
}

}  // namespace spacetime
