#pragma once
/// @file Strict reading of an .osim file's elements: numbers, flags and names with file-and-line
/// errors, the visual-only elements skipped and counted, the sets' <objects>. OsimReader's model
/// reading is built on it.
#include <map>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <tinyxml2.h>

#include "Core/Model/ModelDescription.h"

namespace spacetime {

/// What every element of an .osim file is read with. Every error is an InputError at the file,
/// the element's line and its path.
class OsimElementReader {
 protected:
  using XMLElement = tinyxml2::XMLElement;

  explicit OsimElementReader(std::string file) : file_(std::move(file)) {}

  // ---------- errors and element paths ----------
  [[noreturn]] void fail(const XMLElement* e, const std::string& message) const;
  static std::string pathOf(const XMLElement* e);
  static ModelFileLocation locationOf(const XMLElement* e);

  // ---------- values ----------
  static std::string textOf(const XMLElement* e);
  std::string nameOf(const XMLElement* e) const;
  /// Exactly `count` numbers; infinities only when allowed; NaN never.
  std::vector<double> numbers(const XMLElement* e, size_t count, bool allowInfinite = false) const;
  double number(const XMLElement* e, bool allowInfinite = false) const { return numbers(e, 1, allowInfinite)[0]; }
  Eigen::Vector3d vec3(const XMLElement* e) const;
  bool boolean(const XMLElement* e) const;
  /// The element's text, which must not be empty.
  std::string word(const XMLElement* e) const;

  // ---------- children that are not ours ----------
  /// A child element the caller does not handle: a visual-only one is counted and skipped,
  /// anything else is an error listing what is expected.
  void otherChild(const XMLElement* child, const std::vector<std::string>& expected);
  void noteSkipped(const std::string& what);
  /// Calls f on each entry of a set's <objects>; <groups> is bookkeeping and is read past.
  template <class F>
  void forEachObject(const XMLElement* set, F f) {
    for (const XMLElement* c = set->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Value();
      if (tag == "objects") {
        for (const XMLElement* o = c->FirstChildElement(); o; o = o->NextSiblingElement()) f(o);
      } else if (tag != "groups") {
        otherChild(c, {"objects", "groups"});
      }
    }
  }
  /// A <components> list or a set that spacetime cannot use: fine when empty.
  void requireEmpty(const XMLElement* list, const std::string& what);

  std::string file_;
  /// The visual-only elements skipped, by tag, and the order they were first met.
  std::map<std::string, int> skippedCounts_;
  std::vector<std::string> skippedOrder_;
};

}  // namespace spacetime
