#pragma once
// Internal to the importers (common/src/import): what every format's reader shares.
#include <map>
#include <span>
#include <string>

#include "cg/import.hpp"

namespace cg::import::detail {

// Throws UserError naming the file: "name: why".
[[noreturn]] void fail(const std::string& name, const std::string& why);

// Images held in memory are decoded by cg::decode_image (cg/image.hpp): the same header checks
// and decoder as texture files.

// Collects triangles into one part per material, keeping the file's order within each part.
class PartBuilder {
 public:
  explicit PartBuilder(const std::string& name) : name_(name) {}
  // `triangles` is indexed, with normals. Throws when the file would exceed kMaxTriangles.
  void add(int material, const Mesh& triangles);
  // The parts, in the order their materials first appeared; throws when there are none.
  std::vector<Part> finish();

 private:
  std::string name_;
  std::map<int, std::size_t> slot_;  // material -> index in parts_
  std::vector<Part> parts_;
  std::uint64_t triangles_ = 0;
};

// Wavefront OBJ through assimp (assimp_import.cpp), PLY and STL likewise; glTF (gltf_import.cpp).
Model read_with_assimp(std::span<const std::uint8_t> bytes, Format format, const std::string& name);
Model read_gltf(std::span<const std::uint8_t> bytes, bool binary, const std::string& name);

}  // namespace cg::import::detail
