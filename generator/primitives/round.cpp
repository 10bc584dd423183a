// Primitives of revolution about Y: sphere, cone, cylinder, torus, ring.
#include <cmath>
#include <vector>

#include "grid.hpp"
#include "primitives.hpp"

namespace cg::primitives {

namespace {

constexpr double kTau = 6.283185307179586476925;

// Unit direction in the XZ plane at slice i of `slices`, measured from +Z towards +X. Uses i mod
// slices so the seam's two copies have bit-identical positions.
glm::vec3 around(int i, int slices) {
  const double a = kTau * static_cast<double>(i % slices) / slices;
  return {static_cast<float>(std::sin(a)), 0.0f, static_cast<float>(std::cos(a))};
}

float frac(int i, int n) { return static_cast<float>(i) / static_cast<float>(n); }

// A flat disc at height y facing up (+Y) or down (-Y): a centre fan, with the texture's
// inscribed circle mapped onto it (seen from its front, +X to the right).
void add_disc(Mesh& mesh, float radius, float y, bool facing_up, int slices) {
  const glm::vec3 normal(0.0f, facing_up ? 1.0f : -1.0f, 0.0f);
  const auto centre = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.push_back({{0.0f, y, 0.0f}, normal, {0.5f, 0.5f}});
  for (int i = 0; i <= slices; ++i) {
    const glm::vec3 d = around(i, slices);
    // Seen from above, +X is right and -Z is up in the image; from below, +X right and +Z up.
    const glm::vec2 uv(0.5f + 0.5f * d.x, facing_up ? 0.5f - 0.5f * d.z : 0.5f + 0.5f * d.z);
    mesh.vertices.push_back({radius * d + glm::vec3(0.0f, y, 0.0f), normal, uv});
  }
  for (int i = 0; i < slices; ++i) {
    const std::uint32_t a = centre + 1 + static_cast<std::uint32_t>(i);
    // Increasing i turns from +Z towards +X: counter-clockwise seen from above.
    if (facing_up) mesh.indices.insert(mesh.indices.end(), {centre, a, a + 1});
    else mesh.indices.insert(mesh.indices.end(), {centre, a + 1, a});
  }
}

// The lateral surface of a cone frustum from (radius0 at y0) to (radius1 at y1); radius1 == 0
// makes an apex, whose collapsed row takes the normal of each cell's middle.
void add_side(Mesh& mesh, float radius0, float y0, float radius1, float y1, int slices, int stacks) {
  const float slope = (radius0 - radius1) / (y1 - y0);  // outward normal ~ (dir, slope) normalised
  const bool apex = radius1 == 0.0f;
  add_grid(mesh, slices, stacks, apex ? Collapse::kTopRow : Collapse::kNone, [&](int i, int j) {
    const float v = frac(j, stacks);
    const float r = radius0 + (radius1 - radius0) * v;
    const float y = y0 + (y1 - y0) * v;
    const glm::vec3 d = around(i, slices);
    float u = frac(i, slices);
    glm::vec3 nd = d;
    if (apex && j == stacks) {  // the apex: one vertex per cell, normal at the cell's middle
      const double middle = collapsed_cell_middle(i, slices, true);
      const double a = kTau * middle / slices;
      nd = {static_cast<float>(std::sin(a)), 0.0f, static_cast<float>(std::cos(a))};
      u = static_cast<float>(middle / slices);
    }
    const glm::vec3 normal = glm::normalize(glm::vec3(nd.x, slope, nd.z));
    return Vertex{r * d + glm::vec3(0.0f, y, 0.0f), normal, {u, v}};
  });
}

}  // namespace

Mesh sphere(float radius, int slices, int stacks) {
  Mesh mesh;
  const std::size_t s = static_cast<std::size_t>(slices), t = static_cast<std::size_t>(stacks);
  reserve(mesh, (s + 1) * (t + 1), 2 * s * (t - 1));
  // The same sines and cosines as computing them at every vertex, computed once a column and
  // once a row (a million vertices need two thousand, not two million).
  std::vector<double> sin_lon(s), cos_lon(s);
  for (std::size_t i = 0; i < s; ++i) {
    const double lon = kTau * static_cast<double>(i) / slices;
    sin_lon[i] = std::sin(lon), cos_lon[i] = std::cos(lon);
  }
  int row = -1;
  double sin_lat = 0, cos_lat = 0;
  add_grid(mesh, slices, stacks, Collapse::kBoth, [&](int i, int j) {
    const bool pole = j == 0 || j == stacks;
    if (j != row) {
      const double lat = -kTau / 4 + kTau / 2 * j / stacks;
      sin_lat = std::sin(lat), cos_lat = std::cos(lat), row = j;
    }
    const std::size_t column = static_cast<std::size_t>(i % slices);
    const glm::vec3 n = pole ? glm::vec3(0.0f, j == 0 ? -1.0f : 1.0f, 0.0f)
                             : glm::vec3(static_cast<float>(cos_lat * sin_lon[column]),
                                         static_cast<float>(sin_lat),
                                         static_cast<float>(cos_lat * cos_lon[column]));
    // At a pole every copy sits on the axis; its u is its cell's middle so the texture does not
    // twist towards the seam.
    const float u = pole ? static_cast<float>(collapsed_cell_middle(i, slices, j == stacks) / slices)
                         : frac(i, slices);
    return Vertex{radius * n, n, {u, frac(j, stacks)}};
  });
  return mesh;
}

Mesh cone(float radius, float height, int slices, int stacks) {
  Mesh mesh;
  const std::size_t s = static_cast<std::size_t>(slices), t = static_cast<std::size_t>(stacks);
  reserve(mesh, (s + 2) + (s + 1) * (t + 1), 2 * s * t);
  add_disc(mesh, radius, 0.0f, false, slices);
  add_side(mesh, radius, 0.0f, 0.0f, height, slices, stacks);
  return mesh;
}

Mesh cylinder(float radius, float height, int slices, int stacks) {
  Mesh mesh;
  const std::size_t s = static_cast<std::size_t>(slices), t = static_cast<std::size_t>(stacks);
  reserve(mesh, 2 * (s + 2) + (s + 1) * (t + 1), 2 * s + 2 * s * t);
  const float h = height / 2;
  add_disc(mesh, radius, -h, false, slices);
  add_side(mesh, radius, -h, radius, h, slices, stacks);
  add_disc(mesh, radius, h, true, slices);
  return mesh;
}

Mesh torus(float radius, float tube_radius, int slices, int stacks) {
  Mesh mesh;
  const std::size_t s = static_cast<std::size_t>(slices), t = static_cast<std::size_t>(stacks);
  reserve(mesh, (s + 1) * (t + 1), 2 * s * t);
  add_grid(mesh, slices, stacks, Collapse::kNone, [&](int i, int j) {
    const glm::vec3 d = around(i, slices);
    const double phi = kTau * (j % stacks) / stacks;
    const float c = static_cast<float>(std::cos(phi)), s = static_cast<float>(std::sin(phi));
    const glm::vec3 normal(c * d.x, s, c * d.z);
    return Vertex{radius * d + tube_radius * normal, normal, {frac(i, slices), frac(j, stacks)}};
  });
  return mesh;
}

Mesh ring(float inner_radius, float outer_radius, int slices) {
  Mesh mesh;
  for (bool up : {true, false}) {
    const glm::vec3 normal(0.0f, up ? 1.0f : -1.0f, 0.0f);
    // The grid's "up" (j) runs outward. Seen from above, increasing slice turns counter-clockwise,
    // which is "left" for an outward "up": the upper face walks the slices backwards.
    // An inner radius of 0 is a disc: its centre row is collapsed, one triangle a cell.
    const Collapse centre = inner_radius == 0.0f ? Collapse::kBottomRow : Collapse::kNone;
    add_grid(mesh, slices, 1, centre, [&](int i, int j) {
      const int k = up ? slices - i : i;
      const glm::vec3 d = around(k, slices);
      const float r = j == 0 ? inner_radius : outer_radius;
      return Vertex{r * d, normal, {static_cast<float>(j), frac(k, slices)}};
    });
  }
  return mesh;
}

}  // namespace cg::primitives
