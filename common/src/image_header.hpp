#pragma once
// Internal to cg_common's image reader: what an image file's header claims, read before any
// decoding, so that a file claiming more pixels than it can hold is refused from its size.
#include <cstdint>
#include <functional>
#include <string>

namespace cg::image_header {

struct Header {
  // "PNG", "JPEG", "BMP", "GIF", "PSD", "PNM", "TGA"; empty when the bytes are no format the reader
  // knows.
  std::string format;
  std::uint64_t width = 0;
  std::uint64_t height = 0;
  // A lower bound on the size of any complete file of this format with these dimensions (from the
  // format's best possible compression); a smaller file is truncated or lies in its header.
  std::uint64_t min_file_bytes = 0;
  // Non-empty when the file is refused from its header alone: a variant the decoder does not
  // read, or a header cut short. Says why, in words for the user.
  std::string problem;
  // Non-empty when the file's structure cannot be complete (a PNG chunk claiming more bytes than
  // are left): refused after the size limits, before decoding. A whole message.
  std::string layout_problem;
};

// Reads up to `n` bytes at `offset` into `out`, returning how many were there.
using ReadAt = std::function<std::size_t(std::uint64_t offset, unsigned char* out, std::size_t n)>;

Header read_header(const ReadAt& read_at, std::uint64_t file_size);

// The most scans a JPEG may have (each costs a pass over every block; see image_header.cpp).
inline constexpr std::uint64_t kMaxJpegScans = 100;

// The formats the reader decodes, for messages.
inline constexpr const char* kReadableFormats = "PNG, JPEG, BMP, TGA, GIF, PSD and binary PPM/PGM";

}  // namespace cg::image_header
