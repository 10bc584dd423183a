// Golden-image tests: scenes of the project's own (tests/data/golden_scenes) rendered through
// OSMesa and compared with reviewed PNGs (tests/golden) by the rule in support/image_compare.hpp.
#include <filesystem>

#include <gtest/gtest.h>

#include "cg/model_io.hpp"
#include "cg/patch.hpp"
#include "platform/headless_renderer.hpp"
#include "scene/scene.hpp"
#include "support/image_compare.hpp"
#include "support/missing_tool.hpp"
#include "support/model_fixtures.hpp"
#include "support/paths.hpp"

namespace {

using cg::render::RenderOptions;

class Golden : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new std::string(cg::test::scratch_dir("golden"));
    cg::test::write_test_models(*folder_);
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*folder_);
    delete folder_;
  }

  static cg::scene::Scene load(const std::string& name) {
    return cg::scene::load_scene(cg::test::copy_golden_scene(name, *folder_));
  }
  static cg::Image render(const cg::scene::Scene& scene, double t, const RenderOptions& options) {
    cg::platform::HeadlessRenderer renderer(scene, scene.window.width, scene.window.height);
    return renderer.render(t, options);
  }
  static void expect_golden(const std::string& scene_name, const std::string& golden_name, double t,
                            const RenderOptions& options) {
    const auto scene = load(scene_name);
    const std::string problem = cg::test::check_golden(golden_name, render(scene, t, options));
    EXPECT_EQ(problem, "");
  }

  static std::string* folder_;
};
std::string* Golden::folder_ = nullptr;

RenderOptions filled() { return RenderOptions{}; }
RenderOptions wire() {
  RenderOptions o;
  o.wireframe = true;
  return o;
}

TEST_F(Golden, plane_filled) { expect_golden("primitive_plane", "plane", 0, filled()); }
TEST_F(Golden, box_filled) { expect_golden("primitive_box", "box", 0, filled()); }
TEST_F(Golden, sphere_filled) { expect_golden("primitive_sphere", "sphere", 0, filled()); }
TEST_F(Golden, sphere_wireframe) { expect_golden("primitive_sphere", "sphere_wire", 0, wire()); }
TEST_F(Golden, cone_filled) { expect_golden("primitive_cone", "cone", 0, filled()); }
TEST_F(Golden, cylinder_filled) { expect_golden("primitive_cylinder", "cylinder", 0, filled()); }
TEST_F(Golden, torus_filled) { expect_golden("primitive_torus", "torus", 0, filled()); }
TEST_F(Golden, ring_filled_both_faces) {
  RenderOptions o;
  o.cull_back_faces = true;  // the ring has both faces of its own: culling must not hide either
  expect_golden("primitive_ring", "ring", 0, o);
}
TEST_F(Golden, teapot_filled) { expect_golden("primitive_teapot", "teapot", 0, filled()); }
TEST_F(Golden, teapot_wireframe) { expect_golden("primitive_teapot", "teapot_wire", 0, wire()); }
TEST_F(Golden, nested_transforms) { expect_golden("nested_transforms", "nested_transforms", 0, filled()); }

TEST_F(Golden, animated_at_three_times) {
  RenderOptions o;
  o.curves = true;
  o.axes = true;
  const auto scene = load("animated");
  cg::platform::HeadlessRenderer renderer(scene, scene.window.width, scene.window.height);
  for (double t : {0.0, 1.25, 3.1}) {
    const std::string name = "animated_t" + std::to_string(static_cast<int>(t * 100));
    EXPECT_EQ(cg::test::check_golden(name, renderer.render(t, o)), "") << "t=" << t;
  }
}

TEST_F(Golden, wireframe_box_with_axes) {
  RenderOptions o = wire();
  o.axes = true;
  expect_golden("wire_box_axes", "wire_box_axes", 0, o);
}

