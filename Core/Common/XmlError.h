#pragma once
/// @file tinyxml2's parse errors in words, for every reader of XML files (setups, models).
#include <string>

namespace tinyxml2 {
class XMLDocument;
}  // namespace tinyxml2

namespace spacetime {

/// What is wrong with a document tinyxml2 failed to parse, e.g. "malformed XML: element
/// <values> is not closed, or its end tag does not match". The line is ErrorLineNum().
std::string xmlErrorMessage(const tinyxml2::XMLDocument& document);

}  // namespace spacetime
