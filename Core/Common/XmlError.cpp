#include "Core/Common/XmlError.h"

#include <tinyxml2.h>

#include "Core/Common/Text.h"

namespace spacetime {

std::string xmlErrorMessage(const tinyxml2::XMLDocument& document) {
  // ErrorStr() reads "Error=NAME ErrorID=N (0xN) Line number=L: DETAIL"; the line is reported
  // separately, and DETAIL names the element for element errors ("XMLElement name=values").
  const std::string raw = document.ErrorStr() ? document.ErrorStr() : "";
  const auto colon = raw.find(": ");
  const std::string detail = colon == std::string::npos ? "" : trim(raw.substr(colon + 2));
  const auto at = detail.find("name=");
  const std::string element = at == std::string::npos ? "" : " <" + trim(detail.substr(at + 5)) + ">";
  std::string what;
  switch (document.ErrorID()) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: what = "the file is empty (no XML element in it)"; break;
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      what = "element" + element + " is not closed, or its end tag does not match";
      break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT: what = "cannot parse element" + element + " (is it closed?)"; break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      what = "cannot parse an attribute of" + element + " (write name=\"value\")";
      break;
    case tinyxml2::XML_ERROR_PARSING_TEXT: what = "cannot parse text (write '<' as &lt; and '&' as &amp;)"; break;
    case tinyxml2::XML_ERROR_PARSING_COMMENT: what = "a comment is not closed (comments end with -->)"; break;
    case tinyxml2::XML_ERROR_PARSING_CDATA: what = "a CDATA section is not closed"; break;
    case tinyxml2::XML_ERROR_PARSING_DECLARATION: what = "cannot parse the <?xml ...?> declaration"; break;
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN: what = "cannot parse a <!...> construct"; break;
    case tinyxml2::XML_ERROR_PARSING:
      what = "an element is not closed before the end of the file, or holds a stray '<'";
      break;
    default: what = raw.empty() ? std::string(document.ErrorName()) : raw;
  }
  return "malformed XML: " + what;
}

std::string xmlElementPath(const tinyxml2::XMLElement* element) {
  std::string path;
  for (const tinyxml2::XMLNode* n = element; n && n->ToElement(); n = n->Parent()) {
    const tinyxml2::XMLElement* e = n->ToElement();
    std::string part = e->Value();
    if (const char* name = e->Attribute("name")) part += std::string("[name=") + name + "]";
    path = path.empty() ? part : part + "/" + path;
  }
  return path;
}

}  // namespace spacetime
