// Image headers, read the way stb_image tells formats apart (the same tests, in the same order),
// so the format named here is the one stb will decode. The lower bounds on file sizes come from
// each format's best possible compression; they only ever refuse files that cannot be complete.
#include "image_header.hpp"

#include <algorithm>
#include <cstring>
#include <string>

namespace cg::image_header {

namespace {

using U64 = std::uint64_t;

// Products of header fields saturate instead of wrapping (a header may claim 2^32 x 2^32).
U64 mul(U64 a, U64 b) { return b != 0 && a > ~U64{0} / b ? ~U64{0} : a * b; }
U64 mul(U64 a, U64 b, U64 c) { return mul(mul(a, b), c); }
U64 add(U64 a, U64 b) { return a > ~U64{0} - b ? ~U64{0} : a + b; }
U64 ceil_div(U64 a, U64 b) { return a / b + (a % b != 0); }

struct Bytes {
  const ReadAt& read_at;
  U64 size;
  std::size_t read(U64 offset, unsigned char* out, std::size_t n) const { return read_at(offset, out, n); }

  // Fills `out` with `n` bytes at `offset`; false when the file is shorter.
  bool get(U64 offset, unsigned char* out, std::size_t n) const {
    return offset <= size && size - offset >= n && read_at(offset, out, n) == n;
  }
};

U64 be16(const unsigned char* p) { return (U64{p[0]} << 8) | p[1]; }
U64 be32(const unsigned char* p) { return (be16(p) << 16) | be16(p + 2); }
U64 le16(const unsigned char* p) { return (U64{p[1]} << 8) | p[0]; }
U64 le32(const unsigned char* p) { return (le16(p + 2) << 16) | le16(p); }

Header truncated_header(const char* format) {
  Header h;
  h.format = format;
  h.problem = "the file ends inside its header (truncated)";
  return h;
}

Header unsupported(const char* format, std::string why) {
  Header h;
  h.format = format;
  h.problem = std::move(why);
  return h;
}

// PNG: signature, then IHDR. Deflate compresses at best 1032:1, and every row holds
// ceil(width * bits per pixel / 8) bytes before compression.
Header png(const Bytes& b) {
  unsigned char p[33];
  if (!b.get(0, p, sizeof p)) return truncated_header("PNG");
  if (std::memcmp(p + 12, "IHDR", 4) != 0) return unsupported("PNG", "the file does not start with its IHDR header (corrupt)");
  Header h;
  h.format = "PNG";
  h.width = be32(p + 16);
  h.height = be32(p + 20);
  const unsigned depth = p[24], colour = p[25];
  const unsigned channels = colour == 0 ? 1 : colour == 2 ? 3 : colour == 3 ? 1 : colour == 4 ? 2 : colour == 6 ? 4 : 0;
  if (channels == 0 || (depth != 1 && depth != 2 && depth != 4 && depth != 8 && depth != 16))
    return unsupported("PNG", "the header's colour type " + std::to_string(colour) + " with bit depth " +
                                  std::to_string(depth) + " is not valid PNG (corrupt)");
  const U64 row = ceil_div(mul(h.width, channels, depth), 8);
  h.min_file_bytes = add(8 + 25 + 12 + 12, ceil_div(mul(h.height, row), 1032));
  // Every chunk up to IEND must fit in the file: stb_image grows its buffer for a chunk's data to
  // the length the chunk claims before reading it (a 102-byte file claiming a 2 GiB IDAT made it
  // ask for 2 GiB: found by fuzz_image_file). Chunks are at least 12 bytes, so the walk is short.
  for (U64 offset = 8; offset < b.size;) {
    unsigned char c[8];
    if (!b.get(offset, c, sizeof c)) {
      h.layout_problem = "the file ends inside the image data (truncated): it stops inside a chunk header";
      break;
    }
    const U64 length = be32(c), left = b.size - offset - 8;
    if (length > left || left - length < 4) {
      h.layout_problem = "the file ends inside the image data (truncated): a " +
                         std::string(reinterpret_cast<const char*>(c + 4), 4) + " chunk claims " +
                         std::to_string(length) + " bytes, " + std::to_string(left) + " are left";
      break;
    }
    if (std::memcmp(c + 4, "IEND", 4) == 0) break;
    offset += 12 + length;
  }
  return h;
}

// BMP: the file header and the DIB header; stb reads uncompressed and bit-field BMPs only.
Header bmp(const Bytes& b) {
  unsigned char p[34];
  if (!b.get(0, p, 26)) return truncated_header("BMP");
  const U64 dib = le32(p + 14);
  Header h;
  h.format = "BMP";
  U64 bpp = 0;
  if (dib == 12) {
    h.width = le16(p + 18);
    h.height = le16(p + 20);
    bpp = le16(p + 24);
  } else {
    if (!b.get(0, p, sizeof p)) return truncated_header("BMP");
    const auto w = static_cast<std::int32_t>(le32(p + 18)), ht = static_cast<std::int32_t>(le32(p + 22));
    h.width = w < 0 ? 0 : static_cast<U64>(w);
    h.height = ht < 0 ? U64{0} - static_cast<U64>(static_cast<std::int64_t>(ht)) : static_cast<U64>(ht);
    bpp = le16(p + 28);
    const U64 compression = le32(p + 30);
    if (compression == 1 || compression == 2)
      return unsupported("BMP", "run-length compressed BMP is not supported; save it uncompressed or as PNG");
    if (compression >= 4) return unsupported("BMP", "BMP holding JPEG or PNG data is not supported; save it as PNG");
  }
  if (bpp != 1 && bpp != 4 && bpp != 8 && bpp != 16 && bpp != 24 && bpp != 32)
    return unsupported("BMP", "BMP with " + std::to_string(bpp) + " bits a pixel is not supported");
  h.min_file_bytes = add(14 + 12, mul(h.height, ceil_div(mul(h.width, bpp), 8)));
  return h;
}

// GIF: the logical screen (stb decodes the first frame onto it). LZW with 12-bit codes emits at
// most about 4096 pixels per 1.5 bytes.
Header gif(const Bytes& b) {
  unsigned char p[10];
  if (!b.get(0, p, sizeof p)) return truncated_header("GIF");
  Header h;
  h.format = "GIF";
  h.width = le16(p + 6);
  h.height = le16(p + 8);
  h.min_file_bytes = add(13 + 10 + 1, ceil_div(mul(h.width, h.height), 2730));
  return h;
}

// PSD: the fixed header, then three sized sections, then the compression of the merged image:
// raw, or PackBits (a row-length table, and at best 128 bytes in every 2).
Header psd(const Bytes& b) {
  unsigned char p[26];
  if (!b.get(0, p, sizeof p)) return truncated_header("PSD");
  if (be16(p + 4) != 1) return unsupported("PSD", "only version 1 of the PSD format is supported");
  Header h;
  h.format = "PSD";
  const U64 channels = be16(p + 12);
  h.height = be32(p + 14);
  h.width = be32(p + 18);
  const U64 depth = be16(p + 22), mode = be16(p + 24);
  if (channels > 16) return unsupported("PSD", "a PSD with " + std::to_string(channels) + " channels is not supported");
  if (depth != 8 && depth != 16) return unsupported("PSD", "only 8- and 16-bit PSD images are supported");
  if (mode != 3) return unsupported("PSD", "only RGB PSD images are supported (this one is in colour mode " + std::to_string(mode) + ")");
  U64 at = 26;
  for (int section = 0; section < 3; ++section) {
    unsigned char len[4];
    if (!b.get(at, len, 4)) return truncated_header("PSD");
    at = add(at, 4 + be32(len));
  }
  unsigned char c[2];
  if (!b.get(at, c, 2)) return truncated_header("PSD");
  const U64 compression = be16(c);
  if (compression > 1) return unsupported("PSD", "this PSD's compression (" + std::to_string(compression) + ") is not supported");
  const U64 planes = std::max<U64>(channels, 1);
  const U64 data = compression == 0 ? mul(mul(h.width, h.height), planes, depth) / 8
                                    : mul(planes, h.height, 2 + 2 * ceil_div(h.width, 128));
  h.min_file_bytes = add(at + 2, data);
  return h;
}

// The position of the next marker at or after `at` in entropy-coded data (0xFF followed by a byte
// other than 0x00 (a stuffed 0xFF), a restart marker or another fill 0xFF), or the file's size.
U64 next_marker(const Bytes& b, U64 at) {
  unsigned char chunk[65536];
  bool after_ff = false;
  while (at < b.size) {
    const std::size_t n = static_cast<std::size_t>(std::min<U64>(sizeof chunk, b.size - at));
    if (b.read(at, chunk, n) != n) return b.size;
    for (std::size_t i = 0; i < n; ++i) {
      if (after_ff && chunk[i] != 0x00 && chunk[i] != 0xFF && !(chunk[i] >= 0xD0 && chunk[i] <= 0xD7))
        return at + i - 1;
      after_ff = chunk[i] == 0xFF;
    }
    at += n;
  }
  return b.size;
}

// A DHT segment's tables: stb_image 2.27 (Debian 12's) builds each into arrays of 256 codes
// without checking that a table's 16 counts add up to no more (a heap overflow, fixed upstream in
// 2.28), so such a table is refused here. Empty when the tables are fine.
std::string huffman_tables_problem(const Bytes& b, U64 at, U64 length, bool defined[2][4]) {
  unsigned char table[17];
  // As stb reads them: another table while any of the segment's length is left, however little.
  std::int64_t left = static_cast<std::int64_t>(length);
  while (left > 0) {
    // Past the end of the file stb reads zeros; so does this check.
    std::memset(table, 0, sizeof table);
    if (at < b.size) b.read(at, table, static_cast<std::size_t>(std::min<U64>(sizeof table, b.size - at)));
    if ((table[0] >> 4) > 1 || (table[0] & 15) > 3) return "a Huffman table header is corrupt";
    defined[table[0] >> 4][table[0] & 15] = true;
    U64 codes = 0;
    for (int i = 1; i <= 16; ++i) codes += table[i];
    if (codes > 256) return "a Huffman table claims " + std::to_string(codes) + " codes, more than 256 (corrupt)";
    at += 17 + codes;
    left -= static_cast<std::int64_t>(17 + codes);
  }
  return {};
}

// A scan's tables: stb_image 2.27 decodes with whatever table a scan names, and one the file never
// defined is uninitialised memory (its assertion fails, or it reads past its tables). Empty when
// every table the scan uses was defined before it. A baseline scan uses both tables of each of its
// components, whatever its spectral range says; a progressive one only the DC table in a first DC
// scan, and only the AC table in an AC scan.
std::string scan_tables_problem(const Bytes& b, U64 at, const bool defined[2][4], bool progressive) {
  unsigned char header[1 + 4 * 2 + 3];
  std::memset(header, 0, sizeof header);
  if (at < b.size) b.read(at, header, static_cast<std::size_t>(std::min<U64>(sizeof header, b.size - at)));
  const unsigned components = header[0];
  if (components < 1 || components > 4) return {};  // stb refuses it itself
  const unsigned char* tail = header + 1 + 2 * components;
  const unsigned first = tail[0], last = tail[1], high = tail[2] >> 4;
  for (unsigned k = 0; k < components; ++k) {
    const unsigned dc = header[2 + 2 * k] >> 4, ac = header[2 + 2 * k] & 15;
    if (dc > 3 || ac > 3) return {};  // stb refuses it itself
    const bool uses_dc = !progressive || (first == 0 && high == 0), uses_ac = !progressive || last > 0;
    if (uses_dc && !defined[0][dc])
      return "a scan uses DC Huffman table " + std::to_string(dc) + ", which the file never defined (corrupt)";
    if (uses_ac && !defined[1][ac])
      return "a scan uses AC Huffman table " + std::to_string(ac) + ", which the file never defined (corrupt)";
  }
  return {};
}

// JPEG: markers up to the frame header (SOFn). stb decodes baseline and progressive Huffman
// JPEGs. The component of full resolution has ceil(w/8) x ceil(h/8) blocks, and its first (DC)
// scan spends at least one bit on each. After the frame header the scans are counted: each one
// costs a pass over every block, and a few bytes of EOB runs make one, so a file of many scans
// would take hours to decode; real progressive files have about ten.
Header jpeg(const Bytes& b) {
  Header frame;  // set once the frame header is read
  std::uint64_t scans = 0;
  bool tables[2][4] = {};  // Huffman tables defined so far: [DC or AC][id]
  bool progressive = false;  // the frame header is SOF2
  U64 at = 2;
  for (int segment = 0;; ++segment) {
    if (segment == 1000000) return unsupported("JPEG", "more than a million marker segments (corrupt)");
    unsigned char m[2];
    if (!b.get(at, m, 2)) break;
    if (m[0] != 0xFF) {
      if (frame.format.empty()) return unsupported("JPEG", "a marker is missing before the frame header (corrupt)");
      at = next_marker(b, at);  // junk between segments: stb skips it to the next marker too
      continue;
    }
    const unsigned marker = m[1];
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) {  // no length
      at += 2;
      continue;
    }
    if (marker == 0xD9) break;  // end of image
    if (marker == 0xDA && frame.format.empty())
      return unsupported("JPEG", "the image data starts before any frame header (corrupt)");
    unsigned char s[8];
    if (!b.get(at + 2, s, 2)) break;
    const U64 length = be16(s);
    if (length < 2) return unsupported("JPEG", "a marker segment has a bad length (corrupt)");
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof && frame.format.empty()) {
      if (marker != 0xC0 && marker != 0xC1 && marker != 0xC2)
        return unsupported("JPEG", "lossless, hierarchical and arithmetic-coded JPEGs are not supported; save it as a "
                                   "baseline or progressive JPEG, or as PNG");
      if (!b.get(at + 2, s, 8)) return unsupported("JPEG", "the file ends inside its frame header (truncated)");
      frame.format = "JPEG";
      progressive = marker == 0xC2;
      frame.height = be16(s + 3);
      frame.width = be16(s + 5);
      if (frame.height == 0)
        return unsupported("JPEG", "a JPEG whose height comes after the image data (DNL) is not supported");
      frame.min_file_bytes = add(at + 2 + length, ceil_div(mul(ceil_div(frame.width, 8), ceil_div(frame.height, 8)), 8));
    }
    if (marker == 0xC4) {
      const std::string why = huffman_tables_problem(b, at + 4, length - 2, tables);
      if (!why.empty()) return unsupported("JPEG", why);
    }
    if (marker == 0xDA) {
      const std::string why = scan_tables_problem(b, at + 4, tables, progressive);
      if (!why.empty()) return unsupported("JPEG", why);
    }
    at += 2 + length;
    if (marker == 0xDA) {
      if (++scans > kMaxJpegScans)
        return unsupported("JPEG", "it has more than " + std::to_string(kMaxJpegScans) +
                                       " scans (a progressive JPEG has about 10); a file built to take hours to decode");
      at = next_marker(b, at);
    }
  }
  if (frame.format.empty()) return unsupported("JPEG", "the file ends before its frame header (truncated)");
  return frame;
}

