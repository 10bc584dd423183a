// Reading model files of every form the toolchain knows, told by content (docs/formats.md).
#include <sys/stat.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>

#include "cg/bulk_memory.hpp"
#include "cg/model_io.hpp"
#include "model_text.hpp"

namespace cg {

namespace {

using model_text::field_float;
using model_text::kFormatVersion;
using model_text::kMagic;
using model_text::LineReader;
using model_text::parse_obj;
using model_text::split_fields;

struct Header {
  bool indexed = false;
  std::uint64_t vertices = 0;
  std::uint64_t triangles = 0;
  unsigned attributes = kPosition;
};

Header parse_header(const LineReader& r, std::string_view line) {
  Header h;
  bool have_layout = false, have_vertices = false, have_triangles = false;
  std::size_t i = kMagic.size();
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    std::string_view item = line.substr(i, j - i);
    i = j;
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string_view::npos) r.fail("header item " + quoted(item) + " is not key=value");
    std::string_view key = item.substr(0, eq), value = item.substr(eq + 1);
    if (key == "version") {
      auto v = parse_int(value);
      if (!v || *v != kFormatVersion)
        r.fail("unsupported format version " + quoted(value) + " (this reader knows version 1)");
    } else if (key == "layout") {
      if (value == "indexed") h.indexed = true;
      else if (value != "triangles") r.fail("layout must be triangles or indexed, got " + quoted(value));
      have_layout = true;
    } else if (key == "vertices" || key == "triangles") {
      auto v = parse_int(value);
      if (!v || *v < 0) r.fail(std::string(key) + " must be a count, got " + quoted(value));
      (key == "vertices" ? h.vertices : h.triangles) = static_cast<std::uint64_t>(*v);
      (key == "vertices" ? have_vertices : have_triangles) = true;
    } else if (key == "attributes") {
      h.attributes = 0;
      std::size_t a = 0;
      while (a <= value.size()) {
        auto b = value.find(',', a);
        if (b == std::string_view::npos) b = value.size();
        std::string_view name = value.substr(a, b - a);
        if (name == "position") h.attributes |= kPosition;
        else if (name == "normal") h.attributes |= kNormal;
        else if (name == "texcoord") h.attributes |= kTexCoord;
        else r.fail("unknown attribute " + quoted(name));
        a = b + 1;
      }
      if (!(h.attributes & kPosition)) r.fail("attributes must include position");
    }
    // Unknown keys are allowed: later versions may add information a reader can skip.
  }
  if (!have_layout || !have_vertices || !have_triangles)
    r.fail("header needs layout=, vertices= and triangles=");
  return h;
}

Mesh parse_cg3d(LineReader& r, std::string_view header_line, std::size_t text_size) {
  const Header h = parse_header(r, header_line);
  // Each vertex line takes at least 6 bytes ("0 0 0\n"), each index line 6: a count beyond what
  // the text can hold is a lie, refused before allocating.
  // (Both counts are checked before 3 x triangles is formed, which could wrap past 2^64.)
  if (h.vertices > text_size / 6 || h.triangles > text_size / 6)
    r.fail("header promises more data than the file holds (" + std::to_string(text_size) +
           " bytes): the file is truncated or the header is wrong");
  const std::uint64_t corner_count = h.triangles * 3;
  if (!h.indexed && h.vertices != corner_count)
    r.fail("layout=triangles needs vertices = 3 x triangles, header says " +
           std::to_string(h.vertices) + " and " + std::to_string(h.triangles));
  if (h.vertices > std::numeric_limits<std::uint32_t>::max())
    r.fail("more than 4294967295 vertices cannot be indexed");

  Mesh mesh;
  mesh.attributes = h.attributes;
  reserve_bulk(mesh.vertices, h.vertices);
  mesh.vertices.resize(h.vertices);
  const int expected = 3 + ((h.attributes & kNormal) ? 3 : 0) + ((h.attributes & kTexCoord) ? 2 : 0);
  std::string_view line, f[9];
  for (auto& v : mesh.vertices) {
    if (!r.next(line)) r.fail("file ends early: expected " + std::to_string(h.vertices) + " vertices");
    const int n = split_fields(line, f, 8);
    if (n != expected)
      r.fail("vertex line needs " + std::to_string(expected) + " numbers, has " +
             (n > 8 ? std::string("more") : std::to_string(n)));
    int k = 0;
    v.position = {field_float(r, f[0]), field_float(r, f[1]), field_float(r, f[2])};
    k = 3;
    if (h.attributes & kNormal) {
      v.normal = {field_float(r, f[k]), field_float(r, f[k + 1]), field_float(r, f[k + 2])};
      k += 3;
    }
    if (h.attributes & kTexCoord) v.uv = {field_float(r, f[k]), field_float(r, f[k + 1])};
  }
  if (h.indexed) {
    reserve_bulk(mesh.indices, corner_count);
    mesh.indices.resize(corner_count);
    for (std::uint64_t t = 0; t < h.triangles; ++t) {
      if (!r.next(line))
        r.fail("file ends early: expected " + std::to_string(h.triangles) + " triangles");
      if (split_fields(line, f, 3) != 3) r.fail("triangle line needs three vertex indices");
      for (int c = 0; c < 3; ++c) {
        auto idx = parse_int(f[c]);
        if (!idx) r.fail("expected a vertex index, got " + quoted(f[c]));
        if (*idx < 0 || static_cast<std::uint64_t>(*idx) >= h.vertices)
          r.fail("vertex index " + std::to_string(*idx) + " out of range (the file has " +
                 std::to_string(h.vertices) + " vertices)");
        mesh.indices[3 * t + c] = static_cast<std::uint32_t>(*idx);
      }
    }
  }
  if (r.next(line)) r.fail("unexpected data after the last " + std::string(h.indexed ? "triangle" : "vertex"));
  // An indexed file with no triangles draws nothing. Its vertices are dropped: a Mesh without
  // indices is a triangle list, and those vertices would otherwise be drawn as triangles.
  if (h.indexed && h.triangles == 0) mesh.vertices.clear();
  return mesh;
}

