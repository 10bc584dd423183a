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
  const std::string text = read_file(path, kMaxFileBytes, "model file");
  return parse_model(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()), format, path);
}

}  // namespace cg::import
