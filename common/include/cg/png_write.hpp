#pragma once
// Writing PNG, fast: libspng with zlib at level 1 and one fixed row filter (Sub), about ten times
// faster than stb_image_write's encoder on a 1024x768 frame. Lossless: the file reads back to
// exactly the image's RGBA pixels. An image whose every alpha is 255 is stored as 8-bit RGB (the
// same pixels, a quarter fewer bytes to compress); any other as 8-bit RGBA.
#include <cstdint>
#include <string>
#include <vector>

#include "cg/image.hpp"

namespace cg {

// kFast: as above, for frames written as they are drawn. kSmall: zlib at level 9 and the row
// filter chosen per row, for an image written once and shipped (the demo's textures, which an
// export embeds): several times slower, about 40 % smaller on the demo's textures.
enum class PngEffort { kFast, kSmall };

// Replaces `png` with the PNG file of `image` (reusing its storage). Throws std::runtime_error
// with libspng's reason if encoding fails (it does not for a valid Image).
void encode_png(const Image& image, std::vector<std::uint8_t>& png, PngEffort effort = PngEffort::kFast);

// write_png (declared in cg/image.hpp) encodes with encode_png and writes through OutputFile;
// this one with the effort given.
void write_png(const std::string& path, const Image& image, PngEffort effort);

}  // namespace cg
