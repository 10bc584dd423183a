// Every size the generator accepts (1.2e-38 to 1e30) gives finite positions and finite, unit
// normals in every primitive: tiny and huge sizes once wrote -nan normals (the cross product of
// scaled edges under- or overflowed).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "primitives/primitives.hpp"

namespace {

namespace prim = cg::primitives;

void expect_finite_unit_normals(const cg::Mesh& mesh, const std::string& what) {
  ASSERT_FALSE(mesh.vertices.empty()) << what;
  for (const cg::Vertex& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(std::isfinite(v.position[k])) << what;
      ASSERT_TRUE(std::isfinite(v.normal[k])) << what;
    }
    ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-5f) << what;
  }
}

TEST(PrimitiveSizes, the_smallest_and_largest_accepted_sizes_give_unit_normals) {
  const float sizes[] = {std::numeric_limits<float>::min(), 1e-30f, 1e-19f, 1e-3f, 1.0f, 1e20f, 1e30f};
  for (float a : sizes) {
    const std::string s = std::to_string(a);
    expect_finite_unit_normals(prim::plane(a, 3), "plane " + s);
    expect_finite_unit_normals(prim::box(a, 2), "box " + s);
    expect_finite_unit_normals(prim::sphere(a, 8, 5), "sphere " + s);
    expect_finite_unit_normals(prim::ring(0, a, 8), "ring 0 " + s);
    for (float b : sizes) {
      const std::string ab = s + " " + std::to_string(b);
      expect_finite_unit_normals(prim::cone(a, b, 8, 3), "cone " + ab);
      expect_finite_unit_normals(prim::cylinder(a, b, 8, 3), "cylinder " + ab);
      if (b < a) {
        expect_finite_unit_normals(prim::torus(a, b, 8, 6), "torus " + ab);
        expect_finite_unit_normals(prim::ring(b, a, 8), "ring " + ab);
      }
    }
  }
}

TEST(PrimitiveSizes, side_normals_point_along_the_profile_whatever_the_scale) {
  // A cone's side normal is (h, r) across the profile: the same angle at every scale.
  for (float scale : {1e-30f, 1.0f, 1e25f}) {
    const cg::Mesh cone = prim::cone(2 * scale, scale, 4, 1);
    bool seen_side = false;
    for (const cg::Vertex& v : cone.vertices) {
      if (v.normal.y == -1.0f) continue;  // the base
      EXPECT_NEAR(v.normal.y, 2.0f / std::sqrt(5.0f), 1e-6f) << scale;
      seen_side = true;
    }
    EXPECT_TRUE(seen_side);
    for (const cg::Vertex& v : prim::cylinder(scale, scale, 6, 2).vertices)
      if (std::abs(v.normal.y) != 1.0f) {
        EXPECT_EQ(v.normal.y, 0.0f) << scale;
      }
  }
}

}  // namespace
