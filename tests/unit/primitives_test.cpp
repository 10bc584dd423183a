// Every primitive, for several argument sets: counts by formula, bounding box, unit outward
// normals, winding that agrees with them, closed surfaces watertight, texture coordinates in
// range and not mirrored, no degenerate triangles. Plus the sphere's documented texture mapping.
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "primitives/primitives.hpp"

namespace {

namespace prim = cg::primitives;
constexpr double kPi = 3.14159265358979323846;

// Is `n` the outward unit normal of the surface at `p`? (each primitive defines "outward")
using OutwardCheck = std::function<bool(const glm::vec3& p, const glm::vec3& n)>;

struct Case {
  std::string name;
  cg::Mesh mesh;
  std::size_t vertices, triangles;  // by formula
  glm::vec3 min, max;               // expected bounding box
  bool closed;                      // a solid's surface: watertight after welding
  OutwardCheck outward;
  bool texture_upright = true;      // uv keeps the front's orientation (not mirrored)
};

bool near(float a, float b, float tol = 1e-5f) { return std::abs(a - b) <= tol * (1 + std::abs(b)); }
bool near(const glm::vec3& a, const glm::vec3& b, float tol = 1e-5f) {
  return near(a.x, b.x, tol) && near(a.y, b.y, tol) && near(a.z, b.z, tol);
}
float radial(const glm::vec3& p) { return std::hypot(p.x, p.z); }

Case plane_case(float l, int d) {
  const std::size_t n = d;
  return {"plane " + std::to_string(l) + " " + std::to_string(d), prim::plane(l, d),
          (n + 1) * (n + 1), 2 * n * n, {-l / 2, 0, -l / 2}, {l / 2, 0, l / 2}, false,
          [](const glm::vec3&, const glm::vec3& n) { return near(n, glm::vec3(0, 1, 0)); }};
}

Case box_case(float l, int d) {
  const std::size_t n = d;
  const float h = l / 2;
  return {"box " + std::to_string(l) + " " + std::to_string(d), prim::box(l, d), 6 * (n + 1) * (n + 1),
          12 * n * n, glm::vec3(-h), glm::vec3(h), true,
          [h](const glm::vec3& p, const glm::vec3& n) {
            // An axis direction, and the point lies on the face of that direction.
            const glm::vec3 a = glm::abs(n);
            const bool axis = near(a.x + a.y + a.z, 1.0f) && (near(a.x, 1) || near(a.y, 1) || near(a.z, 1));
            return axis && near(glm::dot(n, p), h);
          }};
}

Case sphere_case(float r, int slices, int stacks) {
  const std::size_t s = slices, t = stacks;
  // Slices a multiple of 4 and stacks even put vertices on every axis: the box is the cube.
  glm::vec3 lo(-r), hi(r);
  if (slices % 4 != 0 || stacks % 2 != 0) {
    const cg::Mesh m = prim::sphere(r, slices, stacks);
    const cg::Bounds b = cg::bounds_of(m);  // only y is known exactly otherwise
    lo = {b.min.x, -r, b.min.z}, hi = {b.max.x, r, b.max.z};
  }
  return {"sphere " + std::to_string(r) + " " + std::to_string(slices) + " " + std::to_string(stacks),
          prim::sphere(r, slices, stacks), (s + 1) * (t + 1), 2 * s * (t - 1), lo, hi, true,
          [r](const glm::vec3& p, const glm::vec3& n) { return near(n, p / r, 2e-5f); }};
}

Case cone_case(float r, float h, int slices, int stacks) {
  const std::size_t s = slices, t = stacks;
  glm::vec3 lo(-r, 0, -r), hi(r, h, r);
  if (slices % 4 != 0) {
    const cg::Bounds b = cg::bounds_of(prim::cone(r, h, slices, stacks));
    lo = {b.min.x, 0, b.min.z}, hi = {b.max.x, h, b.max.z};
  }
  const float side_ny = r / std::sqrt(r * r + h * h);  // the side's normal rises at the slope
  return {"cone " + std::to_string(r) + " " + std::to_string(h) + " " + std::to_string(slices) + " " +
              std::to_string(stacks),
          prim::cone(r, h, slices, stacks), (s + 2) + (s + 1) * (t + 1), 2 * s * t, lo, hi, true,
          [side_ny](const glm::vec3& p, const glm::vec3& n) {
            if (p.y == 0 && near(n, glm::vec3(0, -1, 0))) return true;  // the base, facing down
            if (!near(n.y, side_ny)) return false;
            if (radial(p) < 1e-6f) return radial(n) > 0;  // the apex: any direction around
            const glm::vec2 towards = glm::normalize(glm::vec2(n.x, n.z)), from = glm::normalize(glm::vec2(p.x, p.z));
            return near(towards.x, from.x) && near(towards.y, from.y);
          }};
}

Case cylinder_case(float r, float h, int slices, int stacks) {
  const std::size_t s = slices, t = stacks;
  glm::vec3 lo(-r, -h / 2, -r), hi(r, h / 2, r);
  if (slices % 4 != 0) {
    const cg::Bounds b = cg::bounds_of(prim::cylinder(r, h, slices, stacks));
    lo = {b.min.x, -h / 2, b.min.z}, hi = {b.max.x, h / 2, b.max.z};
  }
  return {"cylinder " + std::to_string(r) + " " + std::to_string(h) + " " + std::to_string(slices) +
              " " + std::to_string(stacks),
          prim::cylinder(r, h, slices, stacks), 2 * (s + 2) + (s + 1) * (t + 1), 2 * s + 2 * s * t, lo,
          hi, true, [r, h](const glm::vec3& p, const glm::vec3& n) {
            if (p.y == h / 2 && near(n, glm::vec3(0, 1, 0))) return true;    // top cap
            if (p.y == -h / 2 && near(n, glm::vec3(0, -1, 0))) return true;  // bottom cap
            return near(n, glm::vec3(p.x / r, 0, p.z / r), 2e-5f);
          }};
}

Case torus_case(float big, float tube, int slices, int stacks) {
  const std::size_t s = slices, t = stacks;
  glm::vec3 lo(-(big + tube), -tube, -(big + tube)), hi(big + tube, tube, big + tube);
  if (slices % 4 != 0 || stacks % 4 != 0) {
    const cg::Bounds b = cg::bounds_of(prim::torus(big, tube, slices, stacks));
    lo = b.min, hi = b.max;  // checked below against the torus's extent only
  }
  return {"torus " + std::to_string(big) + " " + std::to_string(tube) + " " + std::to_string(slices) +
              " " + std::to_string(stacks),
          prim::torus(big, tube, slices, stacks), (s + 1) * (t + 1), 2 * s * t, lo, hi, true,
          [big, tube](const glm::vec3& p, const glm::vec3& n) {
            // From the tube's centre circle through p.
            const glm::vec3 centre = big * glm::normalize(glm::vec3(p.x, 0, p.z));
            return near(n, (p - centre) / tube, 5e-5f);
          }};
}

Case ring_case(float inner, float outer, int slices) {
  const std::size_t s = slices;
  glm::vec3 lo(-outer, 0, -outer), hi(outer, 0, outer);
  if (slices % 4 != 0) {
    const cg::Bounds b = cg::bounds_of(prim::ring(inner, outer, slices));
    lo = {b.min.x, 0, b.min.z}, hi = {b.max.x, 0, b.max.z};
  }
  // An inner radius of 0 makes a disc: the collapsed centre row has one triangle a cell.
  const std::size_t triangles = inner == 0 ? 2 * s : 4 * s;
  Case c{"ring " + std::to_string(inner) + " " + std::to_string(outer) + " " + std::to_string(slices),
         prim::ring(inner, outer, slices), 4 * (s + 1), triangles, lo, hi, false,
         [](const glm::vec3&, const glm::vec3& n) {
           return near(n, glm::vec3(0, 1, 0)) || near(n, glm::vec3(0, -1, 0));  // both faces
         }};
  c.texture_upright = false;  // the lower face shows the bands mirrored, as a real ring would
  return c;
}

std::vector<Case> all_cases() {
  return {plane_case(2, 3),          plane_case(1, 1),          plane_case(5.5f, 10),
          box_case(2, 3),            box_case(1, 1),            box_case(3, 7),
          sphere_case(1, 10, 10),    sphere_case(1, 8, 8),      sphere_case(2, 3, 2),
          sphere_case(0.5f, 16, 9),  cone_case(1, 2, 4, 3),     cone_case(1, 2, 3, 1),
          cone_case(2, 1, 17, 5),    cylinder_case(1, 2, 3, 1), cylinder_case(1, 3, 12, 4),
          torus_case(2, 0.5f, 12, 8), torus_case(1, 0.2f, 3, 3), ring_case(1.5f, 3, 32),
          ring_case(0, 1, 3),        ring_case(0.5f, 0.6f, 7)};
}

TEST(Primitives, counts_follow_the_formulas) {
  for (const Case& c : all_cases()) {
    EXPECT_EQ(c.mesh.vertices.size(), c.vertices) << c.name;
    EXPECT_EQ(c.mesh.triangle_count(), c.triangles) << c.name;
    EXPECT_TRUE(c.mesh.indexed()) << c.name;
    for (std::uint32_t i : c.mesh.indices) ASSERT_LT(i, c.mesh.vertices.size()) << c.name;
  }
}

TEST(Primitives, bounding_box_is_the_shapes_extent) {
  for (const Case& c : all_cases()) {
    const cg::Bounds b = cg::bounds_of(c.mesh);
    EXPECT_TRUE(near(b.min, c.min)) << c.name << " min " << b.min.x << " " << b.min.y << " " << b.min.z;
    EXPECT_TRUE(near(b.max, c.max)) << c.name << " max " << b.max.x << " " << b.max.y << " " << b.max.z;
  }
}

TEST(Primitives, round_shapes_keep_within_their_radii) {
  for (const cg::Vertex& v : prim::sphere(2, 7, 5).vertices) EXPECT_NEAR(glm::length(v.position), 2, 2e-6);
  for (const auto& v : prim::cone(1.5f, 2, 9, 4).vertices) {
    EXPECT_LE(radial(v.position), 1.5f * (1 - v.position.y / 2) + 1e-5f);  // inside the cone
  }
  for (const auto& v : prim::torus(3, 1, 7, 5).vertices) {
    const float from_tube_centre = std::hypot(radial(v.position) - 3, v.position.y);
    EXPECT_NEAR(from_tube_centre, 1, 1e-5);
  }
  for (const auto& v : prim::ring(1, 2, 5).vertices) {
    const float r = radial(v.position);
    EXPECT_TRUE(near(r, 1) || near(r, 2)) << r;
  }
}

TEST(Primitives, normals_are_unit_and_point_outward) {
  for (const Case& c : all_cases())
    for (std::size_t k = 0; k < c.mesh.vertices.size(); ++k) {
      const cg::Vertex& v = c.mesh.vertices[k];
      ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-5f) << c.name << " vertex " << k;
      EXPECT_TRUE(c.outward(v.position, v.normal))
          << c.name << " vertex " << k << " at (" << v.position.x << ", " << v.position.y << ", "
          << v.position.z << ") normal (" << v.normal.x << ", " << v.normal.y << ", " << v.normal.z << ")";
    }
}

