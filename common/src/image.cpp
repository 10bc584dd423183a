#include "cg/image.hpp"

#include <cstdio>
#include <cstring>

#include <stb/stb_image.h>

#include "cg/error.hpp"

namespace cg {

namespace {

// A PNG's size from its IHDR chunk (stb refuses to describe PNGs past 2^30 bytes decoded, and
// then says only "unknown image type"). False when `f` is not a PNG.
bool png_size(std::FILE* f, int& width, int& height) {
  unsigned char header[24];
  std::fseek(f, 0, SEEK_SET);
  if (std::fread(header, 1, sizeof header, f) != sizeof header) return false;
  if (std::memcmp(header, "\x89PNG\r\n\x1a\n", 8) != 0 || std::memcmp(header + 12, "IHDR", 4) != 0)
    return false;
  auto be32 = [&](int at) {
    return (static_cast<std::uint32_t>(header[at]) << 24) | (static_cast<std::uint32_t>(header[at + 1]) << 16) |
           (static_cast<std::uint32_t>(header[at + 2]) << 8) | header[at + 3];
  };
  const std::uint32_t w = be32(16), h = be32(20);
  width = w > 0x7fffffffu ? 0x7fffffff : static_cast<int>(w);
  height = h > 0x7fffffffu ? 0x7fffffff : static_cast<int>(h);
  return true;
}

}  // namespace

Image read_image(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw UserError(SourcePos{path, 0}, std::string("cannot open image: ") + std::strerror(errno));
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_file(f, &w, &h, &channels) && !png_size(f, w, h)) {
    std::fclose(f);
    throw UserError(SourcePos{path, 0}, std::string("not an image this engine can read (") +
                                            stbi_failure_reason() + ")");
  }
  if (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide) {
    std::fclose(f);
    throw UserError(SourcePos{path, 0}, "image is " + std::to_string(w) + "x" + std::to_string(h) +
                                            "; the limit is " + std::to_string(kMaxImageSide) +
                                            " pixels a side");
  }
  std::fseek(f, 0, SEEK_SET);
  unsigned char* data = stbi_load_from_file(f, &w, &h, &channels, 4);
  std::fclose(f);
  if (!data)
    throw UserError(SourcePos{path, 0}, std::string("cannot decode image (") + stbi_failure_reason() + ")");
  Image image;
  image.width = w;
  image.height = h;
  image.pixels.assign(data, data + static_cast<std::size_t>(w) * h * 4);
  stbi_image_free(data);
  return image;
}

}  // namespace cg
