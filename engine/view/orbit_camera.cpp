#include "view/orbit_camera.hpp"

#include <algorithm>

namespace cg::view {

void OrbitCamera::reset(const scene::Camera& camera) {
  base_ = camera;
  const glm::vec3 offset = camera.position - camera.look_at;
  distance_ = std::max(glm::length(offset), 1e-4f);
  heading_ = heading_of(offset);
}

void OrbitCamera::turn(float yaw_degrees, float pitch_degrees) {
  heading_ = turned(heading_, yaw_degrees, pitch_degrees);
}

void OrbitCamera::zoom(float factor) {
  const float lo = base_.near_plane * 2.0f, hi = base_.far_plane * 0.5f;
  distance_ = std::clamp(distance_ * factor, lo, std::max(lo, hi));
}

scene::Camera OrbitCamera::camera() const {
  scene::Camera c = base_;
  c.position = base_.look_at + distance_ * direction_of(heading_);
  c.up = glm::vec3(0.0f, 1.0f, 0.0f);
  return c;
}

}  // namespace cg::view
