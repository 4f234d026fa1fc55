#include "Core/Component/Property.h"

#include <tinyxml2.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include "Core/Common/InputLimits.h"
#include "Core/Common/Text.h"
#include "Core/Component/Component.h"
#include "Core/Component/Registry.h"
#include "Core/Component/XmlIO.h"

namespace spacetime {

// ---- PropertyBase ----------------------------------------------------------------------------

PropertyBase::PropertyBase(Component* owner, std::string name, std::string doc, Required required)
    : owner_(owner), name_(std::move(name)), doc_(std::move(doc)), required_(required) {
  owner_->addProperty(this);
}

InputError PropertyBase::error(const std::string& message) const {
  if (source_.file.empty() && source_.line == 0) return owner_->error("<" + name_ + ">: " + message);
  return InputError(source_.file, source_.line, source_.elementPath, message);
}

void PropertyBase::recordSource(const tinyxml2::XMLElement& element, const XmlContext& context) {
  source_ = SourceLocation{context.file(), element.GetLineNum(), context.path()};
}

// ---- Text conversions of value properties -------------------------------------------------------

namespace {

template <class T>
struct TextCodec;

template <>
struct TextCodec<double> {
  static const char* what() { return "a number"; }
  // NaN is never a meaningful setting: reject it here rather than hand it to the solver.
  static std::optional<double> parse(const std::string& s) {
    const auto v = parseDouble(s);
    if (v && std::isnan(*v)) return std::nullopt;
    return v;
  }
  static std::string format(double v) { return formatDouble(v); }
};
template <>
struct TextCodec<int> {
  static const char* what() { return "an integer"; }
  static std::optional<int> parse(const std::string& s) { return parseInt(s); }
  static std::string format(int v) { return std::to_string(v); }
};
template <>
struct TextCodec<bool> {
  static const char* what() { return "true or false"; }
  static std::optional<bool> parse(const std::string& s) { return parseBool(s); }
  static std::string format(bool v) { return v ? "true" : "false"; }
};

template <class T>
std::string scalarFromText(const std::string& text, T& out) {
  const auto words = splitWhitespace(text);
  if (words.size() != 1) return std::string("expected ") + TextCodec<T>::what() + ", got '" + trim(text) + "'";
  const auto v = TextCodec<T>::parse(words[0]);
  if (!v) return std::string("expected ") + TextCodec<T>::what() + ", got '" + words[0] + "'";
  out = *v;
  return "";
}

/// The number of white-space separated words in text, counted without copying them.
size_t countWords(const std::string& text) {
  size_t count = 0;
  bool inWord = false;
  for (const char c : text) {
    const bool space = std::isspace(static_cast<unsigned char>(c)) != 0;
    if (!space && !inWord) ++count;
    inWord = !space;
  }
  return count;
}

/// "" when text's list fits inputLimits().listLength, else the error saying so.
std::string listLengthError(const std::string& text) {
  const size_t count = countWords(text);
  const int limit = inputLimits().listLength;
  if (count <= static_cast<size_t>(limit)) return "";
  return "a list of " + std::to_string(count) + " values, " + limitText(limit, "values", "list-length");
}

template <class T>
std::string listFromText(const std::string& text, std::vector<T>& out, int size) {
  if (std::string tooLong = listLengthError(text); !tooLong.empty()) return tooLong;
  const auto words = splitWhitespace(text);
  if (size >= 0 && static_cast<int>(words.size()) != size)
    return "expected " + std::to_string(size) + " values, got " + std::to_string(words.size()) +
           (words.empty() ? "" : " ('" + trim(text) + "')");
  std::vector<T> values;
  for (size_t i = 0; i < words.size(); ++i) {
    const auto v = TextCodec<T>::parse(words[i]);
    if (!v)
      return std::string("value ") + std::to_string(i + 1) + ": expected " + TextCodec<T>::what() +
             ", got '" + words[i] + "'";
    values.push_back(*v);
  }
  out = std::move(values);
  return "";
}

template <class T>
std::string listToText(const std::vector<T>& values) {
  std::string s;
  for (size_t i = 0; i < values.size(); ++i) s += (i ? " " : "") + TextCodec<T>::format(values[i]);
  return s;
}

std::string sizeWord(int size, const char* singular, const char* plural) {
  if (size < 0) return std::string("list of ") + plural;
  return std::to_string(size) + " " + (size == 1 ? singular : plural);
}

}  // namespace

namespace detail {

std::string fromText(const std::string& t, double& out, int) { return scalarFromText(t, out); }
std::string fromText(const std::string& t, int& out, int) { return scalarFromText(t, out); }
std::string fromText(const std::string& t, bool& out, int) { return scalarFromText(t, out); }
std::string fromText(const std::string& t, std::string& out, int) {
  out = trim(t);
  return "";
}
std::string fromText(const std::string& t, std::vector<double>& out, int size) { return listFromText(t, out, size); }
std::string fromText(const std::string& t, std::vector<int>& out, int size) { return listFromText(t, out, size); }
std::string fromText(const std::string& t, std::vector<bool>& out, int size) { return listFromText(t, out, size); }
std::string fromText(const std::string& t, std::vector<std::string>& out, int size) {
  if (std::string tooLong = listLengthError(t); !tooLong.empty()) return tooLong;
  auto words = splitWhitespace(t);
  if (size >= 0 && static_cast<int>(words.size()) != size)
    return "expected " + std::to_string(size) + " names, got " + std::to_string(words.size());
  out = std::move(words);
  return "";
}

std::string toText(double v) { return formatDouble(v); }
std::string toText(int v) { return std::to_string(v); }
std::string toText(bool v) { return v ? "true" : "false"; }
std::string toText(const std::string& v) { return v; }
std::string toText(const std::vector<double>& v) { return listToText(v); }
std::string toText(const std::vector<int>& v) { return listToText(v); }
std::string toText(const std::vector<bool>& v) { return listToText(v); }
std::string toText(const std::vector<std::string>& v) { return joinNames(v, " "); }

std::string describe(const double*, int) { return "number"; }
std::string describe(const int*, int) { return "integer"; }
std::string describe(const bool*, int) { return "true|false"; }
std::string describe(const std::string*, int) { return "string"; }
std::string describe(const std::vector<double>*, int size) { return sizeWord(size, "number", "numbers"); }
std::string describe(const std::vector<int>*, int size) { return sizeWord(size, "integer", "integers"); }
std::string describe(const std::vector<bool>*, int size) { return sizeWord(size, "bool", "bools"); }
std::string describe(const std::vector<std::string>*, int size) { return sizeWord(size, "name", "names"); }

std::string readValueText(const tinyxml2::XMLElement& element, XmlContext& context) {
  if (const auto* child = element.FirstChildElement())
    throw context.error(*child, "unexpected element <" + std::string(child->Name()) +
                                    "> inside a value; expected text");
  if (element.FirstAttribute())
    throw context.error(element, "unexpected attribute '" + std::string(element.FirstAttribute()->Name()) +
                                     "' on a property element");
  const char* text = element.GetText();
  return text ? text : "";
}

InputError valueError(const tinyxml2::XMLElement& element, const XmlContext& context, const std::string& problem) {
  return context.error(element, problem);
}

void writeValueText(const std::string& name, const std::string& text, tinyxml2::XMLElement& parent,
                    tinyxml2::XMLDocument& document) {
  auto* e = document.NewElement(name.c_str());
  e->SetText(text.c_str());
  parent.InsertEndChild(e);
}

}  // namespace detail

// ---- PathProperty -------------------------------------------------------------------------------

PathProperty::PathProperty(Component* owner, std::string name, std::string defaultValue, std::string doc,
                           Required required)
    : PropertyBase(owner, std::move(name), std::move(doc), required), text_(std::move(defaultValue)) {}

std::string PathProperty::resolved() const {
  if (text_.empty()) return "";
  std::filesystem::path p(text_);
  if (p.is_relative()) {
    const std::filesystem::path base = baseFolder_.empty() ? std::filesystem::current_path()
                                                           : std::filesystem::path(baseFolder_);
    p = base / p;
  }
  return p.lexically_normal().string();
}

void PathProperty::set(const std::string& text, const std::string& baseFolder) {
  text_ = trim(text);
  baseFolder_ = baseFolder;
  markSet();
}

std::string PathProperty::textFrom(const std::string& folder) const {
  const std::string base = baseFolder_.empty() ? std::filesystem::current_path().string() : baseFolder_;
  return rebasePath(text_, base, folder);
}

std::string rebasePath(const std::string& text, const std::string& fromFolder, const std::string& toFolder) {
  const std::filesystem::path path(text);
  if (text.empty() || path.is_absolute()) return text;
  const std::filesystem::path target = (std::filesystem::path(fromFolder) / path).lexically_normal();
  const std::filesystem::path relative = target.lexically_relative(std::filesystem::path(toFolder).lexically_normal());
  // No relative path between different roots: the absolute one names the file from anywhere.
  return relative.empty() ? target.string() : relative.string();
}

void PathProperty::read(const tinyxml2::XMLElement& element, XmlContext& context) {
  recordSource(element, context);
  const std::string t = trim(detail::readValueText(element, context));
  if (t.empty() && required()) throw context.error(element, "expected a file path, got nothing");
  set(t, context.folder());
}

void PathProperty::write(tinyxml2::XMLElement& parent, tinyxml2::XMLDocument& document) const {
  auto* e = document.NewElement(name().c_str());
  e->SetText(text_.c_str());
  parent.InsertEndChild(e);
}

// ---- Nested components ------------------------------------------------------------------------

namespace detail {

namespace {
/// Text directly inside <objectives>, <solver>, ... is a misplaced value or a stray word.
void rejectText(const tinyxml2::XMLElement& element, XmlContext& context) {
  for (const auto* node = element.FirstChild(); node; node = node->NextSibling())
    if (const auto* text = node->ToText())
      if (!trim(text->Value()).empty())
        throw context.error(element, "unexpected text '" + trim(text->Value()) + "' inside <" + element.Name() +
                                         ">; it holds component elements only");
}
}  // namespace

std::unique_ptr<Component> readSingleChild(const tinyxml2::XMLElement& element, XmlContext& context,
                                           const std::string& kind, const std::string& propertyName) {
  if (element.FirstAttribute())
    throw context.error(element, "unexpected attribute '" + std::string(element.FirstAttribute()->Name()) + "'");
  rejectText(element, context);
  const auto* child = element.FirstChildElement();
  if (!child)
    throw context.error(element, "expected one " + kind + " element inside <" + propertyName +
                                     ">, e.g. <" + joinNames(context.registry().typeNames(kind), "/>, <") + "/>");
  if (child->NextSiblingElement())
    throw context.error(*child->NextSiblingElement(),
                        "<" + propertyName + "> holds one " + kind + ", found a second one");
  return readComponent(*child, context, kind);
}

std::vector<std::unique_ptr<Component>> readChildren(const tinyxml2::XMLElement& element,
                                                     XmlContext& context, const std::string& kind) {
  if (element.FirstAttribute())
    throw context.error(element, "unexpected attribute '" + std::string(element.FirstAttribute()->Name()) + "'");
  rejectText(element, context);
  std::vector<std::unique_ptr<Component>> out;
  std::set<std::string> names;
  for (const auto* child = element.FirstChildElement(); child; child = child->NextSiblingElement()) {
    auto c = readComponent(*child, context, kind);
    if (!names.insert(c->name()).second)
      throw context.error(*child, "a second " + kind + " named '" + c->name() +
                                      "'; names in a list must be unique (set name=\"...\")");
    out.push_back(std::move(c));
  }
  return out;
}

void writeChildren(const std::string& propertyName, const std::vector<const Component*>& children,
                   tinyxml2::XMLElement& parent, tinyxml2::XMLDocument& document) {
  auto* e = document.NewElement(propertyName.c_str());
  for (const Component* c : children) writeComponent(*c, *e, document);
  parent.InsertEndChild(e);
}

InputError wrongType(const tinyxml2::XMLElement& element, XmlContext& context, const Component& c,
                     const std::string& kind) {
  return context.error(element, "<" + c.typeName() + "> is not a " + kind);
}

}  // namespace detail
}  // namespace spacetime
