#include "render/picking.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "render/gl.hpp"
#include "render/model_pass.hpp"

namespace cg::render {

namespace {

// How many bits of each colour channel the framebuffer keeps, and the index codes they make.
struct Code {
  int bits[3] = {8, 8, 8};

  static Code of_framebuffer() {
    Code c;
    const GLenum names[3] = {GL_RED_BITS, GL_GREEN_BITS, GL_BLUE_BITS};
    for (int i = 0; i < 3; ++i) {
      GLint b = 8;
      glGetIntegerv(names[i], &b);
      c.bits[i] = std::clamp(static_cast<int>(b), 1, 8);
    }
    return c;
  }
  std::size_t capacity() const { return (std::size_t{1} << (bits[0] + bits[1] + bits[2])) - 1; }
  // Sets the GL colour of code `id` (1 .. capacity; 0 is the background).
  void set_colour(std::size_t id) const {
    float rgb[3];
    for (int i = 0; i < 3; ++i) {
      const std::size_t top = (std::size_t{1} << bits[i]) - 1;
      rgb[i] = static_cast<float>(id & top) / static_cast<float>(top);
      id >>= bits[i];
    }
    glColor3f(rgb[0], rgb[1], rgb[2]);
  }
  std::size_t decode(const unsigned char* rgba) const {
    std::size_t id = 0;
    int shift = 0;
    for (int i = 0; i < 3; ++i) {
      const long top = (1L << bits[i]) - 1;
      const long value = std::lround(rgba[i] * static_cast<double>(top) / 255.0);
      id |= static_cast<std::size_t>(value) << shift;
      shift += bits[i];
    }
    return id;
  }
};

}  // namespace

std::optional<std::size_t> pick_item(const Renderer& renderer, const anim::Frame& frame,
                                     const ViewSetup& view, const RenderOptions& options, int x, int y) {
  if (x < 0 || y < 0 || x >= view.width || y >= view.height) return std::nullopt;
  const Code code = Code::of_framebuffer();

  glViewport(view.x, view.y, view.width, view.height);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  set_raster_state(options);
  for (GLenum off : {GL_LIGHTING, GL_TEXTURE_2D, GL_BLEND, GL_DITHER, GL_FOG}) glDisable(off);
  glShadeModel(GL_FLAT);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(glm::value_ptr(view.projection));

  const std::size_t count = std::min(frame.items.size(), code.capacity());
  std::vector<std::size_t> all(count);
  for (std::size_t i = 0; i < count; ++i) all[i] = i;
  draw_item_meshes(renderer, frame, view.view, all, [&](std::size_t i) { code.set_colour(i + 1); });
  glShadeModel(GL_SMOOTH);
  glEnable(GL_DITHER);

  // The block of pixels around the cursor, clipped to the viewport; GL's rows go bottom-up.
  const int gl_y = view.height - 1 - y;
  const int x0 = std::max(0, x - kPickRadius), x1 = std::min(view.width - 1, x + kPickRadius);
  const int y0 = std::max(0, gl_y - kPickRadius), y1 = std::min(view.height - 1, gl_y + kPickRadius);
  const int w = x1 - x0 + 1, h = y1 - y0 + 1;
  std::vector<unsigned char> pixels(static_cast<std::size_t>(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(view.x + x0, view.y + y0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());

  std::optional<std::size_t> best;
  int best_distance = 0;
  for (int row = 0; row < h; ++row)
    for (int col = 0; col < w; ++col) {
      const std::size_t id = code.decode(&pixels[(static_cast<std::size_t>(row) * w + col) * 4]);
      if (id == 0 || id > count) continue;
      const int dx = x0 + col - x, dy = y0 + row - gl_y;
      const int distance = dx * dx + dy * dy;
      if (!best || distance < best_distance) best = id - 1, best_distance = distance;
    }
  return best;
}

}  // namespace cg::render
