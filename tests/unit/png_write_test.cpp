// The PNG writer: lossless (the same RGBA pixels come back), valid (libspng's strict decoder,
// which checks every CRC and the zlib stream, accepts it), RGB when opaque, RGBA when not.
#include <spng.h>

#include <cstdint>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "cg/image.hpp"
#include "cg/png_write.hpp"
#include "support/paths.hpp"

namespace {

struct Decoded {
  int colour_type = -1;
  cg::Image image;
};

// Decodes with libspng, CRC and checksum checks on (its default); fails the test on any error.
Decoded strict_decode(const std::vector<std::uint8_t>& png) {
  Decoded out;
  spng_ctx* ctx = spng_ctx_new(0);
  EXPECT_EQ(spng_set_png_buffer(ctx, png.data(), png.size()), 0);
  spng_ihdr header{};
  EXPECT_EQ(spng_get_ihdr(ctx, &header), 0);
  out.colour_type = header.color_type;
  std::size_t size = 0;
  EXPECT_EQ(spng_decoded_image_size(ctx, SPNG_FMT_RGBA8, &size), 0);
  out.image.width = static_cast<int>(header.width);
  out.image.height = static_cast<int>(header.height);
  out.image.pixels.resize(size);
  const int status = spng_decode_image(ctx, out.image.pixels.data(), size, SPNG_FMT_RGBA8, 0);
  EXPECT_EQ(status, 0) << spng_strerror(status);
  spng_ctx_free(ctx);
  return out;
}

// A frame-like image: flat background, gradients, noise, and every byte value somewhere.
cg::Image test_image(int width, int height, bool opaque) {
  cg::Image image;
  image.width = width, image.height = height;
  image.pixels.resize(static_cast<std::size_t>(width) * height * 4);
  std::uint32_t state = 12345;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.at(x, y);
      state = state * 1664525u + 1013904223u;
      const bool flat = y < height / 3;
      p[0] = flat ? 0 : static_cast<std::uint8_t>(x * 7);
      p[1] = flat ? 0 : static_cast<std::uint8_t>(y * 5 + x);
      p[2] = flat ? 0 : static_cast<std::uint8_t>(state >> 24);
      p[3] = opaque ? 255 : static_cast<std::uint8_t>(state >> 16);
    }
  return image;
}

TEST(PngWrite, opaque_image_comes_back_with_the_same_pixels_as_rgb) {
  const cg::Image image = test_image(257, 131, true);
  std::vector<std::uint8_t> png;
  cg::encode_png(image, png);
  const Decoded back = strict_decode(png);
  EXPECT_EQ(back.colour_type, SPNG_COLOR_TYPE_TRUECOLOR);
  EXPECT_EQ(back.image.width, image.width);
  EXPECT_EQ(back.image.height, image.height);
  EXPECT_TRUE(back.image.pixels == image.pixels);
}

TEST(PngWrite, translucent_image_keeps_its_alpha) {
  const cg::Image image = test_image(64, 48, false);
  std::vector<std::uint8_t> png;
  cg::encode_png(image, png);
  const Decoded back = strict_decode(png);
  EXPECT_EQ(back.colour_type, SPNG_COLOR_TYPE_TRUECOLOR_ALPHA);
  EXPECT_TRUE(back.image.pixels == image.pixels);
}

TEST(PngWrite, buffer_is_reused_and_replaced_not_appended) {
  std::vector<std::uint8_t> png;
  cg::encode_png(test_image(40, 30, true), png);
  const std::vector<std::uint8_t> first = png;
  cg::encode_png(test_image(40, 30, true), png);
  EXPECT_EQ(png, first);
  cg::encode_png(test_image(3, 2, false), png);
  EXPECT_EQ(strict_decode(png).image.width, 3);
}

TEST(PngWrite, write_png_file_reads_back_through_read_image) {
  const std::string dir = cg::test::scratch_dir("png_write_file");
  const cg::Image image = test_image(90, 70, true);
  cg::write_png(dir + "/frame.png", image);
  const cg::Image back = cg::read_image(dir + "/frame.png");
  EXPECT_EQ(back.width, 90);
  EXPECT_TRUE(back.pixels == image.pixels);
  std::filesystem::remove_all(dir);
}

}  // namespace
