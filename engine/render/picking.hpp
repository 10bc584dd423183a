#pragma once
// Which drawn model lies under a window pixel. Every model of the frame is drawn once more,
// unlit, untextured and flat, in a colour that encodes its index, and the pixels around the
// cursor are read back: the answer is exact for what is drawn (a torus's hole is empty, culled
// back faces are not there, wireframes are their lines), not a bounding-box guess.
//
// Contract: needs the Renderer's GL context current. Leaves the colour and depth buffers holding
// the index picture, so draw the frame after picking, never between drawing and showing it.
#include <cstddef>
#include <optional>

#include "anim/evaluate.hpp"
#include "render/options.hpp"
#include "render/renderer.hpp"
#include "render/view_setup.hpp"

namespace cg::render {

// Pixels around the cursor that still count as on a model (a 1-pixel wireframe line is hard to
// hit exactly); the model drawn at the cursor's own pixel always wins.
inline constexpr int kPickRadius = 2;

// Index into frame.items of the model drawn at pixel (x, y) of the view (top-left origin, relative
// to the viewport's top-left corner, not the window's), or the one drawn nearest to it within
// kPickRadius; nullopt when only background is there or (x, y) lies outside the view.
std::optional<std::size_t> pick_item(const Renderer& renderer, const anim::Frame& frame,
                                     const ViewSetup& view, const RenderOptions& options, int x, int y);

}  // namespace cg::render
