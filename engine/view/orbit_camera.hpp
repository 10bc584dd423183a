#pragma once
// The explorer camera: it circles a target point at a distance, turned by yaw (about world Y)
// and pitch (kept inside (-89°, 89°) so the view never flips).
#include "scene/scene.hpp"
#include "view/heading.hpp"

namespace cg::view {

class OrbitCamera {
 public:
  // Starts where `camera` is, looking at its look-at point.
  void reset(const scene::Camera& camera);
  void turn(float yaw_degrees, float pitch_degrees);
  // factor < 1 moves closer; the distance stays within [near*2, far/2] of the base camera.
  void zoom(float factor);
  scene::Camera camera() const;
  // Moves the point circled to `target`, keeping the distance and the heading: the eye moves by
  // as much as the target does (the follow camera).
  void set_target(const glm::vec3& target) { base_.look_at = target; }
  glm::vec3 target() const { return base_.look_at; }
  float distance() const { return distance_; }
  float pitch() const { return heading_.pitch; }
  float yaw() const { return heading_.yaw; }

 private:
  scene::Camera base_;
  Heading heading_;  // from the look-at point towards the eye
  float distance_ = 1.0f;
};

}  // namespace cg::view
