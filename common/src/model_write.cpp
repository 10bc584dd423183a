// Writing model files: the project's .3d forms and Wavefront OBJ (docs/formats.md).
#include <algorithm>
#include <cstdint>
#include <future>
#include <thread>

#include "cg/gltf_mesh_file.hpp"
#include "cg/model_io.hpp"
#include "cg/output_file.hpp"
#include "cg/text.hpp"
#include "cg/text_buffer.hpp"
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
