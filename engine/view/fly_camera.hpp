#pragma once
// The free-fly camera: a position and a heading (yaw about world Y, pitch within ±89°).
// Movement is in scene units per second, so it is the same at any frame rate.
#include <glm/glm.hpp>

#include "scene/scene.hpp"
#include "view/heading.hpp"

namespace cg::view {

class FlyCamera {
 public:
  // Starts at `camera`'s position looking where it looks; speed scales with its distance to
  // the look-at point so both tiny and huge scenes are usable.
  void reset(const scene::Camera& camera);
  void turn(float yaw_degrees, float pitch_degrees);
  // Moves by `seconds` at the current speed along the heading: forward (+1/-1), right, up.
  void move(float forward, float right, float up, double seconds);
  void scale_speed(float factor);
  scene::Camera camera() const;
  glm::vec3 position() const { return position_; }
  glm::vec3 forward() const;
  float speed() const { return speed_; }

 private:
  scene::Camera base_;
  glm::vec3 position_{0.0f};
  Heading heading_;  // where the camera looks
  float speed_ = 1.0f;  // units per second
};

}  // namespace cg::view
