// View-frustum culling maths: planes from a matrix, sphere tests, bounding spheres that hold every
// vertex under any affine transform (what makes culling leave the picture unchanged).
#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "cull/frustum.hpp"
#include "primitives/primitives.hpp"

namespace {

using cg::cull::Frustum;
using cg::cull::Sphere;

// A camera at (0, 0, 10) looking down -z, 60 degrees vertically, square, near 1, far 100.
glm::mat4 camera() {
  return glm::perspective(glm::radians(60.0f), 1.0f, 1.0f, 100.0f) *
         glm::lookAt(glm::vec3(0, 0, 10), glm::vec3(0), glm::vec3(0, 1, 0));
}

TEST(Frustum, identity_matrix_gives_the_unit_cube) {
  const Frustum f(glm::mat4(1.0f));
  EXPECT_FALSE(f.outside({glm::vec3(0), 0.1f}));
  EXPECT_FALSE(f.outside({glm::vec3(0.99f, -0.99f, 0.99f), 0.0f}));
  for (int axis = 0; axis < 3; ++axis)
    for (float side : {-1.0f, 1.0f}) {
      glm::vec3 c(0.0f);
      c[axis] = side * 1.5f;
      EXPECT_TRUE(f.outside({c, 0.4f})) << axis << " " << side;
      EXPECT_FALSE(f.outside({c, 0.6f})) << "straddles the face: kept";
    }
}

TEST(Frustum, planes_are_unit_and_point_inwards) {
  const Frustum f(camera());
  for (const glm::vec4& p : f.planes()) {
    EXPECT_NEAR(glm::length(glm::vec3(p)), 1.0f, 1e-5f);
    EXPECT_GT(glm::dot(glm::vec3(p), glm::vec3(0, 0, 0)) + p.w, 0.0f) << "the origin is in view";
  }
}

TEST(Frustum, perspective_culls_behind_beside_and_beyond_but_keeps_what_touches) {
  const Frustum f(camera());
  EXPECT_FALSE(f.outside({glm::vec3(0), 1.0f}));
  EXPECT_TRUE(f.outside({glm::vec3(0, 0, 12), 0.5f})) << "behind the camera";
  EXPECT_TRUE(f.outside({glm::vec3(0, 0, 9.6f), 0.3f})) << "between the camera and the near plane";
  EXPECT_TRUE(f.outside({glm::vec3(0, 0, -95), 2.0f})) << "beyond the far plane";
  // At distance 10 the half-height of the view is 10 tan 30 = 5.77; the side plane's distance
  // from a centre at x = 8 is (8 - 5.77) cos 30 = 1.93.
  EXPECT_TRUE(f.outside({glm::vec3(8, 0, 0), 1.8f}));
  EXPECT_FALSE(f.outside({glm::vec3(8, 0, 0), 2.0f}));
  EXPECT_FALSE(f.outside({glm::vec3(0, 5.7f, 0), 0.0f})) << "a point just inside the top";
  EXPECT_TRUE(f.outside({glm::vec3(0, 5.9f, 0), 0.0f})) << "a point just above the top";
}

TEST(Frustum, non_finite_spheres_are_never_outside_and_empty_ones_always) {
  const Frustum f(camera());
  EXPECT_FALSE(f.outside({glm::vec3(NAN, 0, 0), 1.0f}));
  EXPECT_FALSE(f.outside({glm::vec3(0, 0, 200), NAN}));
  EXPECT_TRUE(f.outside(Sphere{}));
}

TEST(Frustum, bounding_sphere_holds_every_vertex) {
  for (const cg::Mesh& mesh : {cg::primitives::sphere(2, 16, 9), cg::primitives::box(3, 4),
                               cg::primitives::cone(1, 3, 12, 4), cg::primitives::torus(5, 1, 20, 10)}) {
    const Sphere s = cg::cull::bounding_sphere(mesh);
    for (const cg::Vertex& v : mesh.vertices) EXPECT_LE(glm::distance(v.position, s.centre), s.radius);
  }
  const Sphere unit = cg::cull::bounding_sphere(cg::primitives::sphere(1, 32, 16));
  EXPECT_NEAR(glm::length(unit.centre), 0.0f, 1e-5f);
  EXPECT_NEAR(unit.radius, 1.0f, 1e-3f) << "tight for a centred sphere";
  EXPECT_TRUE(cg::cull::bounding_sphere(cg::Mesh{}).empty());
}

TEST(Frustum, stretch_bound_is_exact_for_rotation_and_scale_and_safe_for_shear) {
  const glm::mat4 rs = glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 2, 3))) *
                       glm::scale(glm::mat4(1.0f), glm::vec3(0.5f, 3.0f, 2.0f));
  EXPECT_NEAR(cg::cull::stretch_bound(rs), 3.0f, 1e-4f);
  glm::mat4 shear(1.0f);
  shear[1][0] = 1.0f;  // x += y: stretches (1, 1) by the golden ratio, more than any column
  const float golden = (1.0f + std::sqrt(5.0f)) / 2.0f;
  EXPECT_GE(cg::cull::stretch_bound(shear), golden);
}