TEST(Primitives, winding_is_counter_clockwise_about_the_normals) {
  for (const Case& c : all_cases())
    for (std::size_t t = 0; t < c.mesh.triangle_count(); ++t) {
      const glm::vec3 a = c.mesh.corner(t, 0).position, b = c.mesh.corner(t, 1).position;
      const glm::vec3 face = glm::cross(b - a, c.mesh.corner(t, 2).position - a);
      for (int k = 0; k < 3; ++k)
        ASSERT_GT(glm::dot(face, c.mesh.corner(t, k).normal), 0.0f) << c.name << " triangle " << t << " corner " << k;
    }
}

TEST(Primitives, no_triangle_is_degenerate) {
  for (const Case& c : all_cases()) {
    const cg::Bounds b = cg::bounds_of(c.mesh);
    const float size = glm::length(b.max - b.min);
    for (std::size_t t = 0; t < c.mesh.triangle_count(); ++t) {
      const glm::vec3 a = c.mesh.corner(t, 0).position, p = c.mesh.corner(t, 1).position;
      const float twice_area = glm::length(glm::cross(p - a, c.mesh.corner(t, 2).position - a));
      ASSERT_GT(twice_area, 1e-6f * size * size) << c.name << " triangle " << t;
    }
  }
}

TEST(Primitives, texture_coordinates_lie_in_the_unit_square) {
  for (const Case& c : all_cases())
    for (const cg::Vertex& v : c.mesh.vertices) {
      ASSERT_GE(v.uv.x, 0.0f) << c.name;
      ASSERT_LE(v.uv.x, 1.0f) << c.name;
      ASSERT_GE(v.uv.y, 0.0f) << c.name;
      ASSERT_LE(v.uv.y, 1.0f) << c.name;
    }
}

