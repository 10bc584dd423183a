// Headless GL through EGL on Mesa's surfaceless platform, drawing into a framebuffer object.
// EGL is the headless path that outlives OSMesa (removed from Mesa in 25.1).
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <stdexcept>

#include "platform/dri_pin.hpp"
#include "platform/headless_context.hpp"
#include "render/gl.hpp"

namespace cg::platform {

namespace {

class EglContext final : public HeadlessContext {
 public:
  EglContext(int width, int height) : width_(width), height_(height) {
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) throw std::runtime_error("EGL has no eglGetPlatformDisplayEXT");
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, nullptr, nullptr))
      throw std::runtime_error("cannot open Mesa's surfaceless EGL display");
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(OpenGL) failed");
    // EGL_SURFACE_TYPE defaults to EGL_WINDOW_BIT, which surfaceless has none of.
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_DONT_CARE, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display_, config_attributes, &config, 1, &count) || count < 1)
      fail("no EGL config for desktop OpenGL");
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT) fail("eglCreateContext failed");
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      fail("eglMakeCurrent without a surface failed");
    pin_dri_drivers();

    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glGenRenderbuffers(2, renderbuffers_);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              renderbuffers_[1]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      fail("the offscreen framebuffer is incomplete");
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
  }

  ~EglContext() override { release(); }

  int width() const override { return width_; }
  int height() const override { return height_; }
  std::string description() const override {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return std::string("EGL (surfaceless), ") + (renderer ? renderer : "unknown renderer");
  }

 private:
  [[noreturn]] void fail(const char* what) {
    release();
    throw std::runtime_error(what);
  }
  void release() {
    if (framebuffer_) {
      glDeleteRenderbuffers(2, renderbuffers_);
      glDeleteFramebuffers(1, &framebuffer_);
      framebuffer_ = 0;
    }
    if (display_ != EGL_NO_DISPLAY) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
      eglTerminate(display_);
      display_ = EGL_NO_DISPLAY;
    }
  }

  int width_, height_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  GLuint framebuffer_ = 0;
  GLuint renderbuffers_[2] = {0, 0};
};

}  // namespace

std::unique_ptr<HeadlessContext> make_headless_context(int width, int height) {
  return std::make_unique<EglContext>(width, height);
}

}  // namespace cg::platform
