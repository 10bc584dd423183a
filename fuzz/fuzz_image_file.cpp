// libFuzzer target: image files through cg::read_image (the header check, then stb_image through
// callbacks on the open file), and what it decodes through write_png and back.
// Contract under test: read_image throws cg::UserError or returns an image within the limits of
// cg/image.hpp, its pixels exactly width x height x 4; a decoded image written as PNG (through
// cg::OutputFile) reads back with the same pixels.
#include <cstdint>

#include "cg/error.hpp"
#include "cg/image.hpp"
#include "fuzz_check.hpp"
#include "fuzz_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = cg::fuzz::write_input(data, size, "in.img");
  cg::Image image;
  try {
    image = cg::read_image(path);
  } catch (const cg::UserError&) {
    return 0;
  }
  CG_FUZZ_CHECK(image.width > 0 && image.height > 0);
  CG_FUZZ_CHECK(image.width <= cg::kMaxImageSide && image.height <= cg::kMaxImageSide);
  CG_FUZZ_CHECK(static_cast<std::uint64_t>(image.width) * image.height <= cg::kMaxImagePixels);
  CG_FUZZ_CHECK(image.pixels.size() == static_cast<std::size_t>(image.width) * image.height * 4);
  // Re-encoding is slow for big images; the small ones exercise the same writer.
  if (static_cast<std::uint64_t>(image.width) * image.height <= 65536) {
    const std::string out = cg::fuzz::scratch_folder() + "/out.png";
    cg::write_png(out, image);
    const cg::Image back = cg::read_image(out);
    CG_FUZZ_CHECK(back.width == image.width && back.height == image.height && back.pixels == image.pixels);
  }
  return 0;
}
