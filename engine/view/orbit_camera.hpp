#pragma once
// The explorer camera: it circles a target point at a distance, turned by yaw (about world Y)
// and pitch (kept inside (-89°, 89°) so the view never flips).
#include "scene/scene.hpp"

namespace cg::view {

class OrbitCamera {
 public:
  // Starts where `camera` is, looking at its look-at point.
  void reset(const scene::Camera& camera);
  void turn(float yaw_degrees, float pitch_degrees);
  // factor < 1 moves closer; the distance stays within [near*2, far/2] of the base camera.
  void zoom(float factor);
  scene::Camera camera() const;
  float distance() const { return distance_; }
  float pitch() const { return pitch_; }
  float yaw() const { return yaw_; }

 private:
  scene::Camera base_;
  float yaw_ = 0.0f, pitch_ = 0.0f, distance_ = 1.0f;
};

}  // namespace cg::view
