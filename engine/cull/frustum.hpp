#pragma once
// View-frustum culling maths, pure (no GL): the six planes of a view-projection matrix, bounding
// spheres of meshes and of their transformed copies, and the test of one against the other.
//
// Invariant the renderer relies on: culling never changes the picture. A sphere is reported
// outside only when every point of it lies strictly outside one plane of the clip volume
// (-w <= x, y, z <= w), with a margin for float rounding; every vertex of a mesh lies inside its
// bounding sphere, and every vertex of a transformed mesh inside the transformed sphere (for any
// affine matrix: rotation, non-uniform scale, shear). Non-finite input is never outside; an
// empty sphere (a mesh without vertices: nothing to draw) always is.
#include <array>

#include <glm/glm.hpp>

#include "cg/mesh.hpp"

namespace cg::cull {

struct Sphere {
  glm::vec3 centre{0.0f};
  float radius = -1.0f;  // < 0: empty (a mesh without vertices)

  bool empty() const { return radius < 0.0f; }
};

// A sphere holding every vertex of `mesh` (centred on its bounding box, radius the farthest
// vertex, rounded up). Empty for a mesh without vertices.
Sphere bounding_sphere(const Mesh& mesh);

// A sphere holding the image under `world` (affine) of every point of `sphere`: the centre
// transformed, the radius times a bound on how much the matrix can stretch a vector.
Sphere transformed(const Sphere& sphere, const glm::mat4& world);

// The largest factor by which the linear part of `m` stretches any vector, or an upper bound of
// it (exact for rotation times scale; never below the true value).
float stretch_bound(const glm::mat4& m);

class Frustum {
 public:
  // The clip volume of `view_projection` (projection * view), in world coordinates.
  explicit Frustum(const glm::mat4& view_projection);

  // True when the whole sphere lies outside the volume; false when any part may be inside.
  bool outside(const Sphere& sphere) const;
  // outside(transformed(local, world)), always the same answer, for the renderer's loop over
  // every model: the stretch bound is computed only for a centre outside some plane.
  bool outside(const Sphere& local, const glm::mat4& world) const;

  // Plane k as (normal, d), unit normal pointing inwards: inside where dot(n, p) + d >= 0.
  // Order: left, right, bottom, top, near, far.
  const std::array<glm::vec4, 6>& planes() const { return planes_; }

 private:
  std::array<glm::vec4, 6> planes_;
};

}  // namespace cg::cull
