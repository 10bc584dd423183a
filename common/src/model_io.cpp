#include "cg/model_io.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cstdint>
#include <future>
#include <thread>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "cg/error.hpp"
#include "cg/output_file.hpp"
#include "cg/text.hpp"
#include "cg/text_buffer.hpp"

namespace cg {

namespace {

constexpr std::string_view kMagic = "#cg3d";
constexpr int kFormatVersion = 1;

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && iequals(s.substr(s.size() - suffix.size()), suffix);
}

std::string attribute_list(unsigned attributes) {
  std::string out = "position";
  if (attributes & kNormal) out += ",normal";
  if (attributes & kTexCoord) out += ",texcoord";
  return out;
}

template <typename Sink>
void put_vertex(Sink& out, const Vertex& v, unsigned attributes) {
  out.put_float(v.position.x), out.put(' '), out.put_float(v.position.y), out.put(' ');
  out.put_float(v.position.z);
  if (attributes & kNormal) {
    out.put(' '), out.put_float(v.normal.x), out.put(' '), out.put_float(v.normal.y);
    out.put(' '), out.put_float(v.normal.z);
  }
  if (attributes & kTexCoord) {
    out.put(' '), out.put_float(v.uv.x), out.put(' '), out.put_float(v.uv.y);
  }
  out.put('\n');
}

// Formats items [0, count) with format(sink, begin, end) and writes them in order. Large runs are
// cut into chunks formatted two at a time, one on another thread, into small buffers: the text
// is the same as sequential formatting, in about half the time on two cores, and memory stays at
// two chunks.
template <typename Format>
void write_formatted(OutputFile& out, std::size_t count, Format format) {
  constexpr std::size_t kChunk = 16384;
  if (count < 2 * kChunk || std::thread::hardware_concurrency() < 2) {
    format(out, 0, count);
    return;
  }
  TextBuffer mine, theirs;
  for (std::size_t begin = 0; begin < count; begin += 2 * kChunk) {
    const std::size_t middle = std::min(begin + kChunk, count), end = std::min(begin + 2 * kChunk, count);
    theirs.clear();
    std::future<void> other;
    if (middle < end)
      other = std::async(std::launch::async, [&] { format(theirs, middle, end); });
    mine.clear();
    format(mine, begin, middle);
    out.put(mine.view());
    if (other.valid()) {
      other.get();
      out.put(theirs.view());
    }
  }
}

// Writes the header and the data. A triangle list is written straight from the mesh's corners
// (indexed or not), so no expanded copy of the mesh is ever held in memory.
void write_cg3d(OutputFile& out, const Mesh& mesh, bool indexed) {
  const std::size_t corners = mesh.triangle_count() * 3;
  out.put(kMagic);
  out.put(" version="), out.put_uint(kFormatVersion);
  out.put(indexed ? " layout=indexed" : " layout=triangles");
  out.put(" vertices="), out.put_uint(indexed ? mesh.vertices.size() : corners);
  out.put(" triangles="), out.put_uint(mesh.triangle_count());
  out.put(" attributes="), out.put(attribute_list(mesh.attributes));
  out.put('\n');
  if (!indexed) {
    write_formatted(out, corners, [&](auto& sink, std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k)
        put_vertex(sink, mesh.corner(k / 3, static_cast<int>(k % 3)), mesh.attributes);
    });
    return;
  }
  write_formatted(out, mesh.vertices.size(), [&](auto& sink, std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) put_vertex(sink, mesh.vertices[k], mesh.attributes);
  });
  write_formatted(out, mesh.triangle_count(), [&](auto& sink, std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t) {
      const std::uint32_t* i = &mesh.indices[3 * t];
      sink.put_uint(i[0]), sink.put(' '), sink.put_uint(i[1]), sink.put(' '), sink.put_uint(i[2]), sink.put('\n');
    }
  });
}