bool pnm_space(unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

// Binary PGM/PPM (P5, P6): text header "P6 <width> <height> <maxval>" (comments allowed), one
// whitespace, then the samples, uncompressed.
Header pnm(const Bytes& b) {
  unsigned char p[4096];
  const std::size_t n = static_cast<std::size_t>(std::min<U64>(b.size, sizeof p));
  if (!b.get(0, p, n)) return truncated_header("PNM");
  std::size_t i = 2;
  U64 values[3] = {0, 0, 0};
  for (U64& v : values) {
    for (;;) {
      while (i < n && pnm_space(p[i])) ++i;
      if (i < n && p[i] == '#') {
        while (i < n && p[i] != '\n' && p[i] != '\r') ++i;
        continue;
      }
      break;
    }
    const std::size_t begin = i;
    while (i < n && p[i] >= '0' && p[i] <= '9' && i - begin < 10) v = v * 10 + (p[i++] - '0');
    if (i == begin || i >= n) return truncated_header("PNM");
    if (p[i] >= '0' && p[i] <= '9') return unsupported("PNM", "a number in the header has more than 10 digits (corrupt)");
  }
  Header h;
  h.format = "PNM";
  h.width = values[0];
  h.height = values[1];
  if (values[2] == 0 || values[2] > 65535)
    return unsupported("PNM", "the header's maximum sample value " + std::to_string(values[2]) + " is outside 1..65535");
  // stb_image 2.27 reads 16-bit samples into a buffer it then treats as 8-bit when it adds the
  // alpha channel (a heap over-read, fixed upstream in 2.28).
  if (values[2] > 255)
    return unsupported("PNM", "16-bit PGM/PPM is not supported; save it with 8-bit samples, or as PNG");
  const U64 channels = p[1] == '6' ? 3 : 1, bytes = 1;
  h.min_file_bytes = add(i + 1, mul(mul(h.width, h.height), channels, bytes));
  return h;
}

// TGA has no signature: stb accepts a header whose fields look plausible, and tries it last.
Header tga(const Bytes& b) {
  unsigned char p[18];
  if (!b.get(0, p, sizeof p)) return {};
  const unsigned map_type = p[1], type = p[2], bpp = p[16];
  if (map_type > 1) return {};
  if (map_type == 1) {
    if (type != 1 && type != 9) return {};
    if (p[7] != 8 && p[7] != 15 && p[7] != 16 && p[7] != 24 && p[7] != 32) return {};
    if (bpp != 8 && bpp != 16) return {};
  } else if (type != 2 && type != 3 && type != 10 && type != 11) {
    return {};
  }
  if (bpp != 8 && bpp != 15 && bpp != 16 && bpp != 24 && bpp != 32) return {};
  Header h;
  h.format = "TGA";
  h.width = le16(p + 12);
  h.height = le16(p + 14);
  if (h.width == 0 || h.height == 0) return {};
  const U64 pixel = ceil_div(bpp, 8);
  const U64 map = map_type == 1 ? le16(p + 5) * ceil_div(p[7], 8) : 0;
  const U64 pixels = mul(h.width, h.height);
  // Raw: every pixel; run-length: at best one header byte and one pixel per 128 pixels.
  const U64 data = type >= 9 ? mul(ceil_div(pixels, 128), 1 + pixel) : mul(pixels, pixel);
  h.min_file_bytes = add(18 + p[0] + map, data);
  return h;
}

}  // namespace

