#include "anim/extent.hpp"

#include <algorithm>
#include <cmath>

#include "anim/evaluate.hpp"
#include "cg/catmull_rom.hpp"

namespace cg::anim {

namespace {

void add_box(Bounds& into, const Bounds& b) {
  if (b.empty) return;
  into.add(b.min);
  into.add(b.max);
}

glm::vec3 corner(const Bounds& b, int c) {
  return {(c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y, (c & 4) ? b.max.z : b.min.z};
}

// Every point of b turned any angle about the unit `axis` through the origin. A turned box is the
// hull of its turned corners, so the boxes of the corners' circles hold it at every angle.
Bounds swept_about(const Bounds& b, glm::vec3 axis) {
  Bounds out;
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 q = corner(b, c);
    const glm::vec3 centre = glm::dot(q, axis) * axis;
    const float radius = glm::length(q - centre);
    // A circle of `radius` across `axis` reaches radius * sqrt(1 - axis_i^2) along world axis i.
    const glm::vec3 reach = radius * glm::sqrt(glm::max(glm::vec3(0.0f), 1.0f - axis * axis));
    out.add(centre - reach);
    out.add(centre + reach);
  }
  return out;
}

// b carried along the whole loop; aligned, it may also turn any way about the moving point.
Bounds swept_along(const Bounds& b, const scene::TimedTranslate& path) {
  const Bounds curve = loop_bounds(path.points);
  Bounds content = b;
  if (path.align) {
    float reach = 0.0f;
    for (int c = 0; c < 8; ++c) reach = std::max(reach, glm::length(corner(b, c)));
    content.min = glm::vec3(-reach), content.max = glm::vec3(reach);
  }
  Bounds out;
  out.add(curve.min + content.min);
  out.add(curve.max + content.max);
  return out;
}

Bounds through(const Bounds& b, const scene::Transform& tr) {
  if (const auto* spin = std::get_if<scene::TimedRotate>(&tr.op)) {
    const float len = glm::length(spin->axis);
    return swept_about(b, len > 0.0f ? spin->axis / len : glm::vec3(0.0f, 1.0f, 0.0f));
  }
  if (const auto* path = std::get_if<scene::TimedTranslate>(&tr.op)) return swept_along(b, *path);
  return cg::transformed(b, transform_matrix(tr, 0.0));
}

}  // namespace

Bounds loop_bounds(std::span<const glm::vec3> points) {
  Bounds out;
  const std::size_t n = std::max<std::size_t>(points.size(), 1);
  const double segment = 1.0 / static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double f0 = static_cast<double>(k) * segment;
    out.add(catmull_rom_loop(points, f0).position);
    // The derivative is quadratic in the segment's own parameter: fitted exactly through three
    // samples, its roots are where a coordinate turns back.
    const glm::vec3 d0 = catmull_rom_loop(points, f0).derivative;
    const glm::vec3 dm = catmull_rom_loop(points, f0 + 0.5 * segment).derivative;
    const glm::vec3 d1 = catmull_rom_loop(points, f0 + segment).derivative;
    const glm::vec3 a = 2.0f * (d0 + d1 - 2.0f * dm), b = d1 - d0 - a, c = d0;
    for (int axis = 0; axis < 3; ++axis) {
      double roots[2];
      int count = 0;
      const double qa = a[axis], qb = b[axis], qc = c[axis];
      if (std::abs(qa) < 1e-12 * (std::abs(qb) + std::abs(qc)) || qa == 0.0) {
        if (qb != 0.0) roots[count++] = -qc / qb;
      } else {
        const double disc = qb * qb - 4.0 * qa * qc;
        if (disc >= 0.0) {
          const double s = std::sqrt(disc);
          roots[count++] = (-qb - s) / (2.0 * qa);
          roots[count++] = (-qb + s) / (2.0 * qa);
        }
      }
      for (int r = 0; r < count; ++r)
        if (roots[r] > 0.0 && roots[r] < 1.0) out.add(catmull_rom_loop(points, f0 + roots[r] * segment).position);
    }
  }
  return out;
}

Bounds animation_bounds(const scene::Scene& scene) {
  // Children come after their parents (pre-order), so walking backwards finishes every child's
  // box, in its parent's space, before the parent needs it.
  std::vector<Bounds> content(scene.groups.size());
  Bounds world;
  for (std::size_t g = scene.groups.size(); g-- > 0;) {
    const scene::Group& group = scene.groups[g];
    Bounds b = content[g];
    for (const scene::Model& model : group.models)
      if (model.mesh < scene.meshes.size()) add_box(b, scene.meshes[model.mesh].bounds);
    if (b.empty) continue;
    for (auto tr = group.transforms.rbegin(); tr != group.transforms.rend(); ++tr) b = through(b, *tr);
    add_box(group.parent >= 0 ? content[static_cast<std::size_t>(group.parent)] : world, b);
  }
  return world;
}

scene::Camera frame_scene(const scene::Scene& scene) {
  scene::Camera camera;
  Bounds b = animation_bounds(scene);
  if (b.empty) b.add(glm::vec3(-1.0f)), b.add(glm::vec3(1.0f));
  const glm::vec3 centre = b.centre();
  // Looking at the centre along -d from distance D, a corner at offset o from the centre lies at
  // depth D - o.d, o.right across and o.up above the view line: it is in the picture when
  // D >= o.d + |o.right| / tan(half horizontal fov) and D >= o.d + |o.up| / tan(half fov).
  const glm::vec3 d = glm::normalize(glm::vec3(1.0f, 0.8f, 1.0f));
  const glm::vec3 right = glm::normalize(glm::cross(-d, camera.up));
  const glm::vec3 up = glm::cross(right, -d);
  const float tan_v = std::tan(glm::radians(camera.fov_degrees) / 2);
  const float aspect = static_cast<float>(scene.window.width) / static_cast<float>(scene.window.height);
  const float tan_h = tan_v * aspect;
  float distance = 1e-3f;
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 o = corner(b, c) - centre;
    const float along = glm::dot(o, d);
    distance = std::max({distance, along + std::abs(glm::dot(o, right)) / tan_h, along + std::abs(glm::dot(o, up)) / tan_v});
  }
  distance *= 1.05f;  // a margin round the edge
  float nearest = distance, farthest = distance;
  for (int c = 0; c < 8; ++c) {
    const float depth = distance - glm::dot(corner(b, c) - centre, d);
    nearest = std::min(nearest, depth), farthest = std::max(farthest, depth);
  }
  camera.look_at = centre;
  camera.position = centre + distance * d;
  camera.near_plane = std::max(nearest * 0.5f, distance * 1e-3f);
  camera.far_plane = farthest * 2.0f;
  camera.from_file = false;
  return camera;
}

}  // namespace cg::anim