TEST_F(Golden, lit_with_specular_and_a_non_uniform_scale) {
  expect_golden("lit_specular", "lit_specular", 0, filled());
}
TEST_F(Golden, spot_light) { expect_golden("spot_lit", "spot_lit", 0, filled()); }
TEST_F(Golden, eight_point_lights) { expect_golden("eight_lights", "eight_lights", 0, filled()); }
TEST_F(Golden, textured_plane_sphere_and_box) { expect_golden("textured", "textured", 0, filled()); }
TEST_F(Golden, textured_with_mipmaps) {
  RenderOptions o;
  o.mipmaps = true;  // smoother at a distance than the staff's bilinear default
  expect_golden("textured", "textured_mipmaps", 0, o);
}
TEST_F(Golden, lighting_switched_off_draws_flat_colours) {
  RenderOptions o;
  o.lighting = false;
  expect_golden("lit_specular", "lit_specular_unlit", 0, o);
}

// The staff's test_3_1 (the aligned teapot on its loop, inside a timed turn), drawn as the staff
// draws it, at the start of the lap (the slides' first step), where the carried frame has rolled
// furthest from a level one (lap fraction 0.75), and at the moment of the staff's screenshot.
TEST_F(Golden, staff_test_3_1_aligned_teapot_at_four_times) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const std::string phase = cg::test::official_dir() + "/phase_3";
  cg::write_model_file(*folder_ + "/bezier_10.3d", cg::tessellate(cg::read_patch_file(phase + "/teapot.patch"), 10),
                       cg::ModelFormat::kIndexed);
  std::filesystem::copy_file(phase + "/test_3_1.xml", *folder_ + "/test_3_1.xml",
                             std::filesystem::copy_options::overwrite_existing);
  const auto scene = cg::scene::load_scene(*folder_ + "/test_3_1.xml");
  cg::platform::HeadlessRenderer renderer(scene, 256, 256);
  RenderOptions o = wire();
  o.axes = true;
  o.curves = true;
  for (double t : {0.0, 2.5, 7.5, 26.85}) {
    const std::string name = "test_3_1_t" + std::to_string(static_cast<int>(t * 100));
    EXPECT_EQ(cg::test::check_golden(name, renderer.render(t, o)), "") << "t=" << t;
  }
}

// The comparison must bite: visible changes fail it.
TEST_F(Golden, comparison_fails_when_the_model_moves_a_few_pixels) {
  auto scene = load("primitive_sphere");
  const cg::Image expected = render(scene, 0, filled());
  // At this camera 0.03 units is about 3 pixels.
  scene.groups[0].transforms.push_back({cg::scene::Translate{{0.03f, 0.0f, 0.0f}}, {}});
  const cg::Image moved = render(scene, 0, filled());
  const auto diff = cg::test::golden_diff(moved, expected);
  EXPECT_FALSE(cg::test::golden_matches(diff, expected.width, expected.height))
      << diff.differing_pixels << " pixels differ";
}

TEST_F(Golden, comparison_fails_when_a_colour_is_10_of_255_off) {
  auto scene = load("primitive_sphere");
  const cg::Image expected = render(scene, 0, filled());
  scene.groups[0].models[0].material.diffuse.r += 10.0f / 255.0f;
  scene.groups[0].models[0].material.ambient.r += 10.0f / 255.0f;
  const cg::Image changed = render(scene, 0, filled());
  const auto diff = cg::test::golden_diff(changed, expected);
  EXPECT_FALSE(cg::test::golden_matches(diff, expected.width, expected.height))
      << diff.differing_pixels << " pixels differ";
}

TEST_F(Golden, the_same_time_renders_the_same_frame) {
  const auto scene = load("animated");
  cg::platform::HeadlessRenderer renderer(scene, 128, 128);
  const cg::Image first = renderer.render(2.0, filled());
  renderer.render(0.3, filled());
  const cg::Image again = renderer.render(2.0, filled());
  EXPECT_EQ(first.pixels, again.pixels);
}

}  // namespace
