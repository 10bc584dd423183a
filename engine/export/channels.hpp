#pragma once
// Animation channels for the timed transforms of a scene, sampled through anim::TransformAt
// (the engine's own evaluation), so that a glTF player shows at time t what the engine shows at t
// (docs/formats.md, "Animation"):
//  - a timed rotate: rotation keys every 20th of a lap, LINEAR. A player's slerp between two
//    keys of one fixed axis turns at constant speed, as the engine does, so any keys are exact;
//    Blender's importer lerps the quaternion's components instead (then normalises), which is
//    0.9 degrees off between quarter-lap keys and 0.0072 (under half the tolerance) between these.
//  - a Catmull-Rom translate: translation keys, LINEAR, placed adaptively over one lap until the
//    straight line between neighbours stays within the position tolerance of the engine's curve
//    (every player reads LINEAR alike). On request (cubic_translations), CUBICSPLINE keys at
//    every control point instead, with the curve's velocity as both tangents: each segment of
//    the engine's curve is that cubic, so they are exact in the players that read tangents
//    (three.js, Babylon.js) and wrong where they are dropped (Blender 3.x, assimp 5.x); should the
//    engine's curve ever not be that cubic (checked on every export), LINEAR keys replace them.
//  - an aligned translate also rotates: rotation keys, LINEAR, placed adaptively over one lap
//    until both a slerp and a normalised lerp between neighbours stay within the angle
//    tolerance of the engine's frame.
// Each channel covers [0, cycle]: its lap's keys repeated, the last key at `cycle` itself (the
// loops layout passes its loop's length: a whole number of laps). Each key holds the engine's
// value at its float time; a timed rotate's at its exact time instead where the two are within a
// tenth of the angle tolerance, so that its laps' keys are equal values (stored once).
// Every channel's error is measured against the engine at points between its keys, with the key
// times and values rounded to float as a player reads them (a rotation's: the larger of slerp's
// and the normalised lerp's).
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
  double cycle = 0.0;                   // seconds; > 0: the channels span [0, cycle]
  double position_tolerance = 1e-4;     // a fraction of the path's extent
  double angle_tolerance_degrees = 0.02;
  int measure_points = 4;               // test points between consecutive keys
  bool cubic_translations = false;      // CUBICSPLINE keys at the control points (see above)
};

// The fractions of a lap (sorted, in [0, 1), the first 0) at which the LINEAR channels of one
// timed transform need keys to stay within tolerance: a timed rotate's 20ths of a lap; a path's
// adaptively placed keys for its position (unless cubic) and, when aligned, its rotation.
std::vector<double> lap_fractions(const scene::Transform& transform, const SamplingOptions& options);

// The sorted union of two sets of lap fractions (values closer than 1e-12 count as one).
std::vector<double> merge_fractions(const std::vector<double>& a, const std::vector<double>& b);

// The channels of one timed transform (a TimedRotate or a TimedTranslate; none for the others):
// a rotation, or a translation and, when aligned, a rotation. Every LINEAR channel is keyed at
// `fractions` of each lap: a sorted superset of lap_fractions(transform, options), such as the
// union over the motions of one period, which then share one time accessor. (Cubic translation
// keys stay at the control points.)
std::vector<Channel> sample_transform(const scene::Transform& transform, const SamplingOptions& options,
                                      const std::vector<double>& fractions);
// The same, keyed at the transform's own lap_fractions.
std::vector<Channel> sample_transform(const scene::Transform& transform, const SamplingOptions& options);

// What a glTF player computes for `channel` at time t (clamped to its keys): the position, or the
// rotation as a quaternion. Exposed for the tests and the error measurement.
glm::vec3 play_translation(const Channel& channel, double t);
glm::quat play_rotation(const Channel& channel, double t);

}  // namespace cg::gltf_export
