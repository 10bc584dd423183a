#pragma once
// A pre-pass between xml_repair and tinyxml2 that keeps the parse linear in the file's size.
// tinyxml2 checks every attribute of an element against all the ones before it, so one element
// with 100 000 attributes takes a minute; no scene element needs more than about 20. Attributes
// of an element past the first kMaxAttributes are blanked out (their bytes become spaces, their
// newlines stay, so every line number still holds) and reported.
// Tags are read as tinyxml2 reads them; anything else (comments, CDATA, declarations, malformed
// tags) is left as it is, for tinyxml2 to judge.
#include <cstddef>
#include <string>
#include <vector>

namespace cg::scene {

inline constexpr std::size_t kMaxAttributes = 256;

struct DroppedAttributes {
  int line = 0;            // where the element starts
  std::string element;     // its name as written
  std::size_t total = 0;   // attributes it had
};

// Blanks the attributes past `max` of every element in `text`; returns what was dropped, in
// text order.
std::vector<DroppedAttributes> drop_excess_attributes(std::string& text, std::size_t max = kMaxAttributes);

}  // namespace cg::scene
