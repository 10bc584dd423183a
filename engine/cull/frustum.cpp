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

namespace {

// Signed distances of c to the six planes.
std::array<float, 6> distances(const std::array<glm::vec4, 6>& planes, const glm::vec3& c) {
  std::array<float, 6> d;
  for (std::size_t k = 0; k < 6; ++k) d[k] = planes[k].x * c.x + planes[k].y * c.y + planes[k].z * c.z + planes[k].w;
  return d;
}

// Whether a sphere of `radius` at c, d its distances, lies wholly outside some plane. Written
// so that NaN anywhere compares false: never outside.
bool beyond_a_plane(const std::array<float, 6>& d, const glm::vec3& c, float radius) {
  const float slack = kSlack * (radius + std::abs(c.x) + std::abs(c.y) + std::abs(c.z));
  for (float distance : d)
    if (distance < -(radius + slack)) return true;
  return false;
}

}  // namespace

bool Frustum::outside(const Sphere& sphere) const {
  if (sphere.empty()) return true;  // nothing to draw
  return beyond_a_plane(distances(planes_, sphere.centre), sphere.centre, sphere.radius);
}

bool Frustum::outside(const Sphere& local, const glm::mat4& world) const {
  if (local.empty()) return true;
  const glm::vec3 c = glm::vec3(world * glm::vec4(local.centre, 1.0f));  // as transformed() has it
  const std::array<float, 6> d = distances(planes_, c);
  // A centre inside (or on) every plane is inside, whatever the radius (>= 0, or NaN: never
  // outside); only a centre outside some plane needs the radius, and its stretch bound.
  if (!std::any_of(d.begin(), d.end(), [](float x) { return x < 0.0f; })) return false;
  return beyond_a_plane(d, c, local.radius * stretch_bound(world) * (1.0f + kSlack));
}

}  // namespace cg::cull
