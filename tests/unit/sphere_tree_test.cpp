// The culling tree over models that never move: it must keep exactly the spheres that testing
// each one against the frustum keeps (that is what lets it replace the per-model test without
// changing the picture), for any camera, including spheres that just touch a plane.
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "cull/sphere_tree.hpp"

namespace {

using cg::cull::Frustum;
using cg::cull::Sphere;
using cg::cull::SphereTree;
using cg::cull::TreeEntry;

std::vector<std::uint64_t> marks_for(const std::vector<TreeEntry>& entries) {
  std::uint32_t largest = 0;
  for (const TreeEntry& e : entries) largest = std::max(largest, e.item);
  return std::vector<std::uint64_t>(largest / 64 + 1, 0);
}

bool marked(const std::vector<std::uint64_t>& marks, std::uint32_t item) {
  return (marks[item / 64] >> (item % 64)) & 1u;
}

// Checks the tree's marks against frustum.outside() for each entry; returns how many are kept.
std::size_t expect_same_as_each_test(const std::vector<TreeEntry>& entries, const Frustum& frustum,
                                     const char* what) {
  const SphereTree tree(entries);
  std::vector<std::uint64_t> marks = marks_for(entries);
  tree.visible(frustum, marks);
  std::size_t kept = 0, wrong = 0;
  for (const TreeEntry& e : entries) {
    const bool expected = !frustum.outside(e.sphere);
    if (marked(marks, e.item) != expected) ++wrong;
    kept += expected ? 1 : 0;
  }
  EXPECT_EQ(wrong, 0u) << what << ": " << wrong << " of " << entries.size() << " entries differ";
  return kept;
}

glm::mat4 random_camera(std::mt19937& random, float reach) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const glm::vec3 eye(reach * u(random), reach * u(random), reach * u(random));
  glm::vec3 towards(u(random), u(random), u(random));
  if (glm::length(towards) < 0.1f) towards = glm::vec3(0, 0, -1);
  const glm::vec3 up = std::abs(glm::normalize(towards).y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  const float fov = 20.0f + 80.0f * (u(random) + 1.0f) / 2.0f;
  const float aspect = 0.5f + (u(random) + 1.0f);
  const float near = 0.05f + (u(random) + 1.0f), far = near + reach * (1.0f + u(random) + 1.0f);
  return glm::perspective(glm::radians(fov), aspect, near, far) * glm::lookAt(eye, eye + towards, up);
}

TEST(SphereTree, keeps_exactly_what_testing_each_sphere_keeps) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::size_t kept = 0, total = 0;
  for (std::size_t count : {0u, 1u, 7u, 8u, 9u, 17u, 100u, 3000u}) {
    std::vector<TreeEntry> entries;
    for (std::size_t i = 0; i < count; ++i) {
      const glm::vec3 c(50.0f * u(random), 50.0f * u(random), 50.0f * u(random));
      const float r = std::pow(10.0f, 2.0f * u(random));  // 0.01 to 100
      entries.push_back({static_cast<std::uint32_t>(3 * i + 1), {c, r}});  // sparse item numbers
    }
    for (int camera = 0; camera < 40; ++camera) {
      kept += expect_same_as_each_test(entries, Frustum(random_camera(random, 60.0f)), "random spheres");
      total += count;
    }
  }
  EXPECT_GT(kept, total / 20) << "the cameras must see some spheres, or this proves little";
  EXPECT_LT(kept, total - total / 20) << "and leave some out";
}

TEST(SphereTree, agrees_on_spheres_that_just_touch_a_plane) {
  // Spheres whose distance to one of the frustum's planes is their radius, give or take a part in
  // 10^4 (about the per-sphere test's slack), on both sides: where rounding could tip a decision.
  std::mt19937 random(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int camera = 0; camera < 60; ++camera) {
    const Frustum frustum(random_camera(random, 30.0f));
    std::vector<TreeEntry> entries;
    for (std::uint32_t i = 0; i < 2000; ++i) {
      const glm::vec4 plane = frustum.planes()[i % 6];
      const glm::vec3 n(plane);
      glm::vec3 on = -plane.w * n + 40.0f * glm::vec3(u(random), u(random), u(random));
      on -= (glm::dot(n, on) + plane.w) * n;  // onto the plane
      const float r = std::pow(10.0f, 1.5f * u(random));
      const float d = -r * (1.0f + 3e-4f * u(random));
      entries.push_back({i, {on + d * n, r}});
    }
    expect_same_as_each_test(entries, frustum, "spheres touching a plane");
  }
}

TEST(SphereTree, holds_only_finite_non_empty_spheres) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<TreeEntry> entries = {{0, {glm::vec3(0), 1.0f}},
                                          {1, {glm::vec3(0), -1.0f}},  // empty: a mesh without vertices
                                          {2, {glm::vec3(nan, 0, 0), 1.0f}},
                                          {3, {glm::vec3(0), inf}},
                                          {4, {glm::vec3(1e30f, 0, 0), 1.0f}},
                                          {70, {glm::vec3(0, 0, -5), 0.5f}}};
  const SphereTree tree(entries);
  EXPECT_EQ(tree.size(), 3u);
  for (std::uint32_t item : {0u, 4u, 70u}) EXPECT_TRUE(tree.held(item)) << item;
  for (std::uint32_t item : {1u, 2u, 3u, 5u, 64u, 1000u}) EXPECT_FALSE(tree.held(item)) << item;
  std::vector<std::uint64_t> marks(2, 0);
  tree.visible(Frustum(glm::mat4(1.0f)), marks);  // the unit cube
  EXPECT_TRUE(marked(marks, 0));
  EXPECT_FALSE(marked(marks, 4));
  EXPECT_FALSE(marked(marks, 70));
  EXPECT_FALSE(marked(marks, 1) || marked(marks, 2) || marked(marks, 3)) << "entries not held are never marked";
}

TEST(SphereTree, huge_coordinates_never_cull_what_the_test_keeps) {
  // Sums of coordinates near float's limit overflow inside the tree's bounds; its decisions must
  // then fall back to the spheres' own tests rather than guess.
  std::vector<TreeEntry> entries;
  for (std::uint32_t i = 0; i < 200; ++i) {
    const float side = (i % 2 ? 1.0f : -1.0f) * 3e38f;
    entries.push_back({i, {glm::vec3(i % 3 ? side : 0.0f, 0.0f, -5.0f), i % 5 ? 1.0f : 3e38f}});
  }
  expect_same_as_each_test(entries, Frustum(glm::perspective(glm::radians(60.0f), 1.0f, 1.0f, 100.0f)),
                           "huge coordinates");
}

}  // namespace