void write_obj(OutputFile& out, const Mesh& mesh) {
  out.put("# written by the cg toolchain generator\n");
  for (const Vertex& v : mesh.vertices) {
    out.put("v "), out.put_float(v.position.x), out.put(' '), out.put_float(v.position.y);
    out.put(' '), out.put_float(v.position.z), out.put('\n');
  }
  const bool uv = mesh.attributes & kTexCoord, normal = mesh.attributes & kNormal;
  if (uv)
    for (const Vertex& v : mesh.vertices) {
      out.put("vt "), out.put_float(v.uv.x), out.put(' '), out.put_float(v.uv.y), out.put('\n');
    }
  if (normal)
    for (const Vertex& v : mesh.vertices) {
      out.put("vn "), out.put_float(v.normal.x), out.put(' '), out.put_float(v.normal.y);
      out.put(' '), out.put_float(v.normal.z), out.put('\n');
    }
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    out.put('f');
    for (int c = 0; c < 3; ++c) {
      const std::uint64_t i = (mesh.indexed() ? mesh.indices[3 * t + c] : 3 * t + c) + 1;
      out.put(' '), out.put_uint(i);
      if (uv || normal) {
        out.put('/');
        if (uv) out.put_uint(i);
        if (normal) out.put('/'), out.put_uint(i);
      }
    }
    out.put('\n');
  }
}

// ---- reading -------------------------------------------------------------------------------

// Splits text into lines, tracking the line number. Reads either text already in memory or a file
// in blocks (so reading a model never holds its whole text: peak memory stays near the mesh's).
// A line returned by next() stays valid until the following call.
class LineReader {
 public:
  LineReader(std::string_view text, const std::string& name) : name_(name) {
    data_ = text.data();
    size_ = text.size();
  }
  LineReader(std::FILE* file, const std::string& name) : name_(name), file_(file) { refill(); }

  // Next line that is not blank; false at end of text.
  bool next(std::string_view& line) {
    while (take_line(line)) {
      ++line_;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      if (!trim(line).empty()) return true;
    }
    return false;
  }
  // Skips a UTF-8 byte-order mark at the very start.
  void skip_bom() {
    if (size_ - pos_ >= 3 && std::memcmp(data_ + pos_, "\xEF\xBB\xBF", 3) == 0) pos_ += 3;
  }
  int line() const { return line_; }
  SourcePos here() const { return SourcePos{name_, line_}; }
  [[noreturn]] void fail(const std::string& what) const { throw UserError(here(), what); }

 private:
  static constexpr std::size_t kBlock = std::size_t{1} << 20;

  bool take_line(std::string_view& line) {
    for (;;) {
      const char* begin = data_ + pos_;
      const std::size_t available = size_ - pos_;
      if (const void* nl = std::memchr(begin, '\n', available)) {
        const auto length = static_cast<std::size_t>(static_cast<const char*>(nl) - begin);
        line = std::string_view(begin, length);
        pos_ += length + 1;
        return true;
      }
      if (!refill()) {
        if (size_ == pos_) return false;
        line = std::string_view(data_ + pos_, size_ - pos_);  // last line, no newline
        pos_ = size_;
        return true;
      }
    }
  }

  // Streaming only: keeps the unread rest, reads the next block after it. False at end of file.
  bool refill() {
    if (!file_) return false;
    const std::size_t rest = size_ - pos_;
    if (pos_ > 0 && rest > 0) std::memmove(buffer_.data(), buffer_.data() + pos_, rest);
    pos_ = 0;
    size_ = rest;
    if (buffer_.size() < rest + kBlock) buffer_.resize(rest + kBlock);
    const std::size_t got = std::fread(buffer_.data() + rest, 1, kBlock, file_);
    if (std::memchr(buffer_.data() + rest, '\0', got))
      throw UserError(SourcePos{name_, 0}, "not a text model file (contains NUL bytes)");
    size_ += got;
    data_ = buffer_.data();
    if (got == 0 && std::ferror(file_)) throw UserError(SourcePos{name_, 0}, "cannot read (is it a folder?)");
    return got > 0;
  }

  const std::string& name_;
  std::FILE* file_ = nullptr;
  std::vector<char> buffer_;
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t pos_ = 0;
  int line_ = 0;
};

