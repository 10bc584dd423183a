#pragma once
// One image as a mipmapped, repeating GL texture. Needs a current GL context for its whole life.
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

 private:
  GLuint id_ = 0;
};

}  // namespace cg::render
