// The scene at time t (engine/anim): static composition in document order on the staff's
// phase-2 scenes, timed rotations and Catmull-Rom paths on test_3_1, purity in t, and exactness
// for long runs.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "anim/evaluate.hpp"
#include "cg/catmull_rom.hpp"
#include "cg/text.hpp"
#include "scene/scene.hpp"
#include "support/missing_tool.hpp"
#include "support/paths.hpp"
#include "support/rotation_checks.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cg::scene;
using cg::anim::evaluate;
using cg::anim::transform_matrix;

// A staff scene parsed as if it lived in a scratch folder holding (empty) files of the names
// it uses: the structure is what these tests look at, so assets are not read.
Scene staff(const std::string& scene) {
  static const std::string dir = [] {
    const std::string d = cg::test::scratch_dir("anim_staff");
    for (const char* m : {"cone_1_2_4_3.3d", "sphere_1_10_10.3d", "sphere_1_8_8.3d", "box_2_3.3d",
                          "plane_2_3.3d", "bezier_10.3d"})
      std::ofstream(d + "/" + m) << "";
    return d;
  }();
  return parse_scene(cg::read_file(cg::test::official_dir() + "/" + scene),
                     dir + "/" + fs::path(scene).filename().string(), {.read_assets = false});
}

glm::vec3 origin_of(const glm::mat4& m) { return glm::vec3(m[3]); }

void expect_near(glm::vec3 a, glm::vec3 b, float tol, const std::string& what = "") {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

TEST(Anim, test_2_2_translations_accumulate_through_nested_groups) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const Scene s = staff("phase_2/test_2_2.xml");
  const cg::anim::Frame f = evaluate(s, 0.0);
  ASSERT_EQ(f.items.size(), 3u);
  expect_near(origin_of(f.items[0].world), {0, 1, 0}, 1e-6f, "box");
  expect_near(origin_of(f.items[1].world), {0, 2, 0}, 1e-6f, "cone");
  expect_near(origin_of(f.items[2].world), {0, 5, 0}, 1e-6f, "sphere");
}

TEST(Anim, test_2_4_rotate_then_translate_puts_seven_boxes_on_a_circle) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const Scene s = staff("phase_2/test_2_4.xml");
  const cg::anim::Frame f = evaluate(s, 0.0);
  ASSERT_EQ(f.items.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) {
    const float angle = glm::radians(45.0f * static_cast<float>(i + 1));
    // rotating +X by `angle` about +Y gives (cos, 0, -sin); then the outer translate lifts it by 1
    const glm::vec3 expected(3.5f * std::cos(angle), 1.0f, -3.5f * std::sin(angle));
    const glm::vec3 p = origin_of(f.items[i].world);
    expect_near(p, expected, 1e-5f, "box " + std::to_string(i));
    EXPECT_NEAR(glm::length(glm::vec2(p.x, p.z)), 3.5f, 1e-5f);
  }
}

TEST(Anim, test_2_3_scale_then_rotate_in_document_order) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const Scene s = staff("phase_2/test_2_3.xml");
  const cg::anim::Frame f = evaluate(s, 0.0);
  ASSERT_EQ(f.items.size(), 3u);
  // the cone: translate(0,0.75,0) translate(0,1,0) rotate(90 about X) scale(0.1,0.3,0.1):
  // its local +Y (height) ends up along world +Z, scaled by 0.3
  const glm::mat4& cone = f.items[2].world;
  expect_near(origin_of(cone), {0, 1.75f, 0}, 1e-6f);
  expect_near(glm::vec3(cone * glm::vec4(0, 1, 0, 0)), {0, 0, 0.3f}, 1e-6f);
  expect_near(glm::vec3(cone * glm::vec4(1, 0, 0, 0)), {0.1f, 0, 0}, 1e-6f);
}

TEST(Anim, timed_rotate_turns_360_degrees_per_period) {
  Transform spin{TimedRotate{3.0, {0, 1, 0}}, {}};
  const glm::vec3 x(1, 0, 0);
  auto turned = [&](double t) { return glm::vec3(transform_matrix(spin, t) * glm::vec4(x, 0)); };
  expect_near(turned(0.0), x, 1e-6f);
  expect_near(turned(0.75), {0, 0, -1}, 1e-6f);  // a quarter turn, counter-clockwise about +Y
  expect_near(turned(1.5), {-1, 0, 0}, 1e-6f);
  expect_near(turned(2.25), {0, 0, 1}, 1e-6f);
  expect_near(turned(3.0), x, 1e-6f);
  expect_near(turned(-0.75), {0, 0, 1}, 1e-6f);  // before zero: the same loop, backwards
}

