#include "scene/xml_repair.hpp"

#include <algorithm>

#include "scene/xml_names.hpp"

namespace cg::scene {

namespace {

using xml::is_name_char;
using xml::is_name_start;
using xml::is_space;

// The typographic quotes (UTF-8) a word processor puts in for " (“ ” „ ″ « ») and for ' (‘ ’).
struct Quote {
  std::size_t length = 0;  // 0: none
  char plain = '"';        // the plain quote it stands for
};

Quote typographic_quote(std::string_view s) {
  for (std::string_view q : {"\u201C", "\u201D", "\u201E", "\u2033", "\u00AB", "\u00BB"})
    if (s.starts_with(q)) return {q.size(), '"'};
  for (std::string_view q : {"\u2018", "\u2019"})
    if (s.starts_with(q)) return {q.size(), '\''};
  return {};
}

// Copies the input to the output, mending as it goes. `line_` always counts the newlines of the
// input consumed so far; since newlines are only ever copied, it is also the output's line.
class Repairer {
 public:
  explicit Repairer(std::string_view in) : in_(in) { out_.text.reserve(in.size() + 64); }

  RepairedXml run() {
    while (pos_ < in_.size()) {
      const std::size_t lt = in_.find('<', pos_);
      if (lt == std::string_view::npos) {
        copy(in_.size() - pos_);
        break;
      }
      copy(lt - pos_);
      const std::string_view rest = in_.substr(pos_);
      if (rest.starts_with("<!--")) {
        copy_through("-->");
      } else if (rest.starts_with("<![CDATA[")) {
        copy_through("]]>");
      } else if (rest.starts_with("<?")) {
        copy_through("?>");
      } else if (rest.starts_with("<!") || rest.starts_with("</")) {
        copy_through(">");
      } else if (rest.starts_with("<>")) {
        note(line_, "empty tag <> ignored");
        out_.text += "  ";
        pos_ += 2;
      } else if (rest.size() > 1 && is_name_start(rest[1])) {
        start_tag();
      } else {
        copy(1);  // a lone '<': tinyxml2 reports it
      }
    }
    return std::move(out_);
  }

 private:
  char at(std::size_t k) const { return k < in_.size() ? in_[k] : '\0'; }

  void copy(std::size_t n) {
    const std::string_view part = in_.substr(pos_, n);
    line_ += static_cast<int>(std::count(part.begin(), part.end(), '\n'));
    out_.text += part;
    pos_ += n;
  }

  // Copies up to and including `end`, or the rest of the input when it never comes.
  void copy_through(std::string_view end) {
    const std::size_t found = in_.find(end, pos_ + 1);
    copy(found == std::string_view::npos ? in_.size() - pos_ : found + end.size() - pos_);
  }

  void copy_spaces() {
    std::size_t n = 0;
    while (is_space(at(pos_ + n))) ++n;
    copy(n);
  }

  void note(int line, std::string what) { out_.repairs.push_back({line, std::move(what)}); }

  // The attribute values of one kind that one start tag had mended, listed for one note.
  struct MendedValues {
    std::string list;          // "name=value name=value", as written
    int line = 0;              // where the first was met
    std::size_t index = 0;     // where its note goes in the repairs (text order)
    std::size_t first_at = 0;  // where the first value began in the input

    void add(std::string_view name, std::string_view written, int at_line, std::size_t note_index, std::size_t at) {
      if (list.empty()) {
        line = at_line, index = note_index, first_at = at;
      } else {
        list.push_back(' ');
      }
      list.append(name).append("=").append(written);
    }
  };

  // From `<name` to the tag's `>`; returns early (leaving the rest to the main loop and then to
  // tinyxml2) at anything that is not an attribute.
  void start_tag() {
    std::size_t n = 1;
    while (is_name_char(at(pos_ + n))) ++n;
    copy(n);
    MendedValues unquoted, curly;
    while (attribute(unquoted, curly)) {
    }
    // Each list's note goes where its first value was met; the later-met list is inserted first,
    // so that the other's index still means what it meant when it was taken.
    struct Note {
      const MendedValues* values;
      const char* what;
    };
    Note notes[2] = {{&unquoted, "attribute values without quotes read as quoted: "},
                     {&curly, "typographic quotes around attribute values read as plain quotes: "}};
    if (notes[0].values->first_at < notes[1].values->first_at) std::swap(notes[0], notes[1]);
    for (const Note& note : notes)
      if (!note.values->list.empty())
        out_.repairs.insert(out_.repairs.begin() + static_cast<std::ptrdiff_t>(note.values->index),
                            {note.values->line, note.what + note.values->list});
  }

