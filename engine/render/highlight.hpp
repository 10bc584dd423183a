#pragma once
// Marks selected models in the drawn frame: their triangles drawn again as lines in
// kHighlightColour, pulled just in front of the surface (polygon offset) so they show on filled
// and wireframe models alike, and hidden where something else is in front.
//
// Contract: call right after Renderer::draw with the same frame and view, the Renderer's GL
// context current. Restores the state it changes that Renderer::draw relies on.
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "anim/evaluate.hpp"
#include "render/options.hpp"
#include "render/renderer.hpp"
#include "render/view_setup.hpp"

namespace cg::render {

inline constexpr glm::vec3 kHighlightColour{1.0f, 0.85f, 0.1f};

// `items`: indices into frame.items.
void draw_highlight(const Renderer& renderer, const anim::Frame& frame, const ViewSetup& view,
                    const RenderOptions& options, const std::vector<std::size_t>& items);

}  // namespace cg::render
