#pragma once
/// @file tinyxml2's parse errors in words, and element paths, for every reader of XML files
/// (setups, models).
#include <string>

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
}  // namespace tinyxml2

namespace spacetime {

/// What is wrong with a document tinyxml2 failed to parse, e.g. "malformed XML: element
/// <values> is not closed, or its end tag does not match". The line is ErrorLineNum().
std::string xmlErrorMessage(const tinyxml2::XMLDocument& document);

/// Where an element sits, for error messages: its ancestors' tags from the root, each with
/// `[name=...]` when it has a name attribute, e.g. `robot[name=arm]/joint[name=elbow]/limit`.
std::string xmlElementPath(const tinyxml2::XMLElement* element);

}  // namespace spacetime
