// libFuzzer target: the scene loader, all dialects, without reading model or texture files.
// Contract under test: cg::scene::parse_scene either throws cg::UserError or returns a Scene
// with the invariants of engine/scene/scene.hpp. Anything else escaping is a finding.
// The scene is anchored in CG_FUZZ_ASSET_DIR, where the asset names of the seeds exist.
#include <cstdint>
#include <string>

#include "cg/error.hpp"
#include "fuzz_check.hpp"
#include "scene/scene.hpp"

namespace {

void check_scene(const cg::scene::Scene& scene) {
  CG_FUZZ_CHECK(!scene.groups.empty() && scene.groups[0].parent == -1);
  for (std::size_t i = 1; i < scene.groups.size(); ++i)
    CG_FUZZ_CHECK(scene.groups[i].parent >= 0 && static_cast<std::size_t>(scene.groups[i].parent) < i);
  for (const cg::scene::Group& g : scene.groups)
    for (const cg::scene::Model& m : g.models) {
      CG_FUZZ_CHECK(m.mesh < scene.meshes.size());
      CG_FUZZ_CHECK(m.texture == -1 || (m.texture >= 0 && static_cast<std::size_t>(m.texture) < scene.textures.size()));
    }
  const cg::scene::Camera& c = scene.camera;
  CG_FUZZ_CHECK(cg::fuzz::finite(c.position) && cg::fuzz::finite(c.look_at) && cg::fuzz::finite(c.up));
  CG_FUZZ_CHECK(c.fov_degrees > 0.0f && c.fov_degrees < 180.0f && c.near_plane > 0.0f && c.far_plane > c.near_plane);
  CG_FUZZ_CHECK(scene.window.width > 0 && scene.window.height > 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check_scene(cg::scene::parse_scene(text, CG_FUZZ_ASSET_DIR "/fuzz.xml",
                                       cg::scene::LoadOptions{.read_assets = false}));
  } catch (const cg::UserError&) {
  }
  return 0;
}
