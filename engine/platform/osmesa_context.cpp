// Headless GL through OSMesa (Mesa's software offscreen library): what the tests render with.
#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

#include "platform/headless_context.hpp"
#include "render/gl.hpp"

namespace cg::platform {

namespace {

class OsmesaContext final : public HeadlessContext {
 public:
  OsmesaContext(int width, int height)
      : width_(width), height_(height), buffer_(static_cast<std::size_t>(width) * height * 4) {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!context_) throw std::runtime_error("OSMesaCreateContextExt failed");
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      OSMesaDestroyContext(context_);
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }

  int width() const override { return width_; }
  int height() const override { return height_; }
  std::string description() const override {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return std::string("OSMesa, ") + (renderer ? renderer : "unknown renderer");
  }

 private:
  int width_, height_;
  std::vector<unsigned char> buffer_;
  OSMesaContext context_ = nullptr;
};

}  // namespace

std::unique_ptr<HeadlessContext> make_headless_context(int width, int height) {
  return std::make_unique<OsmesaContext>(width, height);
}

}  // namespace cg::platform
