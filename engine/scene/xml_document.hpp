#pragma once
// tinyxml2 behind one call: text in, document out, or a UserError `file:line: what` in words a
// user understands (tinyxml2's own line, its error named in plain English).
#include <string>

#include <tinyxml2.h>

namespace cg::scene {

// The deepest element nesting tinyxml2 accepts; deeper files fail with a message naming it
// (tinyxml2 stops there, so nothing built on the document ever recurses deeper).
inline constexpr int kMaxXmlDepth = TINYXML2_MAX_ELEMENT_DEPTH;

// Parses `text` into `doc` (comments and whitespace-only text kept out of the way by the walker,
// not here). Throws UserError naming `file` and the line tinyxml2 stopped at.
void parse_xml(tinyxml2::XMLDocument& doc, const std::string& text, const std::string& file);

}  // namespace cg::scene
