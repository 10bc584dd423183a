// libFuzzer target: model files through the file path: cg::read_model_file's block reader (at a
// block size chosen from the input, 1 byte up to the default), then every writer and back.
// Contract under test:
//  - reading a file accepts exactly what cg::parse_model accepts of the same bytes, and gives the
//    same mesh, whatever the block size (lines and numbers split across blocks included);
//  - an accepted mesh keeps the invariants of cg/mesh.hpp, with finite numbers;
//  - written as a triangle list, indexed, or OBJ (through cg::OutputFile), it reads back with the
//    same triangles, corner by corner, bit for bit.
#include <cstdint>
#include <string>
#include <string_view>

#include "cg/error.hpp"
#include "cg/model_io.hpp"
#include "fuzz_check.hpp"
#include "fuzz_files.hpp"

namespace {

// 1..97 bytes for most inputs, the reader's default for every fourth size.
std::size_t block_for(std::size_t size) {
  if (size % 4 == 0) return cg::kModelReadBlock;
  return 1 + (static_cast<std::uint32_t>(size) * 2654435761u >> 7) % 97;
}

bool same_corners(const cg::Mesh& a, const cg::Mesh& b, unsigned attributes) {
  if (a.triangle_count() != b.triangle_count()) return false;
  for (std::size_t t = 0; t < a.triangle_count(); ++t)
    for (int c = 0; c < 3; ++c) {
      const cg::Vertex &x = a.corner(t, c), &y = b.corner(t, c);
      if (x.position != y.position) return false;
      if ((attributes & cg::kNormal) && x.normal != y.normal) return false;
      if ((attributes & cg::kTexCoord) && x.uv != y.uv) return false;
    }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = cg::fuzz::write_input(data, size, "in.3d");
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  bool memory_ok = true, file_ok = true;
  cg::Mesh from_memory, from_file;
  try {
    from_memory = cg::parse_model(text, path);
  } catch (const cg::UserError&) {
    memory_ok = false;
  }
  try {
    from_file = cg::read_model_file(path, block_for(size));
  } catch (const cg::UserError&) {
    file_ok = false;
  }
  CG_FUZZ_CHECK(memory_ok == file_ok);
  if (!file_ok) return 0;
  CG_FUZZ_CHECK(from_file.vertices == from_memory.vertices && from_file.indices == from_memory.indices);
  CG_FUZZ_CHECK(from_file.attributes == from_memory.attributes);
  cg::fuzz::check_mesh(from_file);

  for (const auto& [name, format] : {std::pair{"out.3d", cg::ModelFormat::kTriangles},
                                     std::pair{"out.3d.indexed", cg::ModelFormat::kIndexed},
                                     std::pair{"out.obj", cg::ModelFormat::kObj}}) {
    if (format == cg::ModelFormat::kObj && from_file.triangle_count() == 0) continue;  // OBJ needs a face
    const std::string out = cg::fuzz::scratch_folder() + "/" + name;
    cg::write_model_file(out, from_file, format);
    const cg::Mesh back = cg::read_model_file(out, block_for(size + 1));
    CG_FUZZ_CHECK(same_corners(from_file, back, from_file.attributes));
  }
  return 0;
}
