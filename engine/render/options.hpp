#pragma once
// Drawing switches shared by the window (toggled by keys) and headless mode (set by flags).
#include <glm/glm.hpp>

namespace cg::render {

struct RenderOptions {
  bool wireframe = false;
  bool axes = false;     // red X, green Y, blue Z through the origin
  bool curves = false;   // every Catmull-Rom path as a white line loop
  bool cull_back_faces = true;
  bool lighting = true;  // only takes effect when the scene has lights
  bool textures = true;
  bool frustum_culling = true;  // skip models whose bounding sphere is outside the view frustum
  glm::vec3 background{0.0f};

  bool operator==(const RenderOptions&) const = default;
};

}  // namespace cg::render
