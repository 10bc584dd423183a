#include "render/readback.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#include "render/gl.hpp"

namespace cg::render {

namespace {
void read_area(int x, int y, int width, int height, Image& image) {
  image.width = width;
  image.height = height;
  image.pixels.resize(static_cast<std::size_t>(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glFinish();
  glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
  // GL's rows run bottom to top: swap them through one row of scratch.
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  std::vector<std::uint8_t> scratch(row);
  for (int y = 0; y < height / 2; ++y) {
    std::uint8_t* top = image.pixels.data() + static_cast<std::size_t>(y) * row;
    std::uint8_t* bottom = image.pixels.data() + static_cast<std::size_t>(height - 1 - y) * row;
    std::memcpy(scratch.data(), top, row);
    std::memcpy(top, bottom, row);
    std::memcpy(bottom, scratch.data(), row);
  }
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
}

}  // namespace

Image read_framebuffer(int width, int height) {
  Image image;
  read_area(0, 0, width, height, image);
  return image;
}

void read_framebuffer(int width, int height, Image& image) { read_area(0, 0, width, height, image); }

Image read_framebuffer_area(int x, int y, int width, int height) {
  Image image;
  read_area(x, y, width, height, image);
  return image;
}

}  // namespace cg::render
