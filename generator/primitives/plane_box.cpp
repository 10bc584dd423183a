#include "grid.hpp"
#include "primitives.hpp"

namespace cg::primitives {

namespace {

// One flat face of side `length`: `origin` is its bottom-left corner seen from the front, `right`
// and `up` the unit directions of its edges; the front is cross(right, up), which is where the
// normal points. (The normal comes from the unit directions, never from the scaled edges, whose
// cross product underflows or overflows for tiny or huge sizes.)
void add_face(Mesh& mesh, glm::vec3 origin, glm::vec3 right, glm::vec3 up, float length, int divisions,
              Split split = Split::kFalling) {
  const glm::vec3 normal = glm::cross(right, up);
  const float n = static_cast<float>(divisions);
  add_grid(mesh, divisions, divisions, Collapse::kNone, [&](int i, int j) {
    const float u = static_cast<float>(i) / n, v = static_cast<float>(j) / n;
    return Vertex{origin + (u * length) * right + (v * length) * up, normal, {u, v}};
  }, split);
}

constexpr glm::vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

}  // namespace

Mesh plane(float length, int divisions) {
  Mesh mesh;
  const std::size_t n = static_cast<std::size_t>(divisions);
  reserve(mesh, (n + 1) * (n + 1), 2 * n * n);
  const float h = length / 2;
  add_face(mesh, {-h, 0, h}, kX, -kZ, length, divisions);
  return mesh;
}

Mesh box(float length, int divisions) {
  Mesh mesh;
  const std::size_t n = static_cast<std::size_t>(divisions);
  reserve(mesh, 6 * (n + 1) * (n + 1), 12 * n * n);
  const float h = length / 2;
  // The staff's generator splits opposite faces along the same world-space diagonal, so seen
  // from outside one falls and the other rises: +X, -Z and +Y fall, +Z and -X rise (matched on
  // the screenshots of test_1_4, test_2_1 and test_2_4: F 0.97 -> 1.00); -Y, which no screenshot
  // shows, rises, as the opposite of +Y.
  add_face(mesh, {-h, -h, h}, kX, kY, length, divisions, Split::kRising);     // +Z
  add_face(mesh, {h, -h, -h}, -kX, kY, length, divisions, Split::kFalling);   // -Z
  add_face(mesh, {h, -h, h}, -kZ, kY, length, divisions, Split::kFalling);    // +X
  add_face(mesh, {-h, -h, -h}, kZ, kY, length, divisions, Split::kRising);    // -X
  add_face(mesh, {-h, h, h}, kX, -kZ, length, divisions, Split::kFalling);    // +Y
  add_face(mesh, {-h, -h, -h}, kX, kZ, length, divisions, Split::kRising);    // -Y
  return mesh;
}

}  // namespace cg::primitives
