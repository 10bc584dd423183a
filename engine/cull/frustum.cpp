#include "cull/frustum.hpp"

#include <algorithm>
#include <cmath>

namespace cg::cull {

namespace {

// Relative slack for float rounding in the radius and in the plane distances: far larger than
// the few ulps either can be off, far smaller than anything visible.
constexpr float kSlack = 1e-4f;

}  // namespace

Sphere bounding_sphere(const Mesh& mesh) {
  if (mesh.vertices.empty()) return {};
  const Bounds box = bounds_of(mesh);
  const glm::vec3 centre = box.centre();
  float farthest = 0.0f;
  for (const Vertex& v : mesh.vertices) {
    const glm::vec3 d = v.position - centre;
    farthest = std::max(farthest, glm::dot(d, d));
  }
  const float scale = std::max({std::abs(centre.x), std::abs(centre.y), std::abs(centre.z), 1e-30f});
  return {centre, std::sqrt(farthest) * (1.0f + kSlack) + scale * kSlack};
}

float stretch_bound(const glm::mat4& m) {
  // The spectral norm of the 3x3 linear part A is sqrt(largest eigenvalue of A^T A); by
  // Gershgorin that eigenvalue is at most the largest absolute row sum of A^T A. For A = R S
  // (rotation times scale) A^T A is diagonal and the bound is exact.
  const glm::vec3 c[3] = {glm::vec3(m[0]), glm::vec3(m[1]), glm::vec3(m[2])};
  float largest = 0.0f;
  for (int i = 0; i < 3; ++i) {
    float row = 0.0f;
    for (int j = 0; j < 3; ++j) row += std::abs(glm::dot(c[i], c[j]));
    largest = std::max(largest, row);
  }
  return std::sqrt(largest);
}

Sphere transformed(const Sphere& sphere, const glm::mat4& world) {
  if (sphere.empty()) return sphere;
  const glm::vec3 centre = glm::vec3(world * glm::vec4(sphere.centre, 1.0f));
  return {centre, sphere.radius * stretch_bound(world) * (1.0f + kSlack)};
}

Frustum::Frustum(const glm::mat4& vp) {
  // Gribb and Hartmann: with rows r_i of the matrix, the clip plane -w <= x is r_3 + r_0 >= 0,
  // x <= w is r_3 - r_0 >= 0, and so on for y and z (glm stores columns: row i is m[k][i]).
  auto row = [&](int i) { return glm::vec4(vp[0][i], vp[1][i], vp[2][i], vp[3][i]); };
  const glm::vec4 w = row(3);
  planes_ = {w + row(0), w - row(0), w + row(1), w - row(1), w + row(2), w - row(2)};
  for (glm::vec4& p : planes_) {
    const float length = glm::length(glm::vec3(p));
    if (length > 0.0f) p /= length;
  }
}

bool Frustum::outside(const Sphere& sphere) const {
  if (sphere.empty()) return true;  // nothing to draw
  const glm::vec3 c = sphere.centre;
  const float slack = kSlack * (sphere.radius + std::abs(c.x) + std::abs(c.y) + std::abs(c.z));
  for (const glm::vec4& p : planes_) {
    const float distance = p.x * c.x + p.y * c.y + p.z * c.z + p.w;
    // Written so that NaN anywhere compares false: never outside.
    if (distance < -(sphere.radius + slack)) return true;
  }
  return false;
}

}  // namespace cg::cull