// Legacy: an optional first line with the vertex count, then `x y z` (or `x y z nx ny nz u v`)
// per line, three lines a triangle.
Mesh parse_legacy(LineReader& r, std::string_view first) {
  Mesh mesh;
  std::optional<long long> declared;
  std::string_view f[9];
  std::string_view line = first;
  bool have_line = true;
  if (split_fields(line, f, 8) == 1) {
    declared = parse_int(f[0]);
    if (!declared || *declared < 0)
      r.fail("expected a vertex count or \"x y z\", got " + quoted(trim(line)));
    have_line = r.next(line);
  }
  int width = 0;
  while (have_line) {
    const int n = split_fields(line, f, 8);
    if (n != 3 && n != 8)
      r.fail("expected \"x y z\" (or x y z nx ny nz u v), got " + quoted(trim(line)));
    if (width == 0) width = n;
    if (n != width) r.fail("every vertex line must have the same " + std::to_string(width) + " numbers");
    Vertex v;
    v.position = {field_float(r, f[0]), field_float(r, f[1]), field_float(r, f[2])};
    if (n == 8) {
      v.normal = {field_float(r, f[3]), field_float(r, f[4]), field_float(r, f[5])};
      v.uv = {field_float(r, f[6]), field_float(r, f[7])};
    }
    mesh.vertices.push_back(v);
    have_line = r.next(line);
  }
  mesh.attributes = width == 8 ? kAllAttributes : kPosition;
  if (declared && static_cast<std::size_t>(*declared) != mesh.vertices.size())
    r.fail("the first line says " + std::to_string(*declared) + " vertices, the file has " +
           std::to_string(mesh.vertices.size()));
  if (mesh.vertices.size() % 3 != 0)
    r.fail("vertex count " + std::to_string(mesh.vertices.size()) +
           " is not a multiple of 3 (three lines a triangle)");
  return mesh;
}

bool looks_like_obj(std::string_view line) {
  std::string_view t = trim(line);
  if (t.empty()) return false;
  if (t[0] == '#') return true;  // our own files start "#cg3d", checked before this
  auto sp = t.find_first_of(" \t");
  std::string_view key = t.substr(0, sp);
  for (std::string_view k : {"v", "vt", "vn", "f", "o", "g", "s", "mtllib", "usemtl"})
    if (key == k) return true;
  return false;
}

// Any form, told by its first line. `total_size` is the whole text's size in bytes.
Mesh parse_lines(LineReader& r, std::uint64_t total_size, const std::string& name) {
  r.skip_bom();
  std::string_view first;
  if (!r.next(first)) throw UserError(SourcePos{name, 0}, "model file is empty");
  const std::string_view t = trim(first);
  if (t.substr(0, kMagic.size()) == kMagic) return parse_cg3d(r, t, total_size);
  if (looks_like_obj(first)) return parse_obj(r, first);
  return parse_legacy(r, first);
}

}  // namespace

Mesh parse_model(std::string_view text, const std::string& name) {
  if (text.find('\0') != std::string_view::npos)
    throw UserError(SourcePos{name, 0}, "not a text model file (contains NUL bytes)");
  LineReader r(text, name);
  return parse_lines(r, text.size(), name);
}

Mesh read_model_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw UserError(SourcePos{path, 0}, std::string("cannot open: ") + std::strerror(errno));
  struct Closer {
    std::FILE* f;
    ~Closer() { std::fclose(f); }
  } closer{f};
  struct stat info {};
  if (fstat(fileno(f), &info) != 0 || S_ISDIR(info.st_mode))
    throw UserError(SourcePos{path, 0}, "cannot read (is it a folder?)");
  LineReader r(f, path);
  return parse_lines(r, static_cast<std::uint64_t>(info.st_size), path);
}

}  // namespace cg
