#include "scene/xml_document.hpp"

#include "cg/error.hpp"
#include "cg/text.hpp"

namespace cg::scene {

namespace {

std::string describe(tinyxml2::XMLError id) {
  using namespace tinyxml2;
  switch (id) {
    case XML_ERROR_PARSING_ELEMENT: return "malformed XML element";
    case XML_ERROR_PARSING: return "malformed XML (an element left open, or a stray character)";
    case XML_ERROR_PARSING_ATTRIBUTE: return "malformed XML attribute";
    case XML_ERROR_PARSING_TEXT: return "malformed XML text";
    case XML_ERROR_PARSING_CDATA: return "malformed CDATA section";
    case XML_ERROR_PARSING_COMMENT: return "malformed or unterminated comment";
    case XML_ERROR_PARSING_DECLARATION: return "malformed XML declaration";
    case XML_ERROR_PARSING_UNKNOWN: return "malformed XML (unknown construct)";
    case XML_ERROR_EMPTY_DOCUMENT: return "no XML element in the file (expected <world> or <scene>)";
    case XML_ERROR_MISMATCHED_ELEMENT: return "element closed by a tag that does not match it";
    case XML_ELEMENT_DEPTH_EXCEEDED:
      return "elements nested deeper than the XML parser allows (tinyxml2's TINYXML2_MAX_ELEMENT_DEPTH, " +
             std::to_string(kMaxXmlDepth) + " levels; a group tree can be about 95 groups deep)";
    default: return "malformed XML";
  }
}

// tinyxml2's ErrorStr() ends with ": <detail>" (such as "XMLElement name=group") after
// "Line number=N"; that detail helps a user, the rest repeats what we say. An element's name
// comes back as "<group>".
std::string detail(const tinyxml2::XMLDocument& doc) {
  const std::string s = doc.ErrorStr() ? doc.ErrorStr() : "";
  const std::size_t mark = s.find("Line number=");
  if (mark == std::string::npos) return {};
  const std::size_t colon = s.find(": ", mark);
  if (colon == std::string::npos) return {};
  std::string d = s.substr(colon + 2);
  const std::string element = "XMLElement name=";
  // The detail quotes the file (a declaration's text, an element's name): escaped and cut, so
  // the message stays one line.
  if (d.starts_with(element)) return std::string(1, '<').append(shown_name(std::string_view(d).substr(element.size()))).append(">");
  return shown_name(d);
}

}  // namespace

void parse_xml(tinyxml2::XMLDocument& doc, const std::string& text, const std::string& file) {
  const tinyxml2::XMLError id = doc.Parse(text.data(), text.size());
  if (id == tinyxml2::XML_SUCCESS) return;
  std::string what = describe(id);
  const std::string more = detail(doc);
  if (!more.empty() && id != tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED) what += ": " + more;
  throw UserError(SourcePos{file, doc.ErrorLineNum() > 0 ? doc.ErrorLineNum() : 1}, what);
}

}  // namespace cg::scene