TEST(Primitives, textures_are_not_mirrored_seen_from_outside) {
  // A counter-clockwise triangle (from outside) must be counter-clockwise in (u, v) too, else the
  // image shows mirrored. Triangles at a pole have all three u distinct, so none is skipped.
  for (const Case& c : all_cases()) {
    if (!c.texture_upright) continue;
    for (std::size_t t = 0; t < c.mesh.triangle_count(); ++t) {
      const glm::vec2 a = c.mesh.corner(t, 0).uv, b = c.mesh.corner(t, 1).uv, d = c.mesh.corner(t, 2).uv;
      const float signed_area = (b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x);
      ASSERT_GT(signed_area, 0.0f) << c.name << " triangle " << t;
    }
  }
}

// Welds vertices whose positions agree to ~1e-5 and returns, for each undirected edge, how many
// triangles use it; also counts directed edges so a consistent orientation can be checked.
struct EdgeCensus {
  std::map<std::pair<int, int>, int> undirected;
  std::map<std::pair<int, int>, int> directed;
  int collapsed_triangles = 0;
};

EdgeCensus census(const cg::Mesh& mesh) {
  std::map<std::tuple<long long, long long, long long>, int> ids;
  auto id = [&](const glm::vec3& p) {
    auto q = [](float x) { return std::llround(static_cast<double>(x) * 1e5); };
    return ids.try_emplace({q(p.x), q(p.y), q(p.z)}, static_cast<int>(ids.size())).first->second;
  };
  EdgeCensus e;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const int v[3] = {id(mesh.corner(t, 0).position), id(mesh.corner(t, 1).position),
                      id(mesh.corner(t, 2).position)};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
      ++e.collapsed_triangles;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const int a = v[k], b = v[(k + 1) % 3];
      ++e.undirected[{std::min(a, b), std::max(a, b)}];
      ++e.directed[{a, b}];
    }
  }
  return e;
}

