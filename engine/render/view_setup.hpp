#pragma once
// What the renderer needs to know about where it looks from: matrices and the viewport.
#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace cg::render {

struct ViewSetup {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  int width = 1;
  int height = 1;
};

// The scene camera's matrices for a viewport of width x height pixels.
ViewSetup view_from_camera(const scene::Camera& camera, int width, int height);

}  // namespace cg::render
