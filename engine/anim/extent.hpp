#pragma once
// Where a scene draws over its whole animation, and a camera that keeps all of it in view.
#include <span>

#include "cg/mesh.hpp"
#include "scene/scene.hpp"

namespace cg::anim {

// A world-space box that holds every model at every time t (empty if nothing is drawn). It is
// found without sampling times: each group's content box is carried up through its transforms,
// last to first, and a timed rotate sweeps it (the box of each corner's circle about the axis),
// a timed translate moves it along the whole loop (the curve's exact box, from the roots of each
// segment's quadratic derivative; an aligned one first grows the content to the ball it can turn
// in). So it is conservative, never clipped; it is tight for static scenes and for the paths and
// turns of the course's scenes (a solar system: each orbit and what circles on it).
Bounds animation_bounds(const scene::Scene& scene);

// The box of one closed Catmull-Rom loop through `points` (exact up to float rounding).
Bounds loop_bounds(std::span<const glm::vec3> points);

// A camera for files without <camera> (the old dialect): looks at the centre of
// animation_bounds from above and to the side, (1, 0.8, 1), from just far enough that every
// corner of that box is in the picture at the scene's window shape (5 % margin), so the whole
// animation stays in view.
scene::Camera frame_scene(const scene::Scene& scene);

}  // namespace cg::anim