TEST(Primitives, closed_primitives_are_watertight_and_consistently_oriented) {
  for (const Case& c : all_cases()) {
    if (!c.closed) continue;
    const EdgeCensus e = census(c.mesh);
    EXPECT_EQ(e.collapsed_triangles, 0) << c.name;
    for (const auto& [edge, uses] : e.undirected)
      ASSERT_EQ(uses, 2) << c.name << " edge " << edge.first << "-" << edge.second;
    // Each edge is walked once each way: neighbouring triangles agree on which side is out.
    for (const auto& [edge, uses] : e.directed) ASSERT_EQ(uses, 1) << c.name;
  }
}

TEST(Primitives, open_primitives_have_a_boundary) {
  // The plane is not closed: its rim edges belong to one triangle only. (Guards the census.)
  const EdgeCensus e = census(prim::plane(2, 3));
  int boundary = 0;
  for (const auto& [edge, uses] : e.undirected) boundary += uses == 1;
  EXPECT_EQ(boundary, 12);
}

TEST(Primitives, sphere_texture_is_equirectangular_from_plus_z_towards_plus_x) {
  const float r = 3;
  const int slices = 12, stacks = 6;
  const cg::Mesh mesh = prim::sphere(r, slices, stacks);
  for (const cg::Vertex& v : mesh.vertices) {
    const glm::vec3 d = v.position / r;
    // v: 0 at the south pole, 1 at the north, linear in latitude.
    EXPECT_NEAR(v.uv.y, std::asin(std::clamp(d.y, -1.0f, 1.0f)) / kPi + 0.5, 1e-5);
    if (std::abs(d.y) > 0.9999f) continue;  // a pole: u is the cell's middle, any longitude
    // u: longitude / 360 deg, measured from +Z towards +X; the seam (u = 0 and 1) is at +Z.
    double lon = std::atan2(d.x, d.z) / (2 * kPi);
    if (lon < 0) lon += 1;
    if (v.uv.x > 0.99f && lon < 0.01) lon += 1;  // the seam's second copy
    EXPECT_NEAR(v.uv.x, lon, 1e-5) << d.x << " " << d.y << " " << d.z;
  }
  // A quarter turn from +Z is +X; the north pole has v = 1.
  bool found_east = false;
  for (const cg::Vertex& v : mesh.vertices)
    if (near(v.position, glm::vec3(r, 0, 0), 1e-6f)) {
      EXPECT_FLOAT_EQ(v.uv.x, 0.25f);
      EXPECT_FLOAT_EQ(v.uv.y, 0.5f);
      found_east = true;
    }
  EXPECT_TRUE(found_east);
  for (const cg::Vertex& v : mesh.vertices)
    if (v.position.y == r) {
      EXPECT_EQ(v.uv.y, 1.0f);
    }
}

TEST(Primitives, sphere_seam_copies_share_positions_bit_for_bit) {
  const int slices = 7, stacks = 5;
  const cg::Mesh mesh = prim::sphere(1, slices, stacks);
  for (int j = 0; j <= stacks; ++j) {
    const cg::Vertex& first = mesh.vertices[j * (slices + 1)];
    const cg::Vertex& last = mesh.vertices[j * (slices + 1) + slices];
    if (j != 0 && j != stacks) {
      EXPECT_EQ(first.position, last.position) << j;
      EXPECT_EQ(first.uv.x, 0.0f);
      EXPECT_EQ(last.uv.x, 1.0f);
    }
  }
}

