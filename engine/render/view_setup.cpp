#include "render/view_setup.hpp"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

namespace cg::render {

ViewSetup view_from_camera(const scene::Camera& camera, int width, int height) {
  ViewSetup v;
  v.width = std::max(width, 1);
  v.height = std::max(height, 1);
  v.view = glm::lookAt(camera.position, camera.look_at, camera.up);
  const float aspect = static_cast<float>(v.width) / static_cast<float>(v.height);
  // The look-at point projects onto the viewport's centre, which for an even size is a pixel
  // boundary; a 1-pixel line lying exactly on it (the Y axis seen from any camera with up = +Y)
  // is dropped by llvmpipe's diamond-exit rule. A shift of 1/16 pixel moves every such line off
  // the boundary and changes nothing visible.
  const glm::vec3 nudge(0.125f / static_cast<float>(v.width), 0.125f / static_cast<float>(v.height), 0.0f);
  v.projection = glm::translate(glm::mat4(1.0f), nudge) *
                 glm::perspective(glm::radians(camera.fov_degrees), aspect, camera.near_plane,
                                  camera.far_plane);
  return v;
}

ViewSetup view_in_window(const scene::Camera& camera, int left, int top, int width, int height, int window_height) {
  ViewSetup v = view_from_camera(camera, width, height);
  v.x = left;
  v.y = window_height - top - v.height;
  return v;
}

}  // namespace cg::render
