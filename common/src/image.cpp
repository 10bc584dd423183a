#include "cg/image.hpp"

#include <algorithm>
#include <cstring>

#include "cg/error.hpp"
#include "cg/input_file.hpp"
#include "cg/text.hpp"
#include "image_header.hpp"
#include "stb_decoder.hpp"

namespace cg {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw UserError(SourcePos{path, 0}, what); }

// stb_image's reasons are terse ("outofdata", "bad huffman code"); the common ones in words.
std::string decode_failure(const std::string& format) {
  const char* raw = stb_decoder::reason();
  const std::string why = raw ? raw : "";
  if (why == "outofdata" || why == "unexpected end")
    return "the file ends inside the image data (truncated)";
  if (why == "outofmem") return "not enough memory to decode it";
  if (why.empty()) return "the " + format + " data is corrupt or truncated";
  return "the " + format + " data is corrupt (the decoder says \"" + why + "\")";
}

// The decoder reads through these, from the already opened file or from memory.
struct Source {
  const image_header::ReadAt* read_at;
  std::uint64_t size = 0;
  std::uint64_t position = 0;
};

int read_callback(void* user, char* data, int size) {
  auto* s = static_cast<Source*>(user);
  const std::size_t got = (*s->read_at)(s->position, reinterpret_cast<unsigned char*>(data), static_cast<std::size_t>(size));
  s->position += got;
  return static_cast<int>(got);
}

void skip_callback(void* user, int n) {
  auto* s = static_cast<Source*>(user);
  if (n < 0 && static_cast<std::uint64_t>(-static_cast<long long>(n)) > s->position) s->position = 0;
  else s->position += static_cast<std::uint64_t>(static_cast<long long>(n));
}

int eof_callback(void* user) {
  auto* s = static_cast<Source*>(user);
  return s->position >= s->size ? 1 : 0;
}

std::string dimensions(std::uint64_t w, std::uint64_t h) { return std::to_string(w) + "x" + std::to_string(h); }

// The image `path` names (a file, or "m.gltf image 0"), `file_size` bytes read through `read_at`.
Image decode(const std::string& path, const image_header::ReadAt& read_at, std::uint64_t file_size) {
  const image_header::Header header = image_header::read_header(read_at, file_size);
  if (header.format.empty()) {
    if (file_size == 0) fail(path, "the image file is empty");
    fail(path, std::string("not an image this engine reads (it reads ") + image_header::kReadableFormats + ")");
  }
  if (!header.problem.empty()) fail(path, header.format + ": " + header.problem);
  const std::string size = dimensions(header.width, header.height);
  if (header.width == 0 || header.height == 0) fail(path, header.format + " header says the image is " + size + ": no pixels");
  if (header.width > static_cast<std::uint64_t>(kMaxImageSide) || header.height > static_cast<std::uint64_t>(kMaxImageSide))
    fail(path, "image is " + size + "; the limit is " + std::to_string(kMaxImageSide) + " pixels a side");
  if (header.width * header.height > kMaxImagePixels)
    fail(path, "image is " + size + " (" + std::to_string(header.width * header.height / 1'000'000) +
                   " million pixels); the limit is " + std::to_string(kMaxImagePixels / 1'000'000) +
                   " million (8192x8192)");
  if (file_size < header.min_file_bytes)
    fail(path, header.format + " header says " + size + " pixels, which takes at least " +
                   human_bytes(header.min_file_bytes) + "; the file has " + human_bytes(file_size) +
                   ": it is truncated, or its header is wrong");
  if (!header.layout_problem.empty()) fail(path, header.layout_problem);

  Source source{&read_at, file_size};
  int w = 0, h = 0;
  unsigned char* data = stb_decoder::load_rgba({&source, read_callback, skip_callback, eof_callback}, &w, &h);
  if (!data) fail(path, decode_failure(header.format));
  if (static_cast<std::uint64_t>(w) != header.width || static_cast<std::uint64_t>(h) != header.height) {
    stb_decoder::release(data);
    fail(path, "the " + header.format + " decoder read " + dimensions(w, h) + " pixels, the header says " + size +
                   " (corrupt)");
  }
  Image image;
  image.width = w;
  image.height = h;
  image.pixels.assign(data, data + static_cast<std::size_t>(w) * h * 4);
  stb_decoder::release(data);
  return image;
}

}  // namespace

Image read_image(const std::string& path) {
  InputFile file(path, "image");
  return decode(path, [&](std::uint64_t offset, unsigned char* out, std::size_t n) { return file.read_at(offset, out, n); },
                file.size());
}

Image decode_image(std::span<const std::uint8_t> bytes, const std::string& name) {
  return decode(name, [&](std::uint64_t offset, unsigned char* out, std::size_t n) -> std::size_t {
    if (offset >= bytes.size()) return 0;
    const std::size_t got = std::min<std::uint64_t>(n, bytes.size() - offset);
    std::memcpy(out, bytes.data() + offset, got);
    return got;
  }, bytes.size());
}

}  // namespace cg
