#pragma once
// What the renderer needs to know about where it looks from: matrices and the viewport.
#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace cg::render {

// The viewport is [x, x + width) x [y, y + height) in GL's window coordinates (rows bottom-up):
// the renderer draws and clears only there, so a window can give the view part of itself.
struct ViewSetup {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  int width = 1;
  int height = 1;
  int x = 0;
  int y = 0;
};

// The scene camera's matrices for a viewport of width x height pixels at the framebuffer's
// lower-left corner; the camera's field of view is vertical, over the viewport's own aspect.
ViewSetup view_from_camera(const scene::Camera& camera, int width, int height);

// The same for the window rectangle at (left, top) of width x height pixels (top-left origin) in
// a window `window_height` pixels tall.
ViewSetup view_in_window(const scene::Camera& camera, int left, int top, int width, int height, int window_height);

}  // namespace cg::render
