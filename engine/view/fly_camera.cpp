#include "view/fly_camera.hpp"

#include <algorithm>

namespace cg::view {

void FlyCamera::reset(const scene::Camera& camera) {
  base_ = camera;
  position_ = camera.position;
  const glm::vec3 d = camera.look_at - camera.position;
  heading_ = glm::length(d) > 0.0f ? heading_of(d) : Heading{180.0f, 0.0f};  // default: along -Z
  speed_ = std::max(glm::length(d), 1e-3f) * 0.5f;
}

void FlyCamera::turn(float yaw_degrees, float pitch_degrees) {
  heading_ = turned(heading_, yaw_degrees, pitch_degrees);
}

glm::vec3 FlyCamera::forward() const { return direction_of(heading_); }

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
