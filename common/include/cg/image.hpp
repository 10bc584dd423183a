#pragma once
// RGBA8 images: reading (PNG, JPEG, BMP, TGA, GIF, PSD, binary PPM/PGM, through stb_image) and
// writing PNG.
// Invariant: pixels.size() == width * height * 4, rows top to bottom.
#include <cstdint>
#include <span>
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

// Limits on reading, so that no header can ask for gigabytes: the widest or tallest image, and
// the most pixels in all (8192 x 8192: 256 MiB decoded).
inline constexpr int kMaxImageSide = 16384;
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t{1} << 26;

// Reads a regular file (see input_file.hpp). Before decoding, the header's dimensions are checked
// against the limits and against the bytes the file holds (a 150-byte file cannot hold
// 16384 x 16384 pixels in any format), so such files are refused at once. Throws UserError
// naming `path` and saying why, in words ("the file ends inside the image data (truncated)").
Image read_image(const std::string& path);
// The same checks and decoder for an image held in memory (a glTF's embedded image); `name`
// names it in messages ("m.glb image 0").
Image decode_image(std::span<const std::uint8_t> bytes, const std::string& name);
// Writes atomically (temporary + rename; see output_file.hpp); throws UserError naming `path`.
void write_png(const std::string& path, const Image& image);

}  // namespace cg
