#pragma once
// The span of scene time the panel's scrubber covers. By default one whole cycle of the scene
// (the lap that holds the current time); the user zooms it to the selection's period, or in and
// out by kZoomFactor, so that a pixel of the scrubber is a fine step of time in long cycles too.
// Pure arithmetic on times, no ImGui.
#include "scene/scene.hpp"
#include "view/selection.hpp"

namespace cg::view {

inline constexpr double kZoomFactor = 4.0;
inline constexpr double kMinScrubSpan = 0.25;  // seconds: the narrowest zoom
inline constexpr double kFrameStep = 1.0 / 25.0;  // one frame at the engine's default --fps

// [start, start + length) of scene time; length > 0.
struct TimeSpan {
  double start = 0.0, length = 1.0;
};

// The span of `length` seconds that holds time `t`: spans tile time from 0 (t = length lands in
// the next span, as a cycle's end is the next lap's start).
TimeSpan span_holding(double t, double length);

// The period of the timed transform that moves the selection: the nearest one on the way from
// its group up to the root (the group's own first); 0 when nothing moves it.
double selection_period(const scene::Scene& scene, const Selection& selection);

// The zoom one step in (span / kZoomFactor, at least kMinScrubSpan) and one step out (span *
// kZoomFactor, at most `cycle`).
double zoomed_in(double span);
double zoomed_out(double span, double cycle);

}  // namespace cg::view
