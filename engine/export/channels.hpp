#pragma once
// Animation channels for the timed transforms of a scene, sampled through anim::transform_matrix
// (the engine's own evaluation), so that a glTF player shows at time t what the engine shows at t
// (docs/formats.md, "Animation"):
//  - a timed rotate: rotation keys every quarter lap, LINEAR. A player's slerp between two keys
//    of one fixed axis turns at constant speed, as the engine does, so the keys are exact.
//  - a Catmull-Rom translate: translation keys at every control point, CUBICSPLINE, with the
//    curve's velocity as both tangents. Each segment of the engine's curve is that cubic, so the
//    keys are exact; should the engine's curve ever not be (checked on every export), the
//    channel is resampled LINEAR until it is within tolerance.
//  - an aligned translate also rotates: rotation keys, LINEAR, placed adaptively over one lap
//    until a slerp between neighbours stays within the angle tolerance of the engine's frame.
// Each channel covers [0, cycle]: its lap's keys repeated, the last key at `cycle` itself.
// Every channel's error is measured against the engine at points between its keys, with the key
// times and values rounded to float as a player reads them.
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/scene.hpp"

namespace cg::gltf_export {

struct Channel {
  enum class Path { kTranslation, kRotation };
  enum class Interpolation { kLinear, kCubicSpline };
  Path path = Path::kTranslation;
  Interpolation interpolation = Interpolation::kLinear;
  std::vector<float> times;   // strictly increasing, from 0 to the cycle
  // kTranslation: 3 floats a key; kRotation: 4 (x, y, z, w; unit, consecutive keys in the same
  // hemisphere). kCubicSpline: three such values a key: in-tangent, value, out-tangent.
  std::vector<float> values;
  // The largest distance between the channel and the engine at the measured points: in the
  // node's units (translation) or degrees (rotation).
  double error = 0.0;
  double size = 0.0;  // translation: the path's extent (its bounding box diagonal)
};

struct SamplingOptions {
  double cycle = 0.0;                   // seconds; > 0
  double position_tolerance = 1e-4;     // a fraction of the path's extent
  double angle_tolerance_degrees = 0.02;
  int measure_points = 4;               // test points between consecutive keys
};

// The channels of one timed transform (a TimedRotate or a TimedTranslate; none for the others):
// a rotation, or a translation and, when aligned, a rotation.
std::vector<Channel> sample_transform(const scene::Transform& transform, const SamplingOptions& options);

// What a glTF player computes for `channel` at time t (clamped to its keys): the position, or the
// rotation as a quaternion. Exposed for the tests and the error measurement.
glm::vec3 play_translation(const Channel& channel, double t);
glm::quat play_rotation(const Channel& channel, double t);

}  // namespace cg::gltf_export