// Fields separated by spaces, tabs or commas.
int split_fields(std::string_view line, std::string_view* fields, int max_fields) {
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

float field_float(const LineReader& r, std::string_view s) {
  auto v = parse_float(s);
  if (!v) r.fail("expected a finite number, got " + quoted(s));
  return *v;
}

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

// Wavefront OBJ: v, vt, vn, f (polygons are fanned into triangles; negative indices count back).
Mesh parse_obj(LineReader& r, std::string_view first) {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::map<std::array<long long, 3>, std::uint32_t> corner_ids;
  Mesh mesh;
  mesh.attributes = kPosition;
  bool any_uv = false, any_normal = false;
  std::string_view line = first;
  std::vector<std::uint32_t> face;
  auto resolve = [&](std::string_view s, std::size_t count, const char* what) -> long long {
    auto v = parse_int(s);
    if (!v || *v == 0) r.fail(std::string("bad ") + what + " index " + quoted(s));
    long long i = *v > 0 ? *v - 1 : static_cast<long long>(count) + *v;
    if (i < 0 || i >= static_cast<long long>(count))
      r.fail(std::string(what) + " index " + std::to_string(*v) + " out of range (" +
             std::to_string(count) + " defined)");
    return i;
  };
  do {
    std::string_view t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::string_view f[9];
    auto sp = t.find_first_of(" \t");
    std::string_view key = t.substr(0, sp);
    std::string_view rest = sp == std::string_view::npos ? std::string_view{} : t.substr(sp + 1);
    if (key == "v" || key == "vn" || key == "vt") {
      const int n = split_fields(rest, f, 4);
      const int need = key == "vt" ? 2 : 3;
      if (n < need) r.fail(std::string(key) + " needs " + std::to_string(need) + " numbers");
      if (key == "v") positions.push_back({field_float(r, f[0]), field_float(r, f[1]), field_float(r, f[2])});
      else if (key == "vn") normals.push_back({field_float(r, f[0]), field_float(r, f[1]), field_float(r, f[2])});
      else uvs.push_back({field_float(r, f[0]), field_float(r, f[1])});
    } else if (key == "f") {
      face.clear();
      std::size_t i = 0;
      while (i < rest.size()) {
        while (i < rest.size() && (rest[i] == ' ' || rest[i] == '\t')) ++i;
        if (i >= rest.size()) break;
        std::size_t j = rest.find_first_of(" \t", i);
        if (j == std::string_view::npos) j = rest.size();
        std::string_view corner = rest.substr(i, j - i);
        i = j;
        std::array<long long, 3> id{-1, -1, -1};
        std::string_view parts[3];
        int np = 0;
        std::size_t a = 0;
        while (np < 3) {
          auto b = corner.find('/', a);
          parts[np++] = corner.substr(a, b == std::string_view::npos ? std::string_view::npos : b - a);
          if (b == std::string_view::npos) break;
          a = b + 1;
        }
        id[0] = resolve(parts[0], positions.size(), "position");
        if (np > 1 && !parts[1].empty()) id[1] = resolve(parts[1], uvs.size(), "texture coordinate");
        if (np > 2 && !parts[2].empty()) id[2] = resolve(parts[2], normals.size(), "normal");
        auto [it, inserted] = corner_ids.try_emplace(id, static_cast<std::uint32_t>(mesh.vertices.size()));
        if (inserted) {
          Vertex v;
          v.position = positions[id[0]];
          if (id[1] >= 0) v.uv = uvs[id[1]], any_uv = true;
          if (id[2] >= 0) v.normal = normals[id[2]], any_normal = true;
          mesh.vertices.push_back(v);
        }
        face.push_back(it->second);
      }
      if (face.size() < 3) r.fail("a face needs at least three corners");
      for (std::size_t k = 1; k + 1 < face.size(); ++k)
        mesh.indices.insert(mesh.indices.end(), {face[0], face[k], face[k + 1]});
    }
    // o, g, s, usemtl, mtllib, l, p: not geometry this toolchain draws; skipped.
  } while (r.next(line));
  if (mesh.indices.empty()) r.fail("OBJ file has no faces");
  if (any_normal) mesh.attributes |= kNormal;
  if (any_uv) mesh.attributes |= kTexCoord;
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

}  // namespace

ModelFormat format_for_path(std::string_view path, bool indexed) {
  if (ends_with(path, ".obj")) return ModelFormat::kObj;
  if (indexed || ends_with(path, ".indexed")) return ModelFormat::kIndexed;
  return ModelFormat::kTriangles;
}

std::uint64_t write_model_file(const std::string& path, const Mesh& mesh, ModelFormat format) {
  OutputFile out(path);
  switch (format) {
    case ModelFormat::kTriangles:
      write_cg3d(out, mesh, false);
      break;
    case ModelFormat::kIndexed:
      // (Not `indexed ? mesh : weld(mesh)`: that conditional would copy the mesh.)
      if (mesh.indexed()) write_cg3d(out, mesh, true);
      else write_cg3d(out, weld_identical(mesh), true);
      break;
    case ModelFormat::kObj:
      write_obj(out, mesh);
      break;
  }
  const auto bytes = out.bytes_written();
  out.commit();
  return bytes;
}

namespace {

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
