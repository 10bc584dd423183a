#pragma once
// A pre-pass between xml_repair and tinyxml2 that mends one mismatched closing tag where exactly
// one mend makes the whole file's tags balance: a closing tag left out (`</models>` missing before
// `</group>`: inserted), a closing tag misspelt (`</grop>`: renamed), or a closing tag with no
// element to close (dropped). At most one of the three can balance a file (each leaves the rest
// of the file at another depth); a file that none balances (two mistakes, or elements left open
// at the end) is left as it is, for tinyxml2 to refuse. The text's newlines are kept, so every line number
// still holds. Tags are read as tinyxml2 reads them: comments, CDATA, declarations and processing
// instructions are skipped; names are matched with case, as XML does.
#include <optional>
#include <string>

namespace cg::scene {

struct TagMend {
  int line = 0;
  std::string what;  // e.g. "closing tag </models> missing before </group>: inserted"
};

// Mends `text` in place and says how, or returns nullopt and leaves it unchanged.
std::optional<TagMend> balance_closing_tags(std::string& text);

}  // namespace cg::scene
