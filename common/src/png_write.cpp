#include "cg/png_write.hpp"

#include <spng.h>

#include <memory>
#include <stdexcept>
#include <string_view>

#include "cg/error.hpp"
#include "cg/output_file.hpp"

namespace cg {

namespace {

struct FreeContext {
  void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};

int append(spng_ctx*, void* user, void* data, std::size_t length) {
  auto& png = *static_cast<std::vector<std::uint8_t>*>(user);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  png.insert(png.end(), bytes, bytes + length);
  return 0;
}

void check(int status, const char* what) {
  if (status != 0 && status != SPNG_EOI)
    throw std::runtime_error(std::string("PNG encoding failed (") + what + ": " + spng_strerror(status) + ")");
}

bool opaque(const Image& image) {
  const std::uint8_t* p = image.pixels.data();
  const std::uint8_t* end = p + image.pixels.size();
  std::uint8_t all = 255;
  for (p += 3; p < end; p += 4) all &= *p;
  return all == 255;
}

}  // namespace

void encode_png(const Image& image, std::vector<std::uint8_t>& png, PngEffort effort) {
  png.clear();
  std::unique_ptr<spng_ctx, FreeContext> ctx(spng_ctx_new(SPNG_CTX_ENCODER));
  if (!ctx) throw std::runtime_error("PNG encoding failed (out of memory)");
  const bool rgb = opaque(image);
  spng_ihdr header{};
  header.width = static_cast<std::uint32_t>(image.width);
  header.height = static_cast<std::uint32_t>(image.height);
  header.bit_depth = 8;
  header.color_type = rgb ? SPNG_COLOR_TYPE_TRUECOLOR : SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
  check(spng_set_png_stream(ctx.get(), append, &png), "stream");
  const bool small = effort == PngEffort::kSmall;
  check(spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, small ? 9 : 1), "level");
  check(spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, small ? SPNG_FILTER_CHOICE_ALL : SPNG_FILTER_CHOICE_SUB),
        "filter");
  check(spng_set_ihdr(ctx.get(), &header), "header");
  check(spng_encode_image(ctx.get(), nullptr, 0, SPNG_FMT_PNG, SPNG_ENCODE_PROGRESSIVE | SPNG_ENCODE_FINALIZE),
        "start");
  const std::size_t width = static_cast<std::size_t>(image.width);
  std::vector<std::uint8_t> row(rgb ? width * 3 : 0);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* rgba = image.at(0, y);
    if (!rgb) {
      check(spng_encode_row(ctx.get(), rgba, width * 4), "row");
      continue;
    }
    for (std::size_t x = 0; x < width; ++x) {
      row[3 * x] = rgba[4 * x], row[3 * x + 1] = rgba[4 * x + 1], row[3 * x + 2] = rgba[4 * x + 2];
    }
    check(spng_encode_row(ctx.get(), row.data(), row.size()), "row");
  }
}

void write_png(const std::string& path, const Image& image) { write_png(path, image, PngEffort::kFast); }

void write_png(const std::string& path, const Image& image, PngEffort effort) {
  std::vector<std::uint8_t> png;
  try {
    encode_png(image, png, effort);
  } catch (const std::runtime_error& e) {
    throw UserError(SourcePos{path, 0}, e.what());
  }
  OutputFile out(path);
  out.put(std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  out.commit();
}

}  // namespace cg