  // One attribute of a start tag, or a stray comma between two; false at the tag's end or at
  // anything that is not an attribute.
  bool attribute(MendedValues& unquoted, MendedValues& curly) {
    copy_spaces();
    const char c = at(pos_);
    if (c == '>' || (c == '/' && at(pos_ + 1) == '>') || c == '\0') return false;
    if (c == ',') {
      note(line_, "stray ',' between attributes ignored");
      out_.text += ' ';
      ++pos_;
      return true;
    }
    if (!is_name_start(c)) return false;
    const std::size_t name_begin = pos_;
    std::size_t len = 0;
    while (is_name_char(at(pos_ + len))) ++len;
    const std::string_view name = in_.substr(name_begin, len);
    copy(len);
    copy_spaces();
    if (at(pos_) != '=') return false;
    copy(1);
    copy_spaces();
    if (const Quote open = typographic_quote(in_.substr(pos_)); open.length > 0 && typographic_value(name, open, curly))
      return true;
    const char q = at(pos_);
    if (q == '"' || q == '\'') {
      const std::size_t close = in_.find(q, pos_ + 1);
      if (close == std::string_view::npos) return false;
      copy(close + 1 - pos_);
      return true;
    }
    return unquoted_value(name, unquoted);
  }

  // At a value without quotes: writes it quoted (trailing commas become spaces, each noted) and
  // records it in `unquoted`; false (nothing copied) where no quoting can hold it.
  bool unquoted_value(std::string_view name, MendedValues& unquoted) {
    std::size_t vlen = 0;
    for (;;) {
      const char v = at(pos_ + vlen);
      if (v == '\0' || is_space(v) || v == '>' || v == '<' || (v == '/' && at(pos_ + vlen + 1) == '>')) break;
      ++vlen;
    }
    std::string_view value = in_.substr(pos_, vlen);
    std::size_t commas = 0;
    while (!value.empty() && value.back() == ',') {
      value.remove_suffix(1);
      ++commas;
    }
    const bool has_double = value.find('"') != std::string_view::npos;
    if (value.empty() || (has_double && value.find('\'') != std::string_view::npos)) return false;
    const char wrap = has_double ? '\'' : '"';
    out_.text += wrap;
    out_.text += value;
    out_.text += wrap;
    unquoted.add(name, value, line_, out_.repairs.size(), pos_);
    pos_ += value.size();
    if (commas > 0) {
      note(line_, "stray ',' between attributes ignored");
      out_.text.append(commas, ' ');
      pos_ += commas;
    }
    return true;
  }

  // At a value that opens with the typographic quote `open`: when a quote of its kind (a
  // typographic one or the plain one it stands for) closes it before the line or the tag ends,
  // writes the value between them in plain quotes, records it in `curly` and returns true;
  // otherwise copies nothing and returns false (the value is then read as an unquoted one).
  bool typographic_value(std::string_view name, Quote open, MendedValues& curly) {
    const std::size_t begin = pos_ + open.length;
    std::size_t end = begin, close = 0;
    for (; end < in_.size(); ++end) {
      const char c = in_[end];
      if (c == '\n' || c == '<' || c == '>') return false;
      if (c == open.plain) {
        close = 1;
        break;
      }
      const Quote q = typographic_quote(in_.substr(end));
      if (q.length > 0 && q.plain == open.plain) {
        close = q.length;
        break;
      }
    }
    if (end >= in_.size()) return false;
    const std::string_view value = in_.substr(begin, end - begin);
    const char wrap = value.find('"') == std::string_view::npos ? '"' : '\'';
    if (value.find(wrap) != std::string_view::npos) return false;
    out_.text += wrap;
    out_.text += value;
    out_.text += wrap;
    curly.add(name, in_.substr(pos_, end + close - pos_), line_, out_.repairs.size(), pos_);
    pos_ = end + close;
    return true;
  }

  std::string_view in_;
  std::size_t pos_ = 0;
  int line_ = 1;
  RepairedXml out_;
};

}  // namespace

RepairedXml repair_xml(std::string_view text) { return Repairer(text).run(); }

}  // namespace cg::scene
