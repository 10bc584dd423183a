#include "import_parts.hpp"

#include <cmath>

#include <stb/stb_image.h>

#include "cg/error.hpp"

namespace cg::import::detail {

void fail(const std::string& name, const std::string& why) { throw UserError(SourcePos{name, 0}, why); }

Image decode_image(std::span<const std::uint8_t> bytes, const std::string& name) {
  if (bytes.empty() || bytes.size() > 0x7fffffffu) fail(name, "image data is empty or larger than 2 GiB");
  const int size = static_cast<int>(bytes.size());
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(bytes.data(), size, &w, &h, &channels))
    fail(name, std::string("not an image this engine can read (") + stbi_failure_reason() + ")");
  if (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide)
    fail(name, "image is " + std::to_string(w) + "x" + std::to_string(h) + "; the limit is " +
                   std::to_string(kMaxImageSide) + " pixels a side");
  unsigned char* data = stbi_load_from_memory(bytes.data(), size, &w, &h, &channels, 4);
  if (!data) fail(name, std::string("cannot decode image (") + stbi_failure_reason() + ")");
  Image image;
  image.width = w;
  image.height = h;
  image.pixels.assign(data, data + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  stbi_image_free(data);
  return image;
}

void PartBuilder::add(int material, const Mesh& triangles) {
  triangles_ += triangles.triangle_count();
  if (triangles_ > kMaxTriangles)
    fail(name_, "the model expands to more than " + std::to_string(kMaxTriangles) +
                    " triangles (its meshes times the nodes that draw them)");
  for (const Vertex& v : triangles.vertices)
    for (float x : {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z, v.uv.x, v.uv.y})
      if (!std::isfinite(x)) fail(name_, "vertex data holds a NaN or an infinite number");
  auto [it, inserted] = slot_.try_emplace(material, parts_.size());
  if (inserted) {
    parts_.emplace_back();
    parts_.back().material = material;
    parts_.back().mesh.attributes = kPosition | kNormal;
  }
  Part& part = parts_[it->second];
  part.mesh.attributes |= triangles.attributes & kTexCoord;
  append(part.mesh, triangles);
}

std::vector<Part> PartBuilder::finish() {
  if (parts_.empty()) fail(name_, "the file holds no triangles");
  return std::move(parts_);
}

}  // namespace cg::import::detail
