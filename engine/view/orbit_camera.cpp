#include "view/orbit_camera.hpp"

#include <algorithm>
#include <cmath>

namespace cg::view {

namespace {
constexpr float kMaxPitch = 89.0f;
}

void OrbitCamera::reset(const scene::Camera& camera) {
  base_ = camera;
  const glm::vec3 offset = camera.position - camera.look_at;
  distance_ = std::max(glm::length(offset), 1e-4f);
  yaw_ = glm::degrees(std::atan2(offset.x, offset.z));
  pitch_ = std::clamp(glm::degrees(std::asin(std::clamp(offset.y / distance_, -1.0f, 1.0f))),
                      -kMaxPitch, kMaxPitch);
}

void OrbitCamera::turn(float yaw_degrees, float pitch_degrees) {
  yaw_ = std::fmod(yaw_ + yaw_degrees, 360.0f);
  pitch_ = std::clamp(pitch_ + pitch_degrees, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::zoom(float factor) {
  const float lo = base_.near_plane * 2.0f, hi = base_.far_plane * 0.5f;
  distance_ = std::clamp(distance_ * factor, lo, std::max(lo, hi));
}

scene::Camera OrbitCamera::camera() const {
  scene::Camera c = base_;
  const float yaw = glm::radians(yaw_), pitch = glm::radians(pitch_);
  const glm::vec3 dir(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  c.position = base_.look_at + distance_ * dir;
  c.up = glm::vec3(0.0f, 1.0f, 0.0f);
  return c;
}

}  // namespace cg::view
