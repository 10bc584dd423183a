#pragma once
// Directions as yaw (degrees about world +Y, 0 looking along +Z, 90 along +X) and pitch (degrees
// above the XZ plane), the two angles both cameras turn by. Pitch stays within ±kMaxPitch so
// the view never flips over the pole.
#include <glm/glm.hpp>

namespace cg::view {

inline constexpr float kMaxPitch = 89.0f;

struct Heading {
  float yaw = 0.0f;
  float pitch = 0.0f;
};

// The heading of a non-zero direction (a zero one gives yaw 0, pitch 0).
Heading heading_of(const glm::vec3& direction);
// The unit direction of a heading.
glm::vec3 direction_of(const Heading& heading);
// `heading` turned by the given degrees, yaw wrapped into (-360, 360), pitch clamped.
Heading turned(const Heading& heading, float yaw_degrees, float pitch_degrees);

}  // namespace cg::view
