#pragma once
// The one mesh type every room shares.
//
// Invariants:
//  - indices empty  => a triangle list: vertices.size() % 3 == 0, triangle k is vertices 3k..3k+2.
//  - indices filled => indices.size() % 3 == 0 and every index < vertices.size().
//  - Front faces are counter-clockwise seen from outside; normals are unit length where present.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace cg {

// Which per-vertex attributes carry data. Position is always present.
enum Attribute : unsigned {
  kPosition = 1u << 0,
  kNormal = 1u << 1,
  kTexCoord = 1u << 2,
  kAllAttributes = kPosition | kNormal | kTexCoord,
};

struct Vertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f};
  glm::vec2 uv{0.0f};

  bool operator==(const Vertex&) const = default;
};

struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  unsigned attributes = kAllAttributes;

  bool indexed() const { return !indices.empty(); }
  std::size_t triangle_count() const {
    return (indexed() ? indices.size() : vertices.size()) / 3;
  }
  // Vertex of corner `c` (0..2) of triangle `t`, whichever form the mesh is in.
  const Vertex& corner(std::size_t t, int c) const {
    return indexed() ? vertices[indices[3 * t + c]] : vertices[3 * t + c];
  }
};

// The same triangles as a plain list (no sharing).
Mesh expand(const Mesh& mesh);
// Shares vertices whose attributes are bit-identical; keeps triangle order.
Mesh weld_identical(const Mesh& mesh);
// Appends `part` to `into` (both indexed), offsetting its indices.
void append(Mesh& into, const Mesh& part);

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  bool empty = true;

  void add(const glm::vec3& p);
  glm::vec3 centre() const { return (min + max) * 0.5f; }
};
Bounds bounds_of(const Mesh& mesh);
// The box around `local`'s eight corners moved by `m` (empty stays empty).
Bounds transformed(const Bounds& local, const glm::mat4& m);

}  // namespace cg
