// Reading model files of every form the toolchain knows, told by content (docs/formats.md).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <cmath>
#include <cstring>
#include <functional>
#include <optional>

#include "cg/bulk_memory.hpp"
#include "cg/model_io.hpp"
#include "binary_layout.hpp"
#include "layouts.hpp"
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

// Counts from a header are believed only as far as the data goes: room for the first
// kFirstReserve items is made at once, for the rest once that many lines have been read.
constexpr std::uint64_t kFirstReserve = std::uint64_t{1} << 20;

// Makes room for `adding` more items of `count` in all (never past `count`, so `v` is never
// grown by doubling: its memory stays the data's).
template <typename T>
void make_room(std::vector<T>& v, std::uint64_t count, std::size_t adding) {
  if (v.capacity() - v.size() >= adding) return;
  reserve_bulk(v, static_cast<std::size_t>(v.empty() ? std::max<std::uint64_t>(std::min(count, kFirstReserve), adding) : count));
}

Mesh parse_cg3d(LineReader& r, std::string_view header_line, std::uint64_t text_size) {
  const Header h = parse_header(r, header_line);
  const int expected = 3 + ((h.attributes & kNormal) ? 3 : 0) + ((h.attributes & kTexCoord) ? 2 : 0);
  // A vertex line takes at least two bytes a number ("0 0 0\n"), an index line six: counts
  // beyond what the text can hold are a lie, refused before anything is allocated. (Each count is
  // checked alone first, so that the sums and 3 x triangles below cannot wrap.)
  const std::uint64_t vertex_line = 2 * static_cast<std::uint64_t>(expected);
  if (h.vertices > text_size / vertex_line || h.triangles > text_size / 6 ||
      h.vertices * vertex_line + (h.indexed ? h.triangles * 6 : 0) > text_size)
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
  std::string_view line, f[9];
  for (std::uint64_t k = 0; k < h.vertices; ++k) {
    if (!r.next(line)) r.fail("file ends early: expected " + std::to_string(h.vertices) + " vertices");
    const int n = split_fields(line, f, 8);
    if (n != expected)
      r.fail("vertex line needs " + std::to_string(expected) + " numbers, has " +
             (n > 8 ? std::string("more") : std::to_string(n)));
    make_room(mesh.vertices, h.vertices, 1);
    Vertex& v = mesh.vertices.emplace_back();
    v.position = {field_float(r, f[0]), field_float(r, f[1]), field_float(r, f[2])};
    int c = 3;
    if (h.attributes & kNormal) {
      v.normal = {field_float(r, f[c]), field_float(r, f[c + 1]), field_float(r, f[c + 2])};
      c += 3;
    }
    if (h.attributes & kTexCoord) v.uv = {field_float(r, f[c]), field_float(r, f[c + 1])};
  }
  if (h.indexed) {
    for (std::uint64_t t = 0; t < h.triangles; ++t) {
      if (!r.next(line))
        r.fail("file ends early: expected " + std::to_string(h.triangles) + " triangles");
      if (split_fields(line, f, 3) != 3) r.fail("triangle line needs three vertex indices");
      std::uint32_t corner[3];
      for (int c = 0; c < 3; ++c) {
        auto idx = parse_int(f[c]);
        if (!idx) r.fail("expected a vertex index, got " + quoted(f[c]));
        if (*idx < 0 || static_cast<std::uint64_t>(*idx) >= h.vertices)
          r.fail("vertex index " + std::to_string(*idx) + " out of range (the file has " +
                 std::to_string(h.vertices) + " vertices)");
        corner[c] = static_cast<std::uint32_t>(*idx);
      }
      make_room(mesh.indices, corner_count, 3);
      for (const std::uint32_t c : corner) mesh.indices.push_back(c);
    }
  }
  if (r.next(line)) r.fail("unexpected data after the last " + std::string(h.indexed ? "triangle" : "vertex"));
  // An indexed file with no triangles draws nothing. Its vertices are dropped: a Mesh without
  // indices is a triangle list, and those vertices would otherwise be drawn as triangles.
  if (h.indexed && h.triangles == 0) mesh.vertices.clear();
  return mesh;
}

