// Which importer reads which file (cg/import.hpp).
#include "cg/import.hpp"

#include <cstring>

#include "cg/error.hpp"
#include "cg/input_file.hpp"
#include "cg/text.hpp"
#include "import_parts.hpp"

namespace cg::import {

namespace {

// Largest model file read: the glTF reader's limit (it counts bytes in 32 bits), for all.
constexpr std::uint64_t kMaxFileBytes = 0x7fffffffu;

bool has_suffix(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && iequals(std::string_view(s).substr(s.size() - suffix.size()), suffix);
}

bool starts_with_glb_magic(std::span<const std::uint8_t> b) {
  return b.size() >= 4 && std::memcmp(b.data(), "glTF", 4) == 0;
}

}  // namespace

std::optional<Format> format_for_path(const std::string& path) {
  if (has_suffix(path, ".glb")) return Format::kGlb;
  if (has_suffix(path, ".gltf")) return Format::kGltf;
  if (has_suffix(path, ".ply")) return Format::kPly;
  if (has_suffix(path, ".stl")) return Format::kStl;
  if (has_suffix(path, ".obj")) return Format::kObj;
  return std::nullopt;
}

Model parse_model(std::span<const std::uint8_t> bytes, Format format, const std::string& name) {
  if (bytes.empty()) detail::fail(name, "model file is empty");
  switch (format) {
    case Format::kGlb:
      if (!starts_with_glb_magic(bytes))
        detail::fail(name, "not a glTF binary (a .glb starts with \"glTF\")");
      return detail::read_gltf(bytes, true, name);
    case Format::kGltf:
      // A .glb under a .gltf name is still read.
      return detail::read_gltf(bytes, starts_with_glb_magic(bytes), name);
    default:
      return detail::read_with_assimp(bytes, format, name);
  }
}

Model read_model(const std::string& path, Format format) {
  // Regular files only, refused from their size past the limit (cg/input_file.hpp).
  InputFile in(path, "model file", kMaxFileBytes);
  // A glTF's first bytes are looked at before the rest is read: a 2 GiB file of anything else
  // (zeros, say) is refused at once instead of after reading it all.
  std::uint8_t head[12] = {};
  const std::size_t got = in.read_at(0, head, sizeof head);
  const std::span<const std::uint8_t> first(head, got);
  if (got > 0 && (format == Format::kGlb || format == Format::kGltf)) {
    if (starts_with_glb_magic(first)) {
      std::uint32_t length = 0;
      if (got == 12) std::memcpy(&length, head + 8, 4);
      if (got == 12 && length > in.size())
        detail::fail(path, "not a valid glTF binary: its header gives " + std::to_string(length) +
                               " bytes, the file holds " + std::to_string(in.size()) + " (truncated?)");
    } else if (format == Format::kGlb) {
      detail::fail(path, "not a glTF binary (a .glb starts with \"glTF\")");
    } else if (head[0] != '{' && head[0] != ' ' && head[0] != '\t' && head[0] != '\n' && head[0] != '\r' &&
               head[0] != 0xEF) {  // 0xEF: a UTF-8 byte order mark
      detail::fail(path, "not a valid glTF file: a .gltf is JSON, which starts with '{'");
    }
  }
  const std::string bytes = in.read_all();
  return parse_model(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), format, path);
}

}  // namespace cg::import
