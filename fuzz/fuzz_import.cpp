// libFuzzer target: the importers of other tools' model files (cg::import::parse_model): glTF
// binary and JSON, PLY, STL and OBJ. The format is told by content (glTF's "glTF" magic or a
// leading '{', PLY's "ply"); anything else is tried as STL and as OBJ.
// Contract under test: parse_model either throws cg::UserError or returns parts that keep the
// invariants of cg/mesh.hpp (indexed, with normals), finite numbers, material and texture
// indices in range, and no more triangles than cg::import::kMaxTriangles.
#include <cstdint>
#include <cstring>
#include <span>

#include "cg/error.hpp"
#include "cg/import.hpp"
#include "fuzz_check.hpp"

namespace {

void check(const cg::import::Model& m) {
  CG_FUZZ_CHECK(!m.parts.empty());
  std::uint64_t triangles = 0;
  for (const cg::import::Part& p : m.parts) {
    cg::fuzz::check_mesh(p.mesh);
    CG_FUZZ_CHECK(p.mesh.indexed() && (p.mesh.attributes & cg::kNormal));
    CG_FUZZ_CHECK(p.material >= -1 && p.material < static_cast<int>(m.materials.size()));
    triangles += p.mesh.triangle_count();
  }
  CG_FUZZ_CHECK(triangles <= cg::import::kMaxTriangles);
  for (const cg::import::Material& mat : m.materials)
    CG_FUZZ_CHECK(mat.texture >= -1 && mat.texture < static_cast<int>(m.textures.size()));
  for (const cg::import::Texture& t : m.textures)
    if (t.file.empty())
      CG_FUZZ_CHECK(t.image.pixels.size() == static_cast<std::size_t>(t.image.width) * t.image.height * 4);
}

void run(std::span<const std::uint8_t> bytes, cg::import::Format format, const char* name) {
  try {
    check(cg::import::parse_model(bytes, format, name));
  } catch (const cg::UserError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  using cg::import::Format;
  std::size_t i = 0;
  while (i < size && (data[i] == ' ' || data[i] == '\n' || data[i] == '\r' || data[i] == '\t')) ++i;
  if (size >= 4 && std::memcmp(data, "glTF", 4) == 0) run(bytes, Format::kGlb, "fuzz.glb");
  else if (i < size && data[i] == '{') run(bytes, Format::kGltf, "fuzz.gltf");
  else if (size >= 3 && std::memcmp(data, "ply", 3) == 0) run(bytes, Format::kPly, "fuzz.ply");
  else {
    run(bytes, Format::kStl, "fuzz.stl");
    run(bytes, Format::kObj, "fuzz.obj");
  }
  return 0;
}