std::string unknown_layout_message(std::string_view layout) {
  std::string names;
  for (const model_layouts::LayoutName& n : model_layouts::layout_names()) names += (names.empty() ? "" : ", ") + std::string(n.name);
  return "unknown model layout " + quoted(layout) + "; the layouts are " + names +
         " (an indexed one may end in -0based or -1based)";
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

// True when `first` is a "#" comment and the first line after the comments starts with a number:
// another group's layout with a comment on top, not OBJ. Reads on from `first` in `r` (`first` is
// not used once `r` has moved: a streaming reader's lines live in its buffer).
bool comments_before_numbers(LineReader& r, std::string_view first) {
  std::string_view line = trim(first);
  while (!line.empty() && line[0] == '#') {
    if (!r.next(line)) return false;
    line = trim(line);
  }
  const char c = line.empty() ? ' ' : line[0];
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

// Where the lines come from: each call gives a reader at the file's first byte (a layout of
// another group's is read twice: once to fit it, once to parse it).
using OpenReader = std::function<LineReader&()>;

// How many of the mesh's triangles turn their front (counter-clockwise) side away from the
// normals the file gives their corners, of those that have an area and normals.
struct Winding {
  std::size_t against = 0;
  std::size_t judged = 0;
};
Winding winding_against_normals(const Mesh& mesh) {
  Winding w;
  if (!(mesh.attributes & kNormal)) return w;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vertex &a = mesh.corner(t, 0), &b = mesh.corner(t, 1), &c = mesh.corner(t, 2);
    const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
    const float d = glm::dot(face, a.normal + b.normal + c.normal);
    if (!(d != 0.0f) || !std::isfinite(d)) continue;
    ++w.judged;
    if (d < 0.0f) ++w.against;
  }
  return w;
}

// What the note adds when more than half the triangles wind against their normals; else nothing.
std::string winding_warning(const Mesh& mesh) {
  const Winding w = winding_against_normals(mesh);
  if (w.judged == 0 || 2 * w.against <= w.judged) return {};
  return "; " + grouped(w.against) + " of its " + grouped(w.judged) +
         " triangles wind clockwise seen from the side their normals face, so culling hides them "
         "(the file's corners run the other way round from OpenGL's front faces)";
}

std::string reading_note(const std::string& name, const model_layouts::Plan& plan, const Mesh& mesh) {
  std::string counts = grouped(mesh.vertices.size()) + (mesh.vertices.size() == 1 ? " vertex" : " vertices");
  if (mesh.indexed())
    counts += ", " + grouped(mesh.triangle_count()) + (mesh.triangle_count() == 1 ? " triangle" : " triangles") +
              ", indices counted from " + std::to_string(plan.base);
  std::string note = "read " + shown_path(name) + " as \"" + model_layouts::describe(plan) + "\" (" + counts + ")";
  return note + winding_warning(mesh);
}

// False when `read` took a block of normals and one of them is not of unit length (within 1 %).
bool unit_normal_block(const std::pair<model_layouts::Plan, Mesh>& read) {
  if (!read.first.normal_block) return true;
  return std::all_of(read.second.vertices.begin(), read.second.vertices.end(),
                     [](const Vertex& v) { return std::abs(glm::length(v.normal) - 1.0f) <= 0.01f; });
}

// A file in another group's layout (layouts.hpp): scanned, fitted, then parsed as the one layout
// that fits. Two that fit the same bytes are refused, naming both.
ModelReading read_other_layout(const OpenReader& open, const std::string& name,
                               const std::optional<model_layouts::LayoutChoice>& choice, std::string_view layout) {
  namespace ml = model_layouts;
  std::vector<ml::Plan> plans;
  ml::Miss miss;
  {
    LineReader& r = open();  // from the start again: the caller's reader is replaced
    r.skip_bom();
    r.skip_comments();
    std::string_view line;
    r.next(line);
    plans = ml::fit_layouts(ml::scan_shape(r, line), choice, miss);
  }
  if (plans.empty()) {
    const std::string reason = miss.reason.empty() ? "its lines are not laid out as any layout this reader knows" : miss.reason;
    if (choice) throw UserError(SourcePos{name, miss.line}, "not in layout " + quoted(layout) + ": " + reason);
    throw UserError(SourcePos{name, miss.line},
                    "not ours, not OBJ, and no other layout fits: " + reason + " (docs/formats.md lists the layouts)");
  }
  std::vector<std::pair<ml::Plan, Mesh>> read;
  std::optional<UserError> first_error;
  for (ml::Plan& plan : plans) {
    try {
      LineReader& r = open();
      r.skip_bom();
      r.skip_comments();
      Mesh mesh = ml::read_layout(r, plan);
      read.emplace_back(plan, std::move(mesh));
    } catch (const UserError& e) {
      if (plans.size() == 1) throw;
      if (!first_error) first_error = e;
    }
  }
  if (read.empty()) throw *first_error;
  // Lines read as a block of normals that are not unit vectors were something else (index triples,
  // most likely): where another reading fits, that one is meant.
  if (read.size() > 1 && std::any_of(read.begin(), read.end(), [](const auto& r) { return unit_normal_block(r); }))
    std::erase_if(read, [](const auto& r) { return !unit_normal_block(r); });
  if (read.size() > 1) {
    std::string list;
    for (const auto& [plan, mesh] : read)
      list += (list.empty() ? "" : "; ") + std::string("\"") + ml::describe(plan) + "\" (layout=\"" + ml::name_of(plan) + "\")";
    throw UserError(SourcePos{name, 0}, "the file reads as " + std::to_string(read.size()) +
                                            " layouts: " + list + ". Name one: <model file=\"...\" layout=\"NAME\"/> or engine --model-layout NAME");
  }
  ModelReading out{std::move(read.front().second), {}};
  out.note = reading_note(name, read.front().first, out.mesh);
  return out;
}

// Any form: ours (#cg3d header) and OBJ by their first line (where it is a "#" comment, by the
// first line after the comments), everything else by the whole file's shape (layouts.hpp).
// `layout` is a name from model_layout_names(), or empty.
// `total_size` (the whole text's bytes) is known once `open` has been called.
ModelReading parse_lines(const OpenReader& open, const std::uint64_t& total_size, const std::string& name,
                         std::string_view layout) {
  LineReader& r = open();
  r.skip_bom();
  std::string_view first;
  if (!r.next(first)) throw UserError(SourcePos{name, 0}, "model file is empty");
  const std::string_view t = trim(first);
  if (t.substr(0, kMagic.size()) == kMagic) return {parse_cg3d(r, t, total_size), {}};
  if (layout == "ours") r.fail("layout \"ours\" needs the #cg3d header on the first line");
  if (layout == "obj" || (layout.empty() && looks_like_obj(first))) {
    if (layout == "obj" || t[0] != '#') return {parse_obj(r, first), {}};
    // A comment first: OBJ unless numbers follow the comments. Either way `r` has read on.
    if (!comments_before_numbers(r, first)) {
      LineReader& again = open();
      again.skip_bom();
      again.next(first);
      return {parse_obj(again, first), {}};
    }
  }
  std::optional<model_layouts::LayoutChoice> choice;
  if (!layout.empty()) {
    choice = model_layouts::choice_for_name(layout);
    if (!choice) throw UserError(SourcePos{name, 0}, unknown_layout_message(layout));
  }
  return read_other_layout(open, name, choice, layout);
}

// A binary file read as the layout named: the note says so, as for text layouts.
ModelReading binary_reading(Mesh mesh, const std::string& name, std::string_view layout) {
  ModelReading out{std::move(mesh), {}};
  out.note = "read " + shown_path(name) + " as \"" + std::string(layout) + "\" (" + grouped(out.mesh.vertices.size()) +
             " vertices)" + winding_warning(out.mesh);
  return out;
}

}  // namespace

