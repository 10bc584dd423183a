#pragma once
// The contract of cg::import's readers, checked by fuzz_import and fuzz_obj_mtl: a model that was
// read has parts keeping the invariants of cg/mesh.hpp (indexed, with normals), finite numbers,
// material and texture indices in range, and no more triangles than cg::import::kMaxTriangles.
#include <cstdint>

#include "cg/import.hpp"
#include "fuzz_check.hpp"

namespace cg::fuzz {

inline void check_imported(const cg::import::Model& m) {
  CG_FUZZ_CHECK(!m.parts.empty());
  std::uint64_t triangles = 0;
  for (const cg::import::Part& p : m.parts) {
    check_mesh(p.mesh);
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

}  // namespace cg::fuzz
