#include "cg/mesh.hpp"

#include <algorithm>
#include <cstring>
#include <string_view>
#include <unordered_map>

namespace cg {

Mesh expand(const Mesh& mesh) {
  if (!mesh.indexed()) return mesh;
  Mesh out;
  out.attributes = mesh.attributes;
  out.vertices.reserve(mesh.indices.size());
  for (std::uint32_t i : mesh.indices) out.vertices.push_back(mesh.vertices[i]);
  return out;
}

Mesh weld_identical(const Mesh& mesh) {
  struct Hash {
    std::size_t operator()(const Vertex& v) const {
      return std::hash<std::string_view>{}(
          std::string_view(reinterpret_cast<const char*>(&v), sizeof(Vertex)));
    }
  };
  static_assert(sizeof(Vertex) == 8 * sizeof(float), "Vertex must have no padding to be hashed");
  Mesh out;
  out.attributes = mesh.attributes;
  std::unordered_map<Vertex, std::uint32_t, Hash> seen;
  const std::size_t corners = mesh.triangle_count() * 3;
  out.indices.reserve(corners);
  for (std::size_t k = 0; k < corners; ++k) {
    const Vertex& v = mesh.corner(k / 3, static_cast<int>(k % 3));
    auto [it, inserted] = seen.try_emplace(v, static_cast<std::uint32_t>(out.vertices.size()));
    if (inserted) out.vertices.push_back(v);
    out.indices.push_back(it->second);
  }
  return out;
}

namespace {

// Room for `more` elements, growing geometrically: many appends copy each element O(1) times
// (reserving exactly the new size each time copied every earlier part again: quadratic).
template <typename Vector>
void make_room(Vector& v, std::size_t more) {
  if (v.capacity() - v.size() < more) v.reserve(std::max(v.size() + more, 2 * v.capacity()));
}

}  // namespace

void append(Mesh& into, const Mesh& part) {
  const auto offset = static_cast<std::uint32_t>(into.vertices.size());
  make_room(into.vertices, part.vertices.size());
  make_room(into.indices, part.indices.size());
  into.vertices.insert(into.vertices.end(), part.vertices.begin(), part.vertices.end());
  for (std::uint32_t i : part.indices) into.indices.push_back(i + offset);
}

void Bounds::add(const glm::vec3& p) {
  if (empty) {
    min = max = p;
    empty = false;
  } else {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
}

Bounds transformed(const Bounds& local, const glm::mat4& m) {
  Bounds out;
  if (local.empty) return out;
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 p((c & 1) ? local.max.x : local.min.x, (c & 2) ? local.max.y : local.min.y,
                      (c & 4) ? local.max.z : local.min.z);
    out.add(glm::vec3(m * glm::vec4(p, 1.0f)));
  }
  return out;
}

Bounds bounds_of(const Mesh& mesh) {
  Bounds b;
  for (const Vertex& v : mesh.vertices) b.add(v.position);
  return b;
}

}  // namespace cg