Header read_header(const ReadAt& read_at, std::uint64_t file_size) {
  const Bytes b{read_at, file_size};
  unsigned char magic[92] = {};
  const std::size_t n = read_at(0, magic, static_cast<std::size_t>(std::min<U64>(file_size, sizeof magic)));
  const auto starts = [&](const char* s, std::size_t len) { return n >= len && std::memcmp(magic, s, len) == 0; };
  if (starts("\x89PNG\r\n\x1a\n", 8)) return png(b);
  if (starts("BM", 2)) return bmp(b);
  if (starts("GIF87a", 6) || starts("GIF89a", 6)) return gif(b);
  if (starts("8BPS", 4)) return psd(b);
  if (starts("\x53\x80\xF6\x34", 4) && n >= 92 && std::memcmp(magic + 88, "PICT", 4) == 0)
    return unsupported("Softimage PIC", "Softimage PIC images are not supported; convert it to PNG");
  if (starts("\xFF\xD8", 2)) return jpeg(b);
  if (starts("P5", 2) || starts("P6", 2)) return pnm(b);
  if (starts("P1", 2) || starts("P2", 2) || starts("P3", 2) || starts("P4", 2))
    return unsupported("PNM", "text (P1-P3) and bitmap (P4) PNM files are not supported; save it as binary PPM/PGM or PNG");
  if (starts("#?RADIANCE", 10) || starts("#?RGBE", 6))
    return unsupported("Radiance HDR", "HDR images are not supported as textures; convert it to PNG");
  return tga(b);
}

}  // namespace cg::image_header
