#pragma once
// One image as a repeating GL texture with its mipmaps. Needs a current GL context for its whole
// life. Magnification is bilinear; minification is chosen at each bind (use_mipmaps).
#include "cg/image.hpp"
#include "render/gl.hpp"

namespace cg::render {

class GpuTexture {
 public:
  explicit GpuTexture(const Image& image);
  ~GpuTexture();
  GpuTexture(GpuTexture&& other) noexcept : id_(other.id_) { other.id_ = 0; }
  GpuTexture(const GpuTexture&) = delete;
  GpuTexture& operator=(const GpuTexture&) = delete;
  GpuTexture& operator=(GpuTexture&&) = delete;

  GLuint id() const { return id_; }
  // Binds the texture to GL_TEXTURE_2D, minifying bilinearly from the full image (the staff's
  // GL_LINEAR) or trilinearly from the mipmaps.
  void bind(bool use_mipmaps) const;

 private:
  GLuint id_ = 0;
};

}  // namespace cg::render
