#include "render/gpu_texture.hpp"

#include <algorithm>
#include <vector>

namespace cg::render {

GpuTexture::GpuTexture(const Image& image) {
  // Images are stored top row first; GL's row 0 is v = 0, the bottom. Flip so v = 1 is the top.
  const std::size_t row = static_cast<std::size_t>(image.width) * 4;
  std::vector<std::uint8_t> flipped(image.pixels.size());
  for (int y = 0; y < image.height; ++y)
    std::copy_n(&image.pixels[static_cast<std::size_t>(image.height - 1 - y) * row], row,
                &flipped[static_cast<std::size_t>(y) * row]);
  glGenTextures(1, &id_);
  glBindTexture(GL_TEXTURE_2D, id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               flipped.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void GpuTexture::bind(bool use_mipmaps) const {
  glBindTexture(GL_TEXTURE_2D, id_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, use_mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
}

GpuTexture::~GpuTexture() {
  if (id_) glDeleteTextures(1, &id_);
}

}  // namespace cg::render