// Random affine matrices (nested rotations, non-uniform scales, shears, translations): every
// transformed vertex stays inside the transformed sphere.
TEST(Frustum, transformed_sphere_holds_every_transformed_vertex) {
  const cg::Mesh mesh = cg::primitives::torus(2, 0.5f, 24, 12);
  const Sphere local = cg::cull::bounding_sphere(mesh);
  std::mt19937 engine(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int trial = 0; trial < 200; ++trial) {
    glm::mat4 m(1.0f);
    for (int k = 0; k < 3; ++k) {
      m = glm::translate(m, glm::vec3(u(engine), u(engine), u(engine)) * 10.0f);
      m = glm::rotate(m, u(engine) * 3.0f, glm::normalize(glm::vec3(u(engine), u(engine), u(engine)) + glm::vec3(0.01f)));
      m = glm::scale(m, glm::vec3(0.1f + 2 * std::abs(u(engine)), 0.1f + 2 * std::abs(u(engine)), 0.1f + 2 * std::abs(u(engine))));
    }
    const Sphere world = cg::cull::transformed(local, m);
    for (const cg::Vertex& v : mesh.vertices) {
      const glm::vec3 p = glm::vec3(m * glm::vec4(v.position, 1.0f));
      ASSERT_LE(glm::distance(p, world.centre), world.radius) << "trial " << trial;
    }
  }
}

// The renderer's fused test gives the answer of transforming first and testing after, for spheres
// in view, beside it, behind it, straddling planes, under random affine matrices, with non-finite
// entries and empty spheres.
TEST(Frustum, fused_test_answers_as_transform_then_test) {
  const Frustum f(camera());
  std::mt19937 engine(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  int outside = 0, inside = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(u(engine), u(engine), u(engine)) * 30.0f);
    m = glm::rotate(m, u(engine) * 3.0f, glm::normalize(glm::vec3(u(engine), u(engine), u(engine)) + glm::vec3(0.01f)));
    m = glm::scale(m, glm::vec3(0.05f + 3 * std::abs(u(engine)), 0.05f + 3 * std::abs(u(engine)), 0.05f + 3 * std::abs(u(engine))));
    if (trial % 7 == 0) m[1][0] += u(engine);  // shear
    Sphere local{glm::vec3(u(engine), u(engine), u(engine)) * 2.0f, 4.0f * std::abs(u(engine))};
    if (trial % 101 == 0) local = Sphere{};
    if (trial % 103 == 0) m[trial % 4][trial % 3] = NAN;
    if (trial % 107 == 0) local.radius = INFINITY;
    const bool expected = f.outside(cg::cull::transformed(local, m));
    ASSERT_EQ(f.outside(local, m), expected) << "trial " << trial;
    (expected ? outside : inside) += 1;
  }
  EXPECT_GT(outside, 2000) << "the trials cover both answers";
  EXPECT_GT(inside, 2000);
}

}  // namespace
