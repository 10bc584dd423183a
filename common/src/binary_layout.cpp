// Headerless binary model files: little-endian 32-bit floats, three vertices a triangle, read only
// when the layout is named (nothing in such a file says how wide its vertices are).
#include "binary_layout.hpp"

#include <cmath>
#include <cstring>
#include <vector>

#include "cg/bulk_memory.hpp"
#include "cg/text.hpp"

namespace cg::model_layouts {

namespace {

float little_endian_float(const unsigned char* p) {
  std::uint32_t bits = static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
                       static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
  float value;  // memcpy, not std::bit_cast: the web module's libc++ 14 lacks it
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

}  // namespace

int binary_vertex_floats(std::string_view layout) {
  if (layout == kBinaryXyz) return 3;
  if (layout == kBinaryXyzNormalUv) return 8;
  return 0;
}

Mesh read_binary(const BinarySource& read, std::uint64_t size, const std::string& name, int floats) {
  const std::uint64_t vertex_bytes = 4 * static_cast<std::uint64_t>(floats), triangle_bytes = 3 * vertex_bytes;
  if (size == 0 || size % triangle_bytes != 0)
    throw UserError(SourcePos{name, 0}, "the file's " + grouped(size) + " bytes are not a whole number of triangles of " +
                                            std::to_string(vertex_bytes) + "-byte vertices (" +
                                            std::to_string(triangle_bytes) + " bytes a triangle)");
  Mesh mesh;
  mesh.attributes = floats == 8 ? kAllAttributes : kPosition;
  reserve_bulk(mesh.vertices, static_cast<std::size_t>(size / vertex_bytes));
  std::vector<unsigned char> block(static_cast<std::size_t>(vertex_bytes) * 4096);
  std::uint64_t done = 0;
  while (done < size) {
    const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(block.size(), size - done));
    if (read(block.data(), want) != want)
      throw UserError(SourcePos{name, 0}, "the file ended early (it changed while being read)");
    for (std::size_t at = 0; at < want; at += static_cast<std::size_t>(vertex_bytes)) {
      float v[8];
      for (int k = 0; k < floats; ++k) {
        v[k] = little_endian_float(block.data() + at + 4 * static_cast<std::size_t>(k));
        if (!std::isfinite(v[k]))
          throw UserError(SourcePos{name, 0}, "vertex " + grouped((done + at) / vertex_bytes) + " (byte " +
                                                  grouped(done + at + 4 * static_cast<std::uint64_t>(k)) +
                                                  ") holds a number that is not finite (NaN or infinity)");
      }
      Vertex& out = mesh.vertices.emplace_back();
      out.position = {v[0], v[1], v[2]};
      if (floats == 8) out.normal = {v[3], v[4], v[5]}, out.uv = {v[6], v[7]};
    }
    done += want;
  }
  return mesh;
}

}  // namespace cg::model_layouts
