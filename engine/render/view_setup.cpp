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
  v.projection = glm::perspective(glm::radians(camera.fov_degrees), aspect, camera.near_plane,
                                  camera.far_plane);
  return v;
}

}  // namespace cg::render
