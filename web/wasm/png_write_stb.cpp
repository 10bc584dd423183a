// The scene module's PNG encoder (cg/png_write.hpp) for textures the export re-encodes (those
// that are not PNG or JPEG files already): stb_image_write instead of libspng, which the module
// does not hold. Lossless like it: the file reads back to the image's RGBA pixels.
#include <stdexcept>

#include "cg/png_write.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>

namespace cg {

namespace {

void append(void* user, void* data, int length) {
  auto& png = *static_cast<std::vector<std::uint8_t>*>(user);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  png.insert(png.end(), bytes, bytes + length);
}

}  // namespace

void encode_png(const Image& image, std::vector<std::uint8_t>& png, PngEffort) {
  png.clear();
  if (stbi_write_png_to_func(append, &png, image.width, image.height, 4, image.pixels.data(), image.width * 4) == 0)
    throw std::runtime_error("PNG encoding failed");
}

}  // namespace cg
