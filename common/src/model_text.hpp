#pragma once
// Internal to cg_common's model readers: line splitting shared by the .3d and OBJ parsers.
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "cg/error.hpp"
#include "cg/input_file.hpp"
#include "cg/mesh.hpp"
#include "cg/text.hpp"

namespace cg::model_text {

inline constexpr std::string_view kMagic = "#cg3d";
inline constexpr int kFormatVersion = 1;
// No line of a model file is longer: the layout that writes every number on one line holds about
// 1.6 million numbers of 10 characters in it (half a million positions; the staff scenes' teapot
// takes 1.1 MiB). A longer one means the file is something else, and reading on would hold it all in
// memory.
inline constexpr std::size_t kMaxLineBytes = std::size_t{16} << 20;

// What a file with NUL bytes is told when no layout is named: binary, and a headerless binary file
// of floats cannot be told, because nothing in it says whether a vertex takes 12 bytes (x y z) or
// 32 (x y z nx ny nz u v); binary_layout.hpp reads either when it is named.
inline constexpr std::string_view kBinaryRefused =
    "not a text model file (contains NUL bytes). A binary file without a header may hold 12-byte vertices (x y z "
    "floats) or 32-byte ones (x y z nx ny nz u v), and nothing in it says which: name its layout, "
    "layout=\"binary-xyz\" or layout=\"binary-xyz-normal-uv\" (engine --model-layout NAME)";

// Splits text into lines, tracking the line number. Reads either text already in memory or a file
// in blocks of `block` bytes (so reading a model never holds its whole text: peak memory stays
// near the mesh's). A line returned by next() stays valid until the following call.
class LineReader {
 public:
  LineReader(std::string_view text, const std::string& name) : name_(name) {
    data_ = text.data();
    size_ = text.size();
  }
  LineReader(InputFile& file, const std::string& name, std::size_t block)
      : name_(name), file_(&file), block_(block > 0 ? block : 1) {
    refill();
  }

  // Next line that is not blank (nor, once skip_comments() is called, a "#" comment); false at
  // end of text.
  bool next(std::string_view& line) {
    while (take_line(line)) {
      ++line_;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      const std::string_view t = trim(line);
      if (!t.empty() && !(skip_comments_ && t[0] == '#')) return true;
    }
    return false;
  }
  // From now on, lines whose first character (after blanks) is '#' are passed over as blank
  // ones: for the layouts of other groups, where such a line is a comment, never data.
  void skip_comments() { skip_comments_ = true; }
  // Skips a UTF-8 byte-order mark at the very start (reading on until three bytes are there: a
  // block may be smaller than the mark).
  void skip_bom() {
    while (size_ - pos_ < 3 && refill()) {
    }
    if (size_ - pos_ >= 3 && std::memcmp(data_ + pos_, "\xEF\xBB\xBF", 3) == 0) pos_ += 3;
  }
  int line() const { return line_; }
  SourcePos here() const { return SourcePos{name_, line_}; }
  [[noreturn]] void fail(const std::string& what) const { throw UserError(here(), what); }

 private:
  // A line ends at "\n", "\r\n", or a lone "\r" (old Mac OS files: without it a whole
  // CR-only file read as one line).
  bool take_line(std::string_view& line) {
    for (;;) {
      const char* begin = data_ + pos_;
      const std::size_t available = size_ - pos_;
      const auto* nl = static_cast<const char*>(std::memchr(begin, '\n', available));
      const std::size_t until = nl ? static_cast<std::size_t>(nl - begin) : available;
      const auto* cr = static_cast<const char*>(std::memchr(begin, '\r', until));
      std::size_t length = 0, skip = 0;  // the line's bytes, and its line break's
      if (cr && cr + 1 < begin + available) {  // what follows the '\r' is known
        length = static_cast<std::size_t>(cr - begin);
        skip = cr + 1 == nl ? 2 : 1;
      } else if (!cr && nl) {
        length = until;
        skip = 1;
      }
      if (skip > 0) {
        if (length > kMaxLineBytes) too_long();
        line = std::string_view(begin, length);
        pos_ += length + skip;
        return true;
      }
      // No whole line break yet (a '\r' last may be half of "\r\n"): read on.
      if (available > kMaxLineBytes) too_long();
      if (!refill()) {
        if (size_ == pos_) return false;
        line = std::string_view(data_ + pos_, size_ - pos_);  // last line, no newline
        pos_ = size_;
        return true;
      }
    }
  }

  // (The same in memory and streaming, so both read every file alike.)
  [[noreturn]] void too_long() const {
    throw UserError(SourcePos{name_, line_ + 1}, "a line longer than " + human_bytes(kMaxLineBytes) + ": not a model file");
  }

  // Streaming only: keeps the unread rest, reads the next block after it. False at end of file.
  bool refill() {
    if (!file_) return false;
    const std::size_t rest = size_ - pos_;
    if (pos_ > 0 && rest > 0) std::memmove(buffer_.data(), buffer_.data() + pos_, rest);
    pos_ = 0;
    size_ = rest;
    if (buffer_.size() < rest + block_) buffer_.resize(rest + block_);
    const std::size_t got = file_->read(buffer_.data() + rest, block_);
    if (std::memchr(buffer_.data() + rest, '\0', got))
      throw UserError(SourcePos{name_, 0}, std::string(kBinaryRefused));
    size_ += got;
    data_ = buffer_.data();
    return got > 0;
  }

  const std::string& name_;
  InputFile* file_ = nullptr;
  std::size_t block_ = 0;
  std::vector<char> buffer_;
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t pos_ = 0;
  int line_ = 0;
  bool skip_comments_ = false;
};

// Fields separated by spaces, tabs or commas.
inline int split_fields(std::string_view line, std::string_view* fields, int max_fields) {
  int n = 0;
  std::size_t i = 0;
  auto sep = [](char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r'; };
  while (i < line.size()) {
    while (i < line.size() && sep(line[i])) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && !sep(line[j])) ++j;
    if (n == max_fields) return max_fields + 1;
    fields[n++] = line.substr(i, j - i);
    i = j;
  }
  return n;
}

inline float field_float(const LineReader& r, std::string_view s) {
  auto v = parse_float(s);
  if (!v) r.fail("expected a finite number, got " + quoted(s));
  return *v;
}

// Parses a Wavefront OBJ whose first non-blank line is `first` (obj_read.cpp).
Mesh parse_obj(LineReader& r, std::string_view first);

}  // namespace cg::model_text
