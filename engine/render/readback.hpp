#pragma once
#include "cg/image.hpp"

namespace cg::render {
// The current framebuffer's colour as an image, top row first, alpha 255. Needs a current GL
// context.
Image read_framebuffer(int width, int height);
// The same into `image`, reusing its storage when it already has the room (no new pages).
void read_framebuffer(int width, int height, Image& image);
// The framebuffer's rectangle [x, x + width) x [y, y + height) in GL's window coordinates (rows
// bottom-up), as an image, top row first.
Image read_framebuffer_area(int x, int y, int width, int height);
}  // namespace cg::render
