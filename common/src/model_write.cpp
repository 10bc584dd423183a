// Writing model files: the project's .3d forms and Wavefront OBJ (docs/formats.md).
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "cg/float_text.hpp"
#include "cg/gltf_mesh_file.hpp"
#include "cg/model_io.hpp"
#include "cg/output_file.hpp"
#include "cg/text.hpp"
#include "chunked_text.hpp"
#include "model_text.hpp"

namespace cg {

namespace {

using model_text::kFormatVersion;
using model_text::kMagic;

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && iequals(s.substr(s.size() - suffix.size()), suffix);
}

std::string attribute_list(unsigned attributes) {
  std::string out = "position";
  if (attributes & kNormal) out += ",normal";
  if (attributes & kTexCoord) out += ",texcoord";
  return out;
}

// Per-item text writers for write_chunked: each writes at `p` and returns the new end.
char* put_uint(char* p, std::uint64_t value) { return std::to_chars(p, p + 20, value).ptr; }

char* put_floats(char* p, const float* values, int n) {
  for (int k = 0; k < n; ++k) {
    if (k) *p++ = ' ';
    p = format_float(p, values[k]);
  }
  return p;
}

constexpr std::size_t kMaxVertexBytes = 8 * (kMaxFloatChars + 1) + 1;
constexpr std::size_t kMaxIndexBytes = 3 * 21 + 1;

// Writes vertex lines into one chunk of text. A number bit-identical to the one in the same place
// on the previous line, or (for a normal) to the position's, is not formatted again: its text is
// copied from where it was written. Grid rows share their y and v, and a unit sphere's normal is
// its position, so on the primitives this skips a third to a half of the formatting. The text is
// exactly what formatting every number would write.
class VertexWriter {
 public:
  explicit VertexWriter(unsigned attributes) : attributes_(attributes) {}

  char* put(char* p, const Vertex& v) {
    p = number(p, v.position.x, 0, nullptr), *p++ = ' ';
    p = number(p, v.position.y, 1, nullptr), *p++ = ' ';
    p = number(p, v.position.z, 2, nullptr);
    if (attributes_ & kNormal) {
      *p++ = ' ', p = number(p, v.normal.x, 3, &seen_[0]);
      *p++ = ' ', p = number(p, v.normal.y, 4, &seen_[1]);
      *p++ = ' ', p = number(p, v.normal.z, 5, &seen_[2]);
    }
    if (attributes_ & kTexCoord) {
      *p++ = ' ', p = number(p, v.uv.x, 6, nullptr);
      *p++ = ' ', p = number(p, v.uv.y, 7, nullptr);
    }
    *p++ = '\n';
    return p;
  }

 private:
  struct Seen {
    std::uint32_t bits = 0;
    const char* text = nullptr;  // earlier in the same chunk; null before the first number
    std::uint32_t length = 0;
  };

  char* number(char* p, float x, int place, const Seen* also) {
    std::uint32_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    Seen& seen = seen_[place];
    const Seen* same = seen.text && seen.bits == bits ? &seen : also && also->text && also->bits == bits ? also : nullptr;
    if (same) {
      // A float's text is at most 15 characters; the 16 bytes may overlap (a normal copied from
      // the position just before it), hence memmove.
      std::memmove(p, same->text, 16);
      seen = *same;
      return p + same->length;
    }
    char* end = format_float(p, x);
    seen = {bits, p, static_cast<std::uint32_t>(end - p)};
    return end;
  }

  unsigned attributes_;
  Seen seen_[8];
};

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
  const unsigned attributes = mesh.attributes;
  if (!indexed) {
    write_chunked(out, corners, kMaxVertexBytes, [&](char* p, std::size_t begin, std::size_t end) {
      VertexWriter writer(attributes);
      for (std::size_t k = begin; k < end; ++k) p = writer.put(p, mesh.corner(k / 3, static_cast<int>(k % 3)));
      return p;
    });
    return;
  }
  write_chunked(out, mesh.vertices.size(), kMaxVertexBytes, [&](char* p, std::size_t begin, std::size_t end) {
    VertexWriter writer(attributes);
    for (std::size_t k = begin; k < end; ++k) p = writer.put(p, mesh.vertices[k]);
    return p;
  });
  write_chunked(out, mesh.triangle_count(), kMaxIndexBytes, [&](char* p, std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t) {
      const std::uint32_t* i = &mesh.indices[3 * t];
      p = put_uint(p, i[0]), *p++ = ' ', p = put_uint(p, i[1]), *p++ = ' ', p = put_uint(p, i[2]), *p++ = '\n';
    }
    return p;
  });
}

void write_obj(OutputFile& out, const Mesh& mesh) {
  out.put("# written by the cg toolchain generator\n");
  const std::size_t n = mesh.vertices.size();
  // One line per vertex: `tag`, then `floats` numbers starting at first(vertex).
  auto lines = [&](const char* tag, int floats, const float* (*first)(const Vertex&)) {
    write_chunked(out, n, 3 + 3 * (kMaxFloatChars + 1) + 1, [&, tag, floats, first](char* p, std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k) {
        for (const char* c = tag; *c; ++c) *p++ = *c;
        p = put_floats(p, first(mesh.vertices[k]), floats);
        *p++ = '\n';
      }
      return p;
    });
  };
  lines("v ", 3, [](const Vertex& v) { return &v.position.x; });
  const bool uv = mesh.attributes & kTexCoord, normal = mesh.attributes & kNormal;
  if (uv) lines("vt ", 2, [](const Vertex& v) { return &v.uv.x; });
  if (normal) lines("vn ", 3, [](const Vertex& v) { return &v.normal.x; });
  write_chunked(out, mesh.triangle_count(), 1 + 3 * (1 + 3 * 21) + 1, [&](char* p, std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t) {
      *p++ = 'f';
      for (int c = 0; c < 3; ++c) {
        const std::uint64_t i = (mesh.indexed() ? mesh.indices[3 * t + c] : 3 * t + c) + 1;
        *p++ = ' ', p = put_uint(p, i);
        if (uv || normal) {
          *p++ = '/';
          if (uv) p = put_uint(p, i);
          if (normal) *p++ = '/', p = put_uint(p, i);
        }
      }
      *p++ = '\n';
    }
    return p;
  });
}

}  // namespace

ModelFormat format_for_path(std::string_view path, bool indexed) {
  if (ends_with(path, ".obj")) return ModelFormat::kObj;
  if (ends_with(path, ".glb") || ends_with(path, ".gltf")) return ModelFormat::kGltf;
  if (indexed || ends_with(path, ".indexed")) return ModelFormat::kIndexed;
  return ModelFormat::kTriangles;
}

std::uint64_t write_model_file(const std::string& path, const Mesh& mesh, ModelFormat format) {
  if (format == ModelFormat::kGltf) return gltf::write_mesh_file(path, mesh);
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
    case ModelFormat::kGltf:
      break;  // written above, by its own writer
  }
  const auto bytes = out.bytes_written();
  out.commit();
  return bytes;
}

}  // namespace cg
