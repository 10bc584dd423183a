#pragma once
// What every pass over a frame's models shares (the frame itself, picking's index render, the
// highlight): the rasteriser state the options ask for, and drawing the models' meshes from the
// Renderer's buffers. Needs the Renderer's GL context current.
#include <cstddef>
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "anim/evaluate.hpp"
#include "render/options.hpp"
#include "render/renderer.hpp"

namespace cg::render {

// Depth test, back-face culling and polygon mode as `options` say (viewport and matrices aside).
void set_raster_state(const RenderOptions& options);

// Draws the meshes of frame.items[i] for each i in `items` (in that order), the modelview set to
// view * world; `before(i)` runs before item i is drawn (to set its colour). Leaves no buffer
// bound and no vertex array enabled.
void draw_item_meshes(const Renderer& renderer, const anim::Frame& frame, const glm::mat4& view,
                      const std::vector<std::size_t>& items, const std::function<void(std::size_t)>& before);

}  // namespace cg::render
