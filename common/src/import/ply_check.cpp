// The structure of a PLY file, checked before assimp reads it: the header is text and parses, and the body
// holds exactly the elements the header promises (binary: every value and list within the file;
// text: every value a number, every list as long as its count), without allocating per element.
#include "ply_check.hpp"

#include <cstdio>
#include <cstring>
#include <string_view>
#include <vector>

#include "cg/text.hpp"
#include "import_parts.hpp"

namespace cg::import::detail {

namespace {

struct Property {
  int size = 0;        // bytes of the value (binary); for a list, of each item
  int count_size = 0;  // a list's count type in bytes; 0 for a scalar
  bool count_signed = false;
  bool item_signed = false;
  bool vertex_indices = false;  // a face's list of vertex indices: each must name a vertex
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

int type_size(std::string_view t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

// A binary list count, as the file stores it.
std::uint64_t read_count(const std::uint8_t* p, int size, bool is_signed, bool big_endian, bool& negative) {
  std::uint64_t v = 0;
  for (int i = 0; i < size; ++i) {
    const int byte = big_endian ? i : size - 1 - i;
    v = (v << 8) | p[byte];
  }
  negative = is_signed && size > 0 && (v >> (8 * size - 1)) != 0;
  return v;
}

enum class Encoding { kAscii, kLittle, kBig };

struct Header {
  Encoding encoding = Encoding::kAscii;
  std::vector<Element> elements;
  std::size_t body = 0;         // the body's first byte
  std::uint64_t vertices = 0;   // the vertex element's count
};

// Where the header ends: after a line that is exactly "end_header" (a CR before its newline
// allowed), within its first MiB.
std::size_t header_end(std::string_view all, const std::string& name) {
  for (std::size_t at = all.find("\nend_header"); at != std::string_view::npos && at < (1u << 20);
       at = all.find("\nend_header", at + 1)) {
    const std::size_t after = at + 11;
    if (after < all.size() && (all[after] == '\n' || (all[after] == '\r' && after + 1 < all.size() && all[after + 1] == '\n')))
      return at + 1;
  }
  fail(name, "PLY header has no end_header line");
}

// A "property ..." line's words, in element `element`; `bad` throws at the line.
template <typename Bad>
Property read_property(const std::vector<std::string_view>& w, const std::string& element, const Bad& bad) {
  Property p;
  if (w.size() == 5 && w[1] == "list") {
    p.count_size = type_size(w[2]);
    p.count_signed = w[2][0] != 'u';
    p.size = type_size(w[3]);
    p.item_signed = w[3][0] != 'u';
    p.vertex_indices = element == "face" && (w[4] == "vertex_indices" || w[4] == "vertex_index");
    if (p.vertex_indices && (w[3] == "float" || w[3] == "double" || w[3] == "float32" || w[3] == "float64"))
      bad("vertex indices must be integers");
    if (p.count_size == 0 || p.count_size == 8 || p.size == 0) bad("list property needs an integer count type and a value type");
  } else if (w.size() == 3) {
    p.size = type_size(w[1]);
    if (p.size == 0) bad("unknown property type " + quoted(w[1]));
  } else {
    bad("property needs a type and a name");
  }
  return p;
}

Header read_header(std::string_view all, const std::string& name) {
  if (all.substr(0, 3) != "ply" || all.size() < 4 || (all[3] != '\n' && all[3] != '\r'))
    fail(name, "not a PLY file (it does not start with \"ply\")");
  const std::size_t end = header_end(all, name);
  Header h;
  h.body = all.find('\n', end) + 1;
  bool have_format = false;
  std::size_t line_start = all.find('\n') + 1;
  int line_number = 1;
  while (line_start < end) {
    ++line_number;
    std::size_t line_end = all.find('\n', line_start);
    const std::string_view line = all.substr(line_start, line_end - line_start);
    line_start = line_end + 1;
    const std::vector<std::string_view> w = words(line);
    auto bad = [&](const std::string& why) { fail(name + ":" + std::to_string(line_number), why); };
    for (const char c : line)
      if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r') {
        char code[8];
        std::snprintf(code, sizeof code, "0x%02X", static_cast<unsigned char>(c));
        bad(std::string("the header holds the control byte ") + code + ": a PLY header is text (binary data before end_header?)");
      }
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      if (w.size() < 2) bad("format needs ascii, binary_little_endian or binary_big_endian");
      if (w[1] == "ascii") h.encoding = Encoding::kAscii;
      else if (w[1] == "binary_little_endian") h.encoding = Encoding::kLittle;
      else if (w[1] == "binary_big_endian") h.encoding = Encoding::kBig;
      else bad("unknown PLY format " + quoted(w[1]));
      have_format = true;
    } else if (w[0] == "element") {
      if (w.size() != 3) bad("element needs a name and a count");
      const auto count = parse_int(w[2]);
      if (!count || *count < 0) bad("element count " + quoted(w[2]) + " is not a count");
      h.elements.push_back({std::string(w[1]), static_cast<std::uint64_t>(*count), {}});
    } else if (w[0] == "property") {
      if (h.elements.empty()) bad("property before any element");
      h.elements.back().properties.push_back(read_property(w, h.elements.back().name, bad));
    } else {
      bad("unknown header line " + quoted(w[0]));
    }
  }
  if (!have_format) fail(name, "PLY header has no format line");
  for (const Element& e : h.elements)
    if (e.name == "vertex") h.vertices = e.count;
  return h;
}

void check_index(long long index, const Element& e, const Header& h, const std::string& name) {
  if (index < 0 || static_cast<std::uint64_t>(index) >= h.vertices)
    fail(name, "a " + e.name + " names vertex " + std::to_string(index) + ", out of range (the file has " +
                   std::to_string(h.vertices) + " vertices)");
}

// Text: every value a number; lists as long as their counts say. Tokens are walked in place.
void check_text_body(std::string_view all, const Header& h, const std::string& name) {
  std::size_t i = h.body;
  auto token = [&](std::string_view& t) {
    while (i < all.size() && std::isspace(static_cast<unsigned char>(all[i]))) ++i;
    std::size_t j = i;
    while (j < all.size() && !std::isspace(static_cast<unsigned char>(all[j]))) ++j;
    t = all.substr(i, j - i);
    i = j;
    return !t.empty();
  };
  for (const Element& e : h.elements) {
    // Each value takes two bytes at least ("0 "): a count beyond that is a lie.
    if (!e.properties.empty() && e.count > (all.size() - h.body) / (2 * e.properties.size()))
      fail(name, "element " + e.name + " claims " + std::to_string(e.count) + " entries, more than the file holds");
    for (std::uint64_t k = 0; k < e.count; ++k)
      for (const Property& p : e.properties) {
        std::string_view t;
        if (!token(t)) fail(name, "PLY file ends early in element " + e.name + " (truncated?)");
        std::uint64_t items = 1;
        if (p.count_size) {
          const auto n = parse_int(t);
          if (!n || *n < 0) fail(name, "list count " + quoted(t) + " in element " + e.name + " is not a count");
          items = static_cast<std::uint64_t>(*n);
          if (items > all.size()) fail(name, "a list in element " + e.name + " claims more values than the file holds");
          if (p.vertex_indices && items < 3) fail(name, "a face needs at least three vertices, one has " + std::to_string(items));
        } else if (!parse_double(t)) {
          fail(name, "value " + quoted(t) + " in element " + e.name + " is not a finite number");
        }
        if (!p.count_size) continue;
        for (std::uint64_t v = 0; v < items; ++v) {
          if (!token(t)) fail(name, "PLY file ends early in a list of element " + e.name + " (truncated?)");
          if (!parse_double(t)) fail(name, "value " + quoted(t) + " in element " + e.name + " is not a finite number");
          if (p.vertex_indices) {
            const auto index = parse_int(t);
            if (!index) fail(name, "vertex index " + quoted(t) + " in element " + e.name + " is not an integer");
            check_index(*index, e, h, name);
          }
        }
      }
  }
}

// Binary: walk the values without reading them, checking each step stays inside the file.
void check_binary_body(std::span<const std::uint8_t> bytes, const Header& h, const std::string& name) {
  const bool big_endian = h.encoding == Encoding::kBig;
  const std::uint64_t size = bytes.size();
  std::uint64_t at = h.body;
  for (const Element& e : h.elements) {
    std::uint64_t least = 0;
    for (const Property& p : e.properties) least += static_cast<std::uint64_t>(p.count_size ? p.count_size : p.size);
    if (least == 0 && e.count > 0) fail(name, "element " + e.name + " has entries but no properties");
    if (least > 0 && e.count > (size - at) / least)
      fail(name, "element " + e.name + " claims " + std::to_string(e.count) + " entries, more than the file holds (" +
                     std::to_string(size) + " bytes; truncated?)");
    for (std::uint64_t k = 0; k < e.count; ++k)
      for (const Property& p : e.properties) {
        if (!p.count_size) {
          if (size - at < static_cast<std::uint64_t>(p.size)) fail(name, "PLY file ends early in element " + e.name);
          at += static_cast<std::uint64_t>(p.size);
          continue;
        }
        if (size - at < static_cast<std::uint64_t>(p.count_size)) fail(name, "PLY file ends early in element " + e.name);
        bool negative = false;
        const std::uint64_t items = read_count(bytes.data() + at, p.count_size, p.count_signed, big_endian, negative);
        at += static_cast<std::uint64_t>(p.count_size);
        if (negative) fail(name, "a list in element " + e.name + " has a negative count");
        if (items > (size - at) / static_cast<std::uint64_t>(p.size))
          fail(name, "a list in element " + e.name + " claims more values than the file holds (truncated?)");
        if (p.vertex_indices && items < 3)
          fail(name, "a face needs at least three vertices, one has " + std::to_string(items));
        if (p.vertex_indices)
          for (std::uint64_t v = 0; v < items; ++v) {
            bool negative_index = false;
            const std::uint64_t raw = read_count(bytes.data() + at + v * static_cast<std::uint64_t>(p.size), p.size,
                                                 p.item_signed, big_endian, negative_index);
            check_index(negative_index ? -1 : static_cast<long long>(raw), e, h, name);
          }
        at += items * static_cast<std::uint64_t>(p.size);
      }
  }
}

}  // namespace

void check_ply(std::span<const std::uint8_t> bytes, const std::string& name) {
  const std::string_view all(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const Header header = read_header(all, name);
  if (header.encoding == Encoding::kAscii) check_text_body(all, header, name);
  else check_binary_body(bytes, header, name);
}

}  // namespace cg::import::detail
