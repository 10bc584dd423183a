#pragma once
// The invariants of engine/scene/scene.hpp that every loaded Scene keeps (fuzz_scene and
// fuzz_scene_file check them).
#include <cstddef>

#include "fuzz_check.hpp"
#include "scene/scene.hpp"

namespace cg::fuzz {

inline void check_scene(const cg::scene::Scene& scene) {
  CG_FUZZ_CHECK(!scene.groups.empty() && scene.groups[0].parent == -1);
  for (std::size_t i = 1; i < scene.groups.size(); ++i)
    CG_FUZZ_CHECK(scene.groups[i].parent >= 0 && static_cast<std::size_t>(scene.groups[i].parent) < i);
  for (const cg::scene::Group& g : scene.groups)
    for (const cg::scene::Model& m : g.models) {
      CG_FUZZ_CHECK(m.mesh < scene.meshes.size());
      CG_FUZZ_CHECK(m.texture == -1 || (m.texture >= 0 && static_cast<std::size_t>(m.texture) < scene.textures.size()));
    }
  const cg::scene::Camera& c = scene.camera;
  CG_FUZZ_CHECK(finite(c.position) && finite(c.look_at) && finite(c.up));
  CG_FUZZ_CHECK(c.fov_degrees > 0.0f && c.fov_degrees < 180.0f && c.near_plane > 0.0f && c.far_plane > c.near_plane);
  CG_FUZZ_CHECK(scene.window.width > 0 && scene.window.height > 0);
}

}  // namespace cg::fuzz
