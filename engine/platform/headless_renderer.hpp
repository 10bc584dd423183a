#pragma once
// Renders a Scene offscreen at any time t into images: the engine's --headless mode, the golden
// and conformance tests, and the benchmarks all go through here, with the same Renderer the
// window uses.
#include <memory>

#include "anim/evaluate.hpp"
#include "cg/image.hpp"
#include "platform/headless_context.hpp"
#include "render/options.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace cg::platform {

class HeadlessRenderer {
 public:
  // Makes the context and uploads the scene. Throws std::runtime_error if no context can be made.
  HeadlessRenderer(const scene::Scene& scene, int width, int height);
  ~HeadlessRenderer();

  // The frame at time t seen from `camera` (the scene's camera unless given).
  Image render(double t, const render::RenderOptions& options);
  Image render(double t, const render::RenderOptions& options, const scene::Camera& camera);
  // The same into `image`, reusing its storage (see render::read_framebuffer).
  void render_into(double t, const render::RenderOptions& options, Image& image);
  // Draws without reading back (for timing the drawing alone); glFinish()es.
  void draw_only(double t, const render::RenderOptions& options);

  // What the last render or draw_only drew.
  const render::FrameStats& last_stats() const { return stats_; }
  const render::Renderer& renderer() const { return *renderer_; }
  const HeadlessContext& context() const { return *context_; }

 private:
  const scene::Scene& scene_;
  std::unique_ptr<HeadlessContext> context_;
  std::unique_ptr<render::Renderer> renderer_;
  anim::Animator animator_;
  anim::Frame frame_;
  render::FrameStats stats_;
};

}  // namespace cg::platform