TEST(Primitives, pole_and_apex_vertices_take_their_cells_middle) {
  // A pole (sphere) or apex (cone) vertex belongs to one triangle; its u is halfway between the
  // triangle's other two corners, and the apex's normal faces that middle direction.
  for (const auto& [name, mesh, axis_y] :
       {std::tuple{"sphere", prim::sphere(1, 6, 4), 1.0f}, std::tuple{"cone", prim::cone(1, 2, 5, 2), 2.0f}}) {
    int poles = 0;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
      for (int k = 0; k < 3; ++k) {
        const cg::Vertex& v = mesh.corner(t, k);
        if (radial(v.position) > 1e-6f || v.position.y == 0) continue;  // not a pole or apex
        const cg::Vertex& a = mesh.corner(t, (k + 1) % 3);
        const cg::Vertex& b = mesh.corner(t, (k + 2) % 3);
        EXPECT_FLOAT_EQ(v.uv.x, (a.uv.x + b.uv.x) / 2) << name << " triangle " << t;
        if (v.position.y == axis_y && std::string(name) == "cone") {
          const glm::vec3 middle = glm::normalize(a.position + b.position);
          EXPECT_NEAR(glm::dot(glm::normalize(glm::vec2(v.normal.x, v.normal.z)),
                               glm::normalize(glm::vec2(middle.x, middle.z))), 1.0f, 1e-5f) << t;
        }
        ++poles;
      }
    EXPECT_GT(poles, 0) << name;
  }
}

TEST(Primitives, cone_base_sits_on_y0_and_apex_at_height) {
  const cg::Mesh mesh = prim::cone(1, 2, 4, 3);
  int apex = 0, base_centre = 0;
  for (const cg::Vertex& v : mesh.vertices) {
    apex += v.position == glm::vec3(0, 2, 0);
    base_centre += v.position == glm::vec3(0, 0, 0);
  }
  EXPECT_EQ(apex, 5);  // one apex copy per slice column (slices + 1)
  EXPECT_EQ(base_centre, 1);
}

// The diagonal that splits each face's cells, as the course staff's generator draws it (seen on
// their screenshots of test_1_4, test_2_1 and test_2_4; -Y is inferred, see plane_box.cpp).
// "Rising" runs from the face's bottom left to its top right seen from outside, with the face's
// up as below (world +Y for the sides; -Z for +Y, +Z for -Y, i.e. as seen from +Z's side).
TEST(Primitives, box_faces_split_along_the_staffs_diagonals) {
  struct Face {
    const char* name;
    glm::vec3 normal, right, up;
    bool rising;
  };
  const Face faces[] = {{"+Z", {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, true},   {"-Z", {0, 0, -1}, {-1, 0, 0}, {0, 1, 0}, false},
                        {"+X", {1, 0, 0}, {0, 0, -1}, {0, 1, 0}, false}, {"-X", {-1, 0, 0}, {0, 0, 1}, {0, 1, 0}, true},
                        {"+Y", {0, 1, 0}, {1, 0, 0}, {0, 0, -1}, false}, {"-Y", {0, -1, 0}, {1, 0, 0}, {0, 0, 1}, true}};
  const cg::Mesh box = prim::box(2, 1);  // one cell a face: two triangles sharing the diagonal
  for (const Face& f : faces) {
    std::map<std::pair<int, int>, int> edges;  // corner pairs (as signs along right, up) -> count
    for (std::size_t t = 0; t < box.indices.size(); t += 3) {
      if (!near(box.vertices[box.indices[t]].normal, f.normal)) continue;
      for (int e = 0; e < 3; ++e) {
        const glm::vec3 a = box.vertices[box.indices[t + e]].position;
        const glm::vec3 b = box.vertices[box.indices[t + (e + 1) % 3]].position;
        const glm::vec2 pa(glm::dot(a, f.right), glm::dot(a, f.up)), pb(glm::dot(b, f.right), glm::dot(b, f.up));
        if (pa.x != pb.x && pa.y != pb.y) ++edges[{pa.x < pb.x ? 1 : -1, pa.y < pb.y ? 1 : -1}];
      }
    }
    // The diagonal is the one edge both triangles have; its slope says which way it runs.
    int rising = 0, falling = 0;
    for (const auto& [direction, count] : edges) (direction.first == direction.second ? rising : falling) += count;
    EXPECT_EQ(rising + falling, 2) << f.name;
    EXPECT_EQ(rising == 2, f.rising) << f.name << (f.rising ? " should rise" : " should fall");
  }
}

}  // namespace
