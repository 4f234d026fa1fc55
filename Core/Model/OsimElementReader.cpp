#include "Core/Model/OsimElementReader.h"

#include <cmath>
#include <set>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"
#include "Core/Common/XmlError.h"

namespace spacetime {

namespace {

/// Elements that only affect drawing: skipped, counted, and listed in the model's info line.
const std::set<std::string> kVisualOnly = {
    "attached_geometry", "FrameGeometry", "visible_object", "VisibleObject",
    "Appearance",        "WrapObjectSet", "ModelVisualPreferences"};

}  // namespace

void OsimElementReader::fail(const XMLElement* e, const std::string& message) const {
  throw InputError(file_, e ? e->GetLineNum() : 0, e ? pathOf(e) : "", message);
}

std::string OsimElementReader::pathOf(const XMLElement* e) { return xmlElementPath(e); }

ModelFileLocation OsimElementReader::locationOf(const XMLElement* e) { return {e->GetLineNum(), pathOf(e)}; }

std::string OsimElementReader::textOf(const XMLElement* e) {
  const char* t = e->GetText();
  return t ? trim(t) : std::string();
}

std::string OsimElementReader::nameOf(const XMLElement* e) const {
  const char* name = e->Attribute("name");
  if (!name || trim(name).empty()) fail(e, std::string(e->Value()) + " needs a name attribute");
  return trim(name);
}

std::vector<double> OsimElementReader::numbers(const XMLElement* e, size_t count, bool allowInfinite) const {
  const std::string text = textOf(e);
  const auto words = splitWhitespace(text);
  if (words.size() != count)
    fail(e, "expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") + ", found " +
                std::to_string(words.size()) + " ('" + text + "')");
  std::vector<double> out;
  for (const auto& w : words) {
    const auto v = parseDouble(w);
    if (!v || std::isnan(*v)) fail(e, "'" + w + "' is not a number");
    if (!allowInfinite && std::isinf(*v)) fail(e, "'" + w + "' must be finite");
    out.push_back(*v);
  }
  return out;
}

Eigen::Vector3d OsimElementReader::vec3(const XMLElement* e) const {
  const auto v = numbers(e, 3);
  return {v[0], v[1], v[2]};
}

bool OsimElementReader::boolean(const XMLElement* e) const {
  const auto v = parseBool(textOf(e));
  if (!v) fail(e, "expected true or false, found '" + textOf(e) + "'");
  return *v;
}

std::string OsimElementReader::word(const XMLElement* e) const {
  const std::string t = textOf(e);
  if (t.empty()) fail(e, std::string(e->Value()) + " is empty");
  return t;
}

void OsimElementReader::otherChild(const XMLElement* child, const std::vector<std::string>& expected) {
  const std::string tag = child->Value();
  if (kVisualOnly.count(tag)) {
    noteSkipped(tag);
    return;
  }
  fail(child, "unknown element <" + tag + "> in <" + child->Parent()->Value() + ">; expected one of: " +
                  joinNames(expected) + didYouMean(tag, expected));
}

void OsimElementReader::noteSkipped(const std::string& what) {
  if (skippedCounts_[what]++ == 0) skippedOrder_.push_back(what);
}

void OsimElementReader::requireEmpty(const XMLElement* list, const std::string& what) {
  auto reject = [&](const XMLElement* o) {
    const char* name = o->Attribute("name");
    fail(o, what + " are not supported (" + o->Value() + (name ? std::string(" '") + name + "'" : "") + ")");
  };
  if (std::string(list->Value()) == "components") {
    for (const XMLElement* o = list->FirstChildElement(); o; o = o->NextSiblingElement()) reject(o);
  } else {
    forEachObject(list, reject);
  }
}

}  // namespace spacetime
