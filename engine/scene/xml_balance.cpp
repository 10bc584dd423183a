#include "scene/xml_balance.hpp"

#include <algorithm>
#include <string_view>
#include <vector>

#include "cg/text.hpp"
#include "scene/xml_names.hpp"

namespace cg::scene {

namespace {

using xml::is_name_char;
using xml::is_name_start;

struct Tag {
  bool closing = false;
  std::string_view name;
  std::size_t begin = 0, end = 0;  // [begin, end) of the whole tag in the text
  int line = 0;
};

// The start and end tags of `text` in order (self-closing tags are left out: they balance).
std::vector<Tag> scan_tags(std::string_view text) {
  std::vector<Tag> tags;
  std::size_t pos = 0;
  int line = 1;
  std::size_t counted = 0;  // newlines before `counted` are in `line`
  auto line_at = [&](std::size_t at) {
    line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(counted),
                                        text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    counted = at;
    return line;
  };
  auto skip_past = [&](std::string_view end) {
    const std::size_t found = text.find(end, pos);
    pos = found == std::string_view::npos ? text.size() : found + end.size();
  };
  while ((pos = text.find('<', pos)) != std::string_view::npos) {
    const std::string_view rest = text.substr(pos);
    if (rest.starts_with("<!--")) { skip_past("-->"); continue; }
    if (rest.starts_with("<![CDATA[")) { skip_past("]]>"); continue; }
    if (rest.starts_with("<?")) { skip_past("?>"); continue; }
    if (rest.starts_with("<!")) { skip_past(">"); continue; }
    Tag tag;
    tag.closing = rest.starts_with("</");
    const std::size_t name_begin = pos + (tag.closing ? 2 : 1);
    if (name_begin >= text.size() || !is_name_start(text[name_begin])) {
      ++pos;
      continue;
    }
    std::size_t k = name_begin;
    while (k < text.size() && is_name_char(text[k])) ++k;
    tag.name = text.substr(name_begin, k - name_begin);
    // To the tag's '>', past quoted values.
    char quote = 0;
    for (; k < text.size(); ++k) {
      const char c = text[k];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>' || c == '<') {
        break;
      }
    }
    if (k >= text.size() || text[k] != '>') return tags;  // malformed: tinyxml2 judges
    tag.begin = pos;
    tag.end = k + 1;
    tag.line = line_at(pos);
    pos = tag.end;
    if (!tag.closing && text[k - 1] == '/') continue;
    tags.push_back(tag);
  }
  return tags;
}

// What a mend does at the first mismatch.
enum class Mend { kInsertClose, kRename, kDrop };

// True when tags[from..] balance against `stack` with no mend.
bool balances(const std::vector<Tag>& tags, std::size_t from, std::vector<std::string_view> stack) {
  for (std::size_t i = from; i < tags.size(); ++i) {
    if (!tags[i].closing) {
      stack.push_back(tags[i].name);
    } else if (!stack.empty() && stack.back() == tags[i].name) {
      stack.pop_back();
    } else {
      return false;
    }
  }
  return stack.empty();
}

// True when mend `m` at the mismatched tags[i] (with `stack` open before it) balances the file.
bool mend_balances(Mend m, const std::vector<Tag>& tags, std::size_t i, std::vector<std::string_view> stack) {
  switch (m) {
    case Mend::kInsertClose:  // closes the top, then tags[i] is met again
      if (stack.empty()) return false;
      stack.pop_back();
      return balances(tags, i, stack);
    case Mend::kRename:  // tags[i] closes the top
      if (stack.empty()) return false;
      stack.pop_back();
      return balances(tags, i + 1, stack);
    case Mend::kDrop:
      return balances(tags, i + 1, stack);
  }
  return false;
}

std::size_t newlines(std::string_view text, const Tag& t) {
  return static_cast<std::size_t>(std::count(text.begin() + static_cast<std::ptrdiff_t>(t.begin),
                                             text.begin() + static_cast<std::ptrdiff_t>(t.end), '\n'));
}

void blank(std::string& text, std::size_t begin, std::size_t end) {
  for (std::size_t k = begin; k < end; ++k)
    if (text[k] != '\n') text[k] = ' ';
}

}  // namespace

std::optional<TagMend> balance_closing_tags(std::string& text) {
  const std::vector<Tag> tags = scan_tags(text);
  std::vector<std::string_view> stack;
  std::size_t i = 0;
  for (; i < tags.size(); ++i) {
    if (!tags[i].closing) {
      stack.push_back(tags[i].name);
    } else if (!stack.empty() && stack.back() == tags[i].name) {
      stack.pop_back();
    } else {
      break;
    }
  }
  if (i == tags.size()) return std::nullopt;  // balanced, or elements left open (tinyxml2 says)

  std::vector<Mend> working;
  for (Mend m : {Mend::kInsertClose, Mend::kRename, Mend::kDrop})
    if (mend_balances(m, tags, i, stack)) working.push_back(m);
  if (working.size() != 1) return std::nullopt;  // none (more than one cannot balance: see the header)

  const Tag& bad = tags[i];
  const std::string closing = "</" + std::string(bad.name) + ">";
  const std::string top = stack.empty() ? std::string() : "</" + std::string(stack.back()) + ">";
  TagMend mend{bad.line, {}};
  switch (working.front()) {
    case Mend::kInsertClose:
      mend.what = "closing tag " + shown_name(top) + " missing before " + shown_name(closing) + ": inserted";
      text.insert(bad.begin, top);
      break;
    case Mend::kRename:
      mend.what = "closing tag " + shown_name(closing) + " does not match its element; read as " + shown_name(top);
      text.replace(bad.begin, bad.end - bad.begin, top + std::string(newlines(text, bad), '\n'));
      break;
    case Mend::kDrop:
      mend.what = "closing tag " + shown_name(closing) + " closes no open element; ignored";
      blank(text, bad.begin, bad.end);
      break;
  }
  return mend;
}

}  // namespace cg::scene
