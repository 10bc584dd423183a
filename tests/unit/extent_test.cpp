// Where a scene draws over its whole animation (engine/anim/extent), and the camera that files
// without <camera> get: everything drawn at any time stays in the picture.
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "anim/evaluate.hpp"
#include "anim/extent.hpp"
#include "cg/catmull_rom.hpp"
#include "cg/model_io.hpp"
#include "primitives/primitives.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"

namespace {

using namespace cg::scene;

// An old-dialect solar system (no camera): a sun; a planet on a wide orbit, spinning, with a
// moon on an orbit of its own; an aligned comet on an eccentric, inclined loop; a far static
// marker. At t = 0 the planet, the moon and the comet are all on one side of the sun.
const char* kSolar = R"(<scene>
  <group><models><model file="ball.3d"/></models></group>
  <group>
    <translate time="40">
      <point X="12" Y="0" Z="0"/><point X="0" Y="0" Z="12"/><point X="-12" Y="0" Z="0"/><point X="0" Y="0" Z="-12"/>
    </translate>
    <rotate time="3" axisX="0.2" axisY="1" axisZ="0"/>
    <scale X="0.6" Y="0.6" Z="0.6"/>
    <models><model file="ball.3d"/></models>
    <group>
      <rotate time="5" axisY="1"/>
      <translate X="3"/>
      <scale X="0.3" Y="0.3" Z="0.3"/>
      <models><model file="ball.3d"/></models>
    </group>
  </group>
  <group>
    <translate time="90" align="true">
      <point X="20" Y="2" Z="0"/><point X="0" Y="4" Z="6"/><point X="-8" Y="0" Z="0"/><point X="0" Y="-3" Z="-6"/>
    </translate>
    <scale X="0.5" Y="0.5" Z="2"/>
    <models><model file="ball.3d"/></models>
  </group>
</scene>)";

class Extent : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cg::test::scratch_dir("extent");
    cg::write_model_file(dir_ + "/ball.3d", cg::primitives::sphere(1, 12, 8), cg::ModelFormat::kTriangles);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  Scene parse(const std::string& text) { return parse_scene(text, dir_ + "/scene.xml"); }
  std::string dir_;
};

// Every corner of every drawn model's box, at `samples` times over [0, horizon).
template <typename F>
void for_each_drawn_corner(const Scene& s, double horizon, int samples, F f) {
  cg::anim::Animator animator(s);
  cg::anim::Frame frame;
  for (int i = 0; i < samples; ++i) {
    const double t = horizon * i / samples;
    animator.evaluate(t, frame);
    for (const cg::anim::DrawItem& item : frame.items) {
      const cg::Bounds& b = s.meshes[item.mesh].bounds;
      for (int c = 0; c < 8; ++c) {
        const glm::vec3 p((c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y, (c & 4) ? b.max.z : b.min.z);
        f(t, glm::vec3(item.world * glm::vec4(p, 1.0f)));
      }
    }
  }
}

TEST_F(Extent, holds_every_model_at_every_time_of_the_cycle) {
  const Scene s = parse(kSolar);
  const cg::Bounds b = cg::anim::animation_bounds(s);
  ASSERT_FALSE(b.empty);
  cg::Bounds seen;
  for_each_drawn_corner(s, 360.0, 20000, [&](double t, glm::vec3 p) {
    seen.add(p);
    ASSERT_TRUE(glm::all(glm::greaterThanEqual(p, b.min - 1e-4f)) && glm::all(glm::lessThanEqual(p, b.max + 1e-4f)))
        << "t = " << t << ": " << p.x << " " << p.y << " " << p.z;
  });
  // Conservative, yet not loose: within a model's size of what the animation really reaches.
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_LT(seen.min[axis] - b.min[axis], 2.5f) << "axis " << axis;
    EXPECT_LT(b.max[axis] - seen.max[axis], 2.5f) << "axis " << axis;
  }
}

TEST_F(Extent, static_scene_bounds_are_its_bounds_at_time_0) {
  const Scene s = parse("<scene><group><translate X=\"3\"/><rotate angle=\"30\" axisZ=\"1\"/>"
                        "<models><model file=\"ball.3d\"/></models></group></scene>");
  const cg::Bounds animated = cg::anim::animation_bounds(s), at_0 = cg::anim::world_bounds(s, 0.0);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(animated.min[axis], at_0.min[axis], 1e-5f);
    EXPECT_NEAR(animated.max[axis], at_0.max[axis], 1e-5f);
  }
}

TEST_F(Extent, camera_of_a_file_without_one_keeps_the_whole_animation_in_view) {
  // The old dialect has no <window>; a wide and a tall one check both fields of view.
  for (const glm::ivec2 window : {glm::ivec2(800, 800), glm::ivec2(800, 400), glm::ivec2(300, 600)}) {
    Scene s = parse(kSolar);
    ASSERT_FALSE(s.camera.from_file);
    s.window.width = window.x, s.window.height = window.y;
    s.camera = cg::anim::frame_scene(s);
    const float aspect = static_cast<float>(s.window.width) / static_cast<float>(s.window.height);
    const glm::mat4 view_projection =
        glm::perspective(glm::radians(s.camera.fov_degrees), aspect, s.camera.near_plane, s.camera.far_plane) *
        glm::lookAt(s.camera.position, s.camera.look_at, s.camera.up);
    for_each_drawn_corner(s, 360.0, 4000, [&](double t, glm::vec3 p) {
      const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
      ASSERT_GT(clip.w, 0.0f);
      const glm::vec3 ndc = glm::vec3(clip) / clip.w;
      ASSERT_TRUE(glm::all(glm::lessThanEqual(glm::abs(ndc), glm::vec3(1.0f))))
          << window.x << "x" << window.y << " t = " << t << ": ndc " << ndc.x << " " << ndc.y << " " << ndc.z;
    });
  }
}

TEST(LoopBounds, are_the_exact_box_of_the_curve) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> coordinate(-5.0f, 5.0f);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<glm::vec3> points(4 + trial % 5);
    for (glm::vec3& p : points) p = {coordinate(rng), coordinate(rng), coordinate(rng)};
    const cg::Bounds b = cg::anim::loop_bounds(points);
    cg::Bounds sampled;
    for (int i = 0; i < 100000; ++i) sampled.add(cg::catmull_rom_loop(points, i / 100000.0).position);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_LE(b.min[axis], sampled.min[axis] + 1e-5f);
      EXPECT_GE(b.max[axis], sampled.max[axis] - 1e-5f);
      EXPECT_NEAR(b.min[axis], sampled.min[axis], 1e-3f) << "trial " << trial;
      EXPECT_NEAR(b.max[axis], sampled.max[axis], 1e-3f) << "trial " << trial;
    }
  }
}

}  // namespace