std::string model_layout_help(std::string_view indent) {
  std::string out;
  for (const model_layouts::LayoutName& n : model_layouts::layout_names())
    out += std::string(indent) + std::string(n.name) + std::string(n.name.size() < 16 ? 16 - n.name.size() : 1, ' ') +
           std::string(n.meaning) + "\n";
  return out;
}

std::optional<std::string> model_layout_error(std::string_view layout) {
  if (layout == "ours" || layout == "obj" || model_layouts::choice_for_name(layout) ||
      model_layouts::binary_vertex_floats(layout) > 0)
    return std::nullopt;
  return unknown_layout_message(layout);
}

ModelReading parse_model_as(std::string_view text, const std::string& name, std::string_view layout) {
  if (const int floats = model_layouts::binary_vertex_floats(layout)) {
    std::size_t at = 0;
    const model_layouts::BinarySource read = [&](void* out, std::size_t n) {
      n = std::min(n, text.size() - at);
      std::memcpy(out, text.data() + at, n);
      at += n;
      return n;
    };
    return binary_reading(model_layouts::read_binary(read, text.size(), name, floats), name, layout);
  }
  if (text.find('\0') != std::string_view::npos) throw UserError(SourcePos{name, 0}, std::string(model_text::kBinaryRefused));
  std::optional<LineReader> reader;
  const std::uint64_t size = text.size();
  return parse_lines([&]() -> LineReader& { return reader.emplace(text, name); }, size, name, layout);
}

ModelReading read_model_file_as(const std::string& path, std::string_view layout, std::size_t block_bytes) {
  if (const int floats = model_layouts::binary_vertex_floats(layout)) {
    InputFile file(path, "model file");
    const model_layouts::BinarySource read = [&](void* out, std::size_t n) { return file.read(out, n); };
    return binary_reading(model_layouts::read_binary(read, file.size(), path, floats), path, layout);
  }
  std::optional<InputFile> file;
  std::optional<LineReader> reader;
  std::uint64_t size = 0;
  const OpenReader open = [&]() -> LineReader& {
    reader.reset();
    file.emplace(path, "model file");
    size = file->size();
    return reader.emplace(*file, path, block_bytes);
  };
  return parse_lines(open, size, path, layout);
}

Mesh parse_model(std::string_view text, const std::string& name) { return parse_model_as(text, name, {}).mesh; }

Mesh read_model_file(const std::string& path, std::size_t block_bytes) {
  return read_model_file_as(path, {}, block_bytes).mesh;
}

}  // namespace cg
