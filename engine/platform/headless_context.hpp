#pragma once
// An offscreen GL context of a fixed size, current on the calling thread while it lives.
// Two implementations exist, one per library: EGL surfaceless + FBO (cg_platform_egl, used by the
// engine binary) and OSMesa (cg_platform_osmesa, used by the tests). A program links exactly one,
// and with it the matching GL library.
#include <memory>
#include <string>

namespace cg::platform {

class HeadlessContext {
 public:
  virtual ~HeadlessContext() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  // "EGL (surfaceless)" or "OSMesa", with the GL renderer string.
  virtual std::string description() const = 0;
};

// Largest width or height accepted for offscreen rendering.
inline constexpr int kMaxHeadlessSide = 8192;

// Throws std::runtime_error with the reason when no context can be made.
std::unique_ptr<HeadlessContext> make_headless_context(int width, int height);

}  // namespace cg::platform
