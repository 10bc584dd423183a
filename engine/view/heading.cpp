#include "view/heading.hpp"

#include <algorithm>
#include <cmath>

namespace cg::view {

Heading heading_of(const glm::vec3& direction) {
  const float len = glm::length(direction);
  if (!(len > 0.0f)) return {};
  const glm::vec3 d = direction / len;
  return {glm::degrees(std::atan2(d.x, d.z)),
          std::clamp(glm::degrees(std::asin(std::clamp(d.y, -1.0f, 1.0f))), -kMaxPitch, kMaxPitch)};
}

glm::vec3 direction_of(const Heading& h) {
  const float yaw = glm::radians(h.yaw), pitch = glm::radians(h.pitch);
  return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
}

Heading turned(const Heading& h, float yaw_degrees, float pitch_degrees) {
  return {std::fmod(h.yaw + yaw_degrees, 360.0f), std::clamp(h.pitch + pitch_degrees, -kMaxPitch, kMaxPitch)};
}

}  // namespace cg::view