TEST(Anim, timed_translate_passes_through_every_point_at_k_period_over_n) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const Scene s = staff("phase_3/test_3_1.xml");
  const Transform& path = s.groups[1].transforms[0];
  const auto& points = std::get<TimedTranslate>(path.op).points;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double t = 10.0 * static_cast<double>(k) / static_cast<double>(points.size());
    expect_near(origin_of(transform_matrix(path, t)), points[k], 1e-5f, "point " + std::to_string(k));
  }
}

using cg::test::orthonormal;

TEST(Anim, aligned_frame_is_orthonormal_everywhere_along_test_3_1s_path) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const Scene s = staff("phase_3/test_3_1.xml");
  const Transform& path = s.groups[1].transforms[0];
  ASSERT_TRUE(std::get<TimedTranslate>(path.op).align);
  constexpr int kSamples = 20000;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = 10.0 * i / kSamples;
    const glm::mat3 frame(transform_matrix(path, t));
    ASSERT_TRUE(orthonormal(frame, 1e-5f)) << "t = " << t;
    // X follows the curve's direction of travel
    const cg::CurveSample c = cg::catmull_rom_loop(std::get<TimedTranslate>(path.op).points, t / 10.0);
    ASSERT_GT(glm::dot(frame[0], glm::normalize(c.derivative)), 1.0f - 1e-5f) << "t = " << t;
  }
}

TEST(Anim, align_frame_has_no_nan_for_vertical_or_zero_tangents) {
  for (const glm::vec3 tangent : {glm::vec3(0, 1, 0), glm::vec3(0, -5, 0), glm::vec3(1e-4f, 1, 0),
                                  glm::vec3(0, 1, 1e-3f), glm::vec3(0), glm::vec3(1e-30f, 0, 0)}) {
    const glm::mat3 f = cg::anim::align_frame(tangent);
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) ASSERT_TRUE(std::isfinite(f[c][r]));
    EXPECT_TRUE(orthonormal(f, 1e-5f)) << tangent.x << " " << tangent.y << " " << tangent.z;
  }
}

bool same(const cg::anim::Frame& a, const cg::anim::Frame& b) {
  if (a.items.size() != b.items.size()) return false;
  for (std::size_t i = 0; i < a.items.size(); ++i)
    if (a.items[i].world != b.items[i].world) return false;
  return true;
}

TEST(Anim, frame_at_t_is_the_same_whatever_was_evaluated_before) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const Scene s = staff("phase_3/test_3_1.xml");
  std::vector<double> times;
  for (int i = 0; i < 200; ++i) times.push_back(0.0731 * i);
  std::vector<cg::anim::Frame> forward;
  for (double t : times) forward.push_back(evaluate(s, t));
  std::vector<std::size_t> order(times.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::mt19937 rng(7);
  std::shuffle(order.begin(), order.end(), rng);
  cg::anim::Frame reused;  // the storage-reusing overload, in a shuffled order
  for (std::size_t i : order) {
    evaluate(s, times[i], reused);
    ASSERT_TRUE(same(reused, forward[i])) << "t = " << times[i];
  }
  for (std::size_t i = times.size(); i-- > 0;) ASSERT_TRUE(same(evaluate(s, times[i]), forward[i]));
}

TEST(Anim, long_runs_stay_exact_rotation_and_path_at_a_million_seconds) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const Scene s = staff("phase_3/test_3_1.xml");
  const Transform& spin = s.groups[0].transforms[0];  // 3 s a turn
  const Transform& path = s.groups[1].transforms[0];  // 10 s a lap, aligned
  for (double extra : {0.0, 0.37, 1.234567, 2.999}) {
    const double t = 1e6 + extra;
    const glm::mat4 r_long = transform_matrix(spin, t), r_short = transform_matrix(spin, std::fmod(t, 3.0));
    const glm::mat4 p_long = transform_matrix(path, t), p_short = transform_matrix(path, std::fmod(t, 10.0));
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        EXPECT_NEAR(r_long[c][r], r_short[c][r], 1e-6) << "rotation, t = " << t;
        EXPECT_NEAR(p_long[c][r], p_short[c][r], 1e-6) << "path, t = " << t;
      }
    }
  }
}

TEST(Anim, paths_are_reported_in_their_groups_frame) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const Scene s = staff("phase_3/test_3_1.xml");
  const cg::anim::Frame f = evaluate(s, 0.75);  // the outer group has turned a quarter
  ASSERT_EQ(f.paths.size(), 1u);
  EXPECT_EQ(f.paths[0].path, &std::get<TimedTranslate>(s.groups[1].transforms[0].op));
  expect_near(glm::vec3(f.paths[0].world * glm::vec4(1, 0, 0, 0)), {0, 0, -1}, 1e-6f);
  EXPECT_EQ(cg::anim::path_polyline(*f.paths[0].path, 40).size(), 40u);
}

}  // namespace
