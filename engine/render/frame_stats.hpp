#pragma once
// What one Renderer::draw call did, for the viewer's statistics and the benchmarks.
#include <cstddef>

namespace cg::render {

struct FrameStats {
  std::size_t models_drawn = 0;   // models whose mesh was submitted to GL
  std::size_t models_culled = 0;  // models skipped before submission (outside the view)
  std::size_t draw_calls = 0;     // glDraw* calls for models (axes and paths not counted)
  std::size_t triangles = 0;      // triangles submitted in those calls
};

}  // namespace cg::render
