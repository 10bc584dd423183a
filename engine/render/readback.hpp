#pragma once
#include "cg/image.hpp"

namespace cg::render {
// The current framebuffer's colour as an image, top row first. Needs a current GL context.
Image read_framebuffer(int width, int height);
}  // namespace cg::render
