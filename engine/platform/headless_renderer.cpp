#include "platform/headless_renderer.hpp"

#include "render/gl.hpp"
#include "render/readback.hpp"
#include "render/view_setup.hpp"

namespace cg::platform {

HeadlessRenderer::HeadlessRenderer(const scene::Scene& scene, int width, int height)
    : scene_(scene), context_(make_headless_context(width, height)),
      renderer_(std::make_unique<render::Renderer>(scene)), animator_(scene) {}

HeadlessRenderer::~HeadlessRenderer() {
  renderer_.reset();  // GL objects go before the context that owns them
  context_.reset();
}

Image HeadlessRenderer::render(double t, const render::RenderOptions& options) {
  return render(t, options, scene_.camera);
}

Image HeadlessRenderer::render(double t, const render::RenderOptions& options,
                               const scene::Camera& camera) {
  animator_.evaluate(t, frame_);
  stats_ = renderer_->draw(frame_, render::view_from_camera(camera, context_->width(), context_->height()),
                           options);
  return render::read_framebuffer(context_->width(), context_->height());
}

void HeadlessRenderer::render_into(double t, const render::RenderOptions& options, Image& image) {
  animator_.evaluate(t, frame_);
  stats_ = renderer_->draw(frame_,
                           render::view_from_camera(scene_.camera, context_->width(), context_->height()),
                           options);
  render::read_framebuffer(context_->width(), context_->height(), image);
}

void HeadlessRenderer::draw_only(double t, const render::RenderOptions& options) {
  animator_.evaluate(t, frame_);
  stats_ = renderer_->draw(frame_,
                           render::view_from_camera(scene_.camera, context_->width(), context_->height()),
                           options);
  glFinish();
}

}  // namespace cg::platform
