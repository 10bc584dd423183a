#include "view/fly_camera.hpp"

#include <algorithm>
#include <cmath>

namespace cg::view {

void FlyCamera::reset(const scene::Camera& camera) {
  base_ = camera;
  position_ = camera.position;
  glm::vec3 d = camera.look_at - camera.position;
  const float len = glm::length(d);
  d = len > 0.0f ? d / len : glm::vec3(0.0f, 0.0f, -1.0f);
  yaw_ = glm::degrees(std::atan2(d.x, d.z));
  pitch_ = std::clamp(glm::degrees(std::asin(std::clamp(d.y, -1.0f, 1.0f))), -89.0f, 89.0f);
  speed_ = std::max(len, 1e-3f) * 0.5f;
}

void FlyCamera::turn(float yaw_degrees, float pitch_degrees) {
  yaw_ = std::fmod(yaw_ + yaw_degrees, 360.0f);
  pitch_ = std::clamp(pitch_ + pitch_degrees, -89.0f, 89.0f);
}

glm::vec3 FlyCamera::forward() const {
  const float yaw = glm::radians(yaw_), pitch = glm::radians(pitch_);
  return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
}

void FlyCamera::move(float forward_amount, float right_amount, float up_amount, double seconds) {
  const glm::vec3 f = forward();
  const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0.0f, 1.0f, 0.0f)));
  const glm::vec3 step = forward_amount * f + right_amount * right + up_amount * glm::vec3(0, 1, 0);
  position_ += step * (speed_ * static_cast<float>(seconds));
}

void FlyCamera::scale_speed(float factor) { speed_ = std::clamp(speed_ * factor, 1e-4f, 1e6f); }

scene::Camera FlyCamera::camera() const {
  scene::Camera c = base_;
  c.position = position_;
  c.look_at = position_ + forward();
  c.up = glm::vec3(0.0f, 1.0f, 0.0f);
  return c;
}

}  // namespace cg::view
