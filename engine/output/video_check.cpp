#include "output/video_check.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstring>

namespace cg::output {

namespace {

// Reads exactly `n` bytes at `offset`; false when the file holds fewer.
bool read_exactly(int fd, std::uint64_t offset, void* out, std::size_t n) {
  std::size_t done = 0;
  while (done < n) {
    const ssize_t got = ::pread(fd, static_cast<char*>(out) + done, n - done, static_cast<off_t>(offset + done));
    if (got <= 0) return false;
    done += static_cast<std::size_t>(got);
  }
  return true;
}

std::uint64_t big_endian(const std::uint8_t* p, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v = v << 8 | p[i];
  return v;
}

std::string check_mp4(int fd, std::uint64_t size) {
  bool moov = false;
  std::uint64_t at = 0;
  for (int box = 0; at < size; ++box) {
    std::uint8_t head[16];
    if (!read_exactly(fd, at, head, 8)) return "an MP4 whose last box is cut short: truncated";
    std::uint64_t length = big_endian(head, 4);
    const std::string_view type(reinterpret_cast<const char*>(head + 4), 4);
    if (length == 1) {
      if (!read_exactly(fd, at + 8, head + 8, 8)) return "an MP4 whose last box is cut short: truncated";
      length = big_endian(head + 8, 8);
    } else if (length == 0) {
      length = size - at;  // "to the end of the file"
    }
    if (box == 0 && type != "ftyp") return "not an MP4 (it does not start with an ftyp box)";
    if (length < 8 || length > size - at) return "an MP4 whose " + std::string(type) + " box reaches past its end: truncated";
    if (type == "moov") moov = true;
    at += length;
  }
  return moov ? std::string() : "an MP4 without its index (no moov box): truncated";
}

// An EBML variable-length integer at `at`: its value and its length in bytes (0: malformed).
struct VarInt {
  std::uint64_t value = 0;
  int length = 0;
  bool unknown = false;  // a size of all ones: "unknown" (a stream not finished)
};
VarInt read_varint(int fd, std::uint64_t at, bool keep_marker) {
  std::uint8_t b[8];
  VarInt v;
  if (!read_exactly(fd, at, b, 1) || b[0] == 0) return v;
  int n = 1;
  while (!(b[0] & (0x80 >> (n - 1)))) ++n;
  if (n > 1 && !read_exactly(fd, at + 1, b + 1, static_cast<std::size_t>(n - 1))) return v;
  std::uint64_t value = keep_marker ? b[0] : b[0] & (0xFFu >> n);
  bool all_ones = (b[0] & (0xFFu >> n)) == (0xFFu >> n);
  for (int i = 1; i < n; ++i) {
    value = value << 8 | b[i];
    all_ones = all_ones && b[i] == 0xFF;
  }
  v.value = value;
  v.length = n;
  v.unknown = !keep_marker && all_ones;
  return v;
}

std::string check_webm(int fd, std::uint64_t size) {
  std::uint64_t at = 0;
  for (int element = 0; element < 2; ++element) {
    const VarInt id = read_varint(fd, at, true);
    const VarInt length = id.length ? read_varint(fd, at + static_cast<std::uint64_t>(id.length), false) : VarInt{};
    if (!id.length || !length.length) return "a WebM cut short in its headers: truncated";
    const std::uint64_t body = at + static_cast<std::uint64_t>(id.length + length.length);
    if (element == 0) {
      if (id.value != 0x1A45DFA3u) return "not a WebM (it does not start with an EBML header)";
      if (length.unknown || length.value > size - body) return "a WebM cut short in its headers: truncated";
      at = body + length.value;
      continue;
    }
    if (id.value != 0x18538067u) return "a WebM without its Segment: truncated";
    if (length.unknown) return "a WebM whose Segment was never closed (its size is unknown): truncated";
    if (length.value != size - body) return "a WebM whose Segment does not end at the file's end: truncated";
  }
  return {};
}

std::string check_gif(int fd, std::uint64_t size) {
  char head[4];
  std::uint8_t last = 0;
  if (!read_exactly(fd, 0, head, 4) || std::memcmp(head, "GIF8", 4) != 0) return "not a GIF (it does not start with GIF8)";
  if (!read_exactly(fd, size - 1, &last, 1) || last != 0x3B) return "a GIF without its trailer byte: truncated";
  return {};
}

}  // namespace

std::string incomplete_video(int fd, VideoKind kind) {
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) return {};  // only regular files can be read back
  const auto size = static_cast<std::uint64_t>(info.st_size);
  if (size == 0) return "an empty file";
  // The output's descriptor is write-only (an unnamed temporary, often): read through a
  // descriptor of its own. Without /proc, the check is left out rather than failing a video.
  const int in = ::open(("/proc/self/fd/" + std::to_string(fd)).c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) return {};
  std::string problem;
  switch (kind) {
    case VideoKind::kMp4: problem = check_mp4(in, size); break;
    case VideoKind::kWebm: problem = check_webm(in, size); break;
    case VideoKind::kGif: problem = check_gif(in, size); break;
  }
  ::close(in);
  return problem;
}

std::string ffmpeg_reason(std::string_view text) {
  // strerror's words for what a full or failing disk, or a pipe's reader that quit, makes.
  constexpr std::array kSystemErrors{"No space left on device", "Disk quota exceeded", "File too large",
                                     "Input/output error", "Broken pipe", "Read-only file system",
                                     "Permission denied"};
  std::string_view last, named;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find_first_of("\r\n", start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    while (!line.empty() && line.back() == ' ') line.remove_suffix(1);
    if (!line.empty()) {
      last = line;
      for (const char* e : kSystemErrors)
        if (line.find(e) != std::string_view::npos) named = line;
    }
    start = end + 1;
  }
  return std::string(named.empty() ? last : named);
}

}  // namespace cg::output
