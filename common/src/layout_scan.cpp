// The first pass over a model file in another group's layout: every line classified, runs of lines
// alike counted. Holds no numbers but the first two of each run, so its memory is a few runs.
#include "cg/text.hpp"
#include "layouts.hpp"

namespace cg::model_layouts {

namespace {

bool separator(char c) { return c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\r'; }

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// [sign] digits: what an index or a count is written as.
bool integer_syntax(std::string_view s) {
  std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i)
    if (!is_digit(s[i])) return false;
  return true;
}

// Only the characters a decimal number is made of, and a digit among them. The full grammar is
// checked when the number is read (pass two, with its line); this pass only has to see that the
// field can be nothing but a number.
bool number_syntax(std::string_view s) {
  bool digit = false;
  for (const char c : s) {
    if (is_digit(c)) digit = true;
    else if (c != '+' && c != '-' && c != '.' && c != 'e' && c != 'E') return false;
  }
  return digit;
}

Separator separator_of(std::string_view line) {
  if (line.find(';') != std::string_view::npos) return Separator::kSemicolon;
  if (line.find(',') != std::string_view::npos) return Separator::kComma;
  return Separator::kSpace;
}

}  // namespace

Fields::Fields(std::string_view line) : line_(line) {
  while (pos_ < line_.size() && separator(line_[pos_])) ++pos_;
  // "i" then a digit, a sign or a separator: "inf" stays a field, and is refused as a number.
  const auto index_mark = [&](std::size_t at) {
    return at + 1 < line_.size() &&
           (is_digit(line_[at + 1]) || line_[at + 1] == '-' || line_[at + 1] == '+' || separator(line_[at + 1]));
  };
  if (pos_ < line_.size() && (line_[pos_] == 'i' || line_[pos_] == 'I') && index_mark(pos_)) {
    i_prefix_ = true;
    ++pos_;
  }
}

bool Fields::next(std::string_view& field) {
  while (pos_ < line_.size() && separator(line_[pos_])) ++pos_;
  if (pos_ >= line_.size()) return false;
  std::size_t end = pos_;
  while (end < line_.size() && !separator(line_[end])) ++end;
  field = line_.substr(pos_, end - pos_);
  pos_ = end;
  return true;
}

Shape scan_shape(LineReader& r, std::string_view first) {
  Shape shape;
  std::string_view line = first;
  do {
    Fields fields(line);
    std::uint64_t width = 0;
    bool integers = true;
    std::array<std::optional<long long>, 2> head;
    std::string_view f;
    while (fields.next(f)) {
      if (!number_syntax(f)) r.fail("expected a finite number, got " + quoted(f));  // as every reader says it
      const bool integer = integer_syntax(f);
      integers = integers && integer;
      if (width < 2 && integer) head[width] = parse_int(f);
      ++width;
    }
    if (width == 0) r.fail("expected numbers, got " + quoted(trim(line)));
    if (shape.runs.empty() || shape.runs.back().width != width || shape.runs.back().i_prefix != fields.i_prefix()) {
      if (shape.runs.size() == kMaxRuns)
        r.fail("the lines change how many numbers they hold more than " + std::to_string(kMaxRuns) +
               " times: no layout this reader knows is written so");
      LineRun& run = shape.runs.emplace_back();
      run.first_line = r.line();
      run.width = width;
      run.i_prefix = fields.i_prefix();
      run.head = head;
      run.separator = separator_of(line);
    }
    LineRun& run = shape.runs.back();
    run.last_line = r.line();
    ++run.count;
    run.integer_tail = integers ? run.integer_tail + 1 : 0;
  } while (r.next(line));
  return shape;
}

}  // namespace cg::model_layouts
