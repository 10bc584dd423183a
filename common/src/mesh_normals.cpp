#include "cg/mesh_normals.hpp"

#include <cmath>

namespace cg {

namespace {

bool usable(const glm::vec3& n) {
  const float len2 = glm::dot(n, n);
  return std::isfinite(len2) && len2 > 1e-24f;
}

glm::vec3 face_normal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  return glm::cross(b - a, c - a);  // length = twice the area: an area weight for free
}

}  // namespace

void fill_smooth_normals(Mesh& mesh) {
  const bool had = mesh.attributes & kNormal;
  std::vector<glm::vec3> sum(mesh.vertices.size(), glm::vec3(0.0f));
  const std::size_t triangles = mesh.triangle_count();
  for (std::size_t t = 0; t < triangles; ++t) {
    std::size_t id[3];
    for (int c = 0; c < 3; ++c) id[c] = mesh.indexed() ? mesh.indices[3 * t + c] : 3 * t + c;
    const glm::vec3 n = face_normal(mesh.vertices[id[0]].position, mesh.vertices[id[1]].position,
                                    mesh.vertices[id[2]].position);
    if (!usable(n)) continue;
    for (std::size_t i : id) sum[i] += n;
  }
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    glm::vec3& n = mesh.vertices[i].normal;
    if (had && usable(n)) n = glm::normalize(n);
    else n = usable(sum[i]) ? glm::normalize(sum[i]) : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  mesh.attributes |= kNormal;
}

Mesh with_flat_normals(const Mesh& mesh) {
  Mesh out = expand(mesh);
  for (std::size_t k = 0; k + 2 < out.vertices.size(); k += 3) {
    const glm::vec3 n = face_normal(out.vertices[k].position, out.vertices[k + 1].position,
                                    out.vertices[k + 2].position);
    const glm::vec3 unit = usable(n) ? glm::normalize(n) : glm::vec3(0.0f, 1.0f, 0.0f);
    for (int c = 0; c < 3; ++c) out.vertices[k + c].normal = unit;
  }
  out.attributes |= kNormal;
  return out;
}

}  // namespace cg
