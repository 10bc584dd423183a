#pragma once
// RGBA8 images: reading (PNG, JPEG and the rest stb_image knows) and writing PNG.
// Invariant: pixels.size() == width * height * 4, rows top to bottom.
#include <cstdint>
#include <string>
#include <vector>

namespace cg {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // RGBA, top row first

  std::uint8_t* at(int x, int y) { return &pixels[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const std::uint8_t* at(int x, int y) const {
    return &pixels[(static_cast<std::size_t>(y) * width + x) * 4];
  }
};

// Largest width or height accepted when reading, so a corrupt header cannot ask for gigabytes.
inline constexpr int kMaxImageSide = 16384;

// Throws UserError naming `path` (and stb's reason) when the file cannot be read or decoded.
Image read_image(const std::string& path);
// Writes atomically (temporary + rename); throws UserError naming `path` on failure.
void write_png(const std::string& path, const Image& image);

}  // namespace cg
