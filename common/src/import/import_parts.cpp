#include "import_parts.hpp"

#include <cmath>

#include "cg/error.hpp"

namespace cg::import::detail {

void fail(const std::string& name, const std::string& why) { throw UserError(SourcePos{name, 0}, why); }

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
