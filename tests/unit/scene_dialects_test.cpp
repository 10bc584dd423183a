// The 2021/22 world dialect (D0) and the old <scene> dialect, from the project's own scenes in
// tests/data/scenes/ (written from XML_DIALECTS.md).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "scene/scene.hpp"
#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cg::scene;

std::string data(const std::string& name) { return cg::test::source_dir() + "/tests/data/scenes/" + name; }

template <typename T>
const T& op(const Group& g, std::size_t i) {
  const T* p = std::get_if<T>(&g.transforms.at(i).op);
  if (!p) throw std::runtime_error("transform " + std::to_string(i) + " has another type");
  return *p;
}

TEST(SceneD0, world_without_window_gets_800_by_800) {
  const Scene s = load_scene(data("d0_world.xml"));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  EXPECT_EQ(s.dialect, Dialect::kWorld);
  EXPECT_FALSE(s.window.from_file);
  EXPECT_EQ(s.window.width, 800);
  EXPECT_EQ(s.window.height, 800);
  EXPECT_TRUE(s.camera.from_file);
  EXPECT_FLOAT_EQ(s.camera.fov_degrees, 45.0f);
  EXPECT_FLOAT_EQ(s.camera.near_plane, 0.5f);
  EXPECT_FLOAT_EQ(s.camera.far_plane, 200.0f);
}

TEST(SceneD0, upper_case_attribute_names_and_axis_aliases_inside_transform) {
  const Scene s = load_scene(data("d0_world.xml"));
  ASSERT_EQ(s.groups.size(), 2u);
  const Group& g = s.groups[0];
  ASSERT_EQ(g.transforms.size(), 3u);
  EXPECT_EQ(op<Translate>(g, 0).offset, glm::vec3(5, 0, 2));
  EXPECT_FLOAT_EQ(op<Rotate>(g, 1).angle_degrees, 45.0f);
  EXPECT_EQ(op<Rotate>(g, 1).axis, glm::vec3(0, 1, 0));
  EXPECT_EQ(op<Scale>(g, 2).factors, glm::vec3(2));
  EXPECT_EQ(g.transforms[1].where.line, 19);
}

TEST(SceneD0, align_True_with_a_capital_and_timed_rotate) {
  const Scene s = load_scene(data("d0_world.xml"));
  const Group& g = s.groups[1];
  EXPECT_EQ(g.parent, 0);
  const auto& path = op<TimedTranslate>(g, 0);
  EXPECT_TRUE(path.align);
  EXPECT_DOUBLE_EQ(path.period, 10.0);
  EXPECT_EQ(path.points.size(), 4u);
  EXPECT_DOUBLE_EQ(op<TimedRotate>(g, 1).period, 5.0);
}

TEST(SceneD0, camel_case_lights_and_spotlight) {
  const Scene s = load_scene(data("d0_world.xml"));
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[0].type, LightType::kPoint);
  EXPECT_EQ(s.lights[0].position, glm::vec3(0, 10, 0));
  EXPECT_EQ(s.lights[1].type, LightType::kDirectional);
  EXPECT_EQ(s.lights[1].direction, glm::vec3(1, 1, 1));
  EXPECT_EQ(s.lights[2].type, LightType::kSpot);
  EXPECT_EQ(s.lights[2].direction, glm::vec3(0, -1, 0));
  EXPECT_FLOAT_EQ(s.lights[2].cutoff_degrees, 45.0f);
  EXPECT_EQ(s.lights[2].where.line, 14);
}

TEST(SceneD0, color_with_leading_zeros_keeps_staff_defaults_for_what_it_omits) {
  const Scene s = load_scene(data("d0_world.xml"));
  const Model& box = s.groups[0].models.at(0);
  EXPECT_TRUE(box.has_color);
  EXPECT_EQ(box.material.diffuse, glm::vec3(0.0f, 87.0f / 255, 184.0f / 255));
  EXPECT_EQ(box.material.ambient, glm::vec3(50.0f / 255));
  EXPECT_FLOAT_EQ(box.material.shininess, 64.0f);
  ASSERT_EQ(box.texture, 0);
  EXPECT_EQ(s.textures[0].image.width, 2);
  const Model& sphere = s.groups[1].models.at(0);
  EXPECT_FALSE(sphere.has_color);
  EXPECT_EQ(sphere.material, Material{});
  EXPECT_EQ(sphere.texture, -1);
}

TEST(SceneD0, x_3d_finds_x_3d_indexed_and_each_file_loads_once) {
  const Scene s = load_scene(data("d0_world.xml"));
  ASSERT_EQ(s.meshes.size(), 2u);  // box.3d twice, sphere.3d once
  const Model& sphere = s.groups[1].models.at(0);
  EXPECT_EQ(sphere.file, "sphere.3d");
  EXPECT_EQ(fs::path(s.meshes[sphere.mesh].path).filename(), "sphere.3d.indexed");
  EXPECT_TRUE(s.meshes[sphere.mesh].mesh.indexed());
  EXPECT_EQ(s.groups[1].models.at(1).mesh, s.groups[0].models.at(0).mesh);
  EXPECT_EQ(s.meshes[0].mesh.triangle_count(), 12u);
  EXPECT_FALSE(s.meshes[0].bounds.empty);
  EXPECT_EQ(s.meshes[0].bounds.max, glm::vec3(0.5f));
}

TEST(SceneD0, first_release_mistakes_load_with_warnings_naming_lines) {
  const Scene s = load_scene(data("d0_first_release.xml"));
  const std::string f = data("d0_first_release.xml");
  ASSERT_EQ(s.warnings.size(), 6u) << ::testing::PrintToString(s.warnings);
  EXPECT_EQ(s.warnings[0], f + ":1: warning: empty tag <> ignored");
  EXPECT_EQ(s.warnings[1], f + ":3: warning: attribute values without quotes read as quoted: x=10 y=10 z=10");
  EXPECT_EQ(s.warnings[2], f + ":5: warning: attribute values without quotes read as quoted: x=0 y=1 z=0");
  EXPECT_EQ(s.warnings[3], f + ":5: warning: stray ',' between attributes ignored");
  EXPECT_EQ(s.warnings[4], f + ":9: warning: attribute values without quotes read as quoted: x=4 y=0 z=0");
  EXPECT_EQ(s.warnings[5], f + ":10: warning: attribute values without quotes read as quoted: angle=-90");
  EXPECT_EQ(s.camera.position, glm::vec3(10));
  EXPECT_EQ(s.camera.up, glm::vec3(0, 1, 0));
  const Group& g = s.groups.at(0);
  ASSERT_EQ(g.transforms.size(), 2u);  // the commented-out rotate stays a comment
  EXPECT_EQ(op<Translate>(g, 0).offset, glm::vec3(4, 0, 0));
  EXPECT_FLOAT_EQ(op<Rotate>(g, 1).angle_degrees, -90.0f);
  EXPECT_EQ(g.transforms[1].where.line, 10);
}

TEST(SceneD0, typographic_quotes_of_the_syntax_sheet_load_with_a_warning) {
  const Scene s = load_scene(data("d0_typographic_quotes.xml"));
  const std::string f = data("d0_typographic_quotes.xml");
  ASSERT_EQ(s.warnings.size(), 2u) << ::testing::PrintToString(s.warnings);
  EXPECT_EQ(s.warnings[0], f + ":3: warning: typographic quotes around attribute values read as plain quotes: "
                               "x=\u201D5\u201D y=\u201D5\u201D z=\u201D5\u201D");
  EXPECT_EQ(s.warnings[1], f + ":8: warning: typographic quotes around attribute values read as plain quotes: "
                               "file=\u201Dsphere.3d\u201D");
  EXPECT_EQ(s.camera.position, glm::vec3(5));
  ASSERT_EQ(s.groups.at(0).models.size(), 1u);
  EXPECT_EQ(s.groups[0].models[0].file, "sphere.3d");
  EXPECT_FALSE(s.meshes.at(0).mesh.vertices.empty());
}

TEST(SceneOld, founding_report_forms_point_XYZ_and_rotate_time_XYZ) {
  const Scene s = load_scene(data("old_report.xml"));
  // Its one model is in the plain x y z layout of the report's time: the only warning says so.
  ASSERT_EQ(s.warnings.size(), 1u) << s.warnings.front();
  EXPECT_EQ(s.warnings[0], data("old_report.xml") + ":9: warning: read " + data("legacy_tri.3d") +
                               " as \"x y z lines\" (6 vertices)");
  EXPECT_EQ(s.dialect, Dialect::kOldScene);
  // synthetic root (two top-level groups and a model under <scene>), then pre-order
  ASSERT_EQ(s.groups.size(), 4u);
  EXPECT_EQ(s.groups[0].parent, -1);
  EXPECT_EQ(s.groups[0].where.line, 4);
  EXPECT_EQ(s.groups[1].parent, 0);
  EXPECT_EQ(s.groups[2].parent, 1);
  EXPECT_EQ(s.groups[3].parent, 0);
  ASSERT_EQ(s.groups[0].models.size(), 1u);
  EXPECT_EQ(s.groups[0].models[0].file, "legacy_tri.3d");
  EXPECT_EQ(s.meshes[s.groups[0].models[0].mesh].mesh.triangle_count(), 2u);

  const Group& planet = s.groups[1];
  ASSERT_EQ(planet.transforms.size(), 3u);
  const auto& path = op<TimedTranslate>(planet, 0);
  EXPECT_DOUBLE_EQ(path.period, 20.0);
  EXPECT_FALSE(path.align);
  ASSERT_EQ(path.points.size(), 5u);
  EXPECT_EQ(path.points[0], glm::vec3(10, 0, 0));
  EXPECT_EQ(path.points[4], glm::vec3(5, 0, 5));  // omitted Y is 0
  const auto& spin = op<TimedRotate>(planet, 1);
  EXPECT_DOUBLE_EQ(spin.period, 4.0);
  EXPECT_EQ(spin.axis, glm::vec3(0, 1, 0));
  EXPECT_EQ(op<Scale>(planet, 2).factors, glm::vec3(0.5f));
}

TEST(SceneOld, omitted_attributes_default_to_zero_or_one) {
  const Scene s = load_scene(data("old_report.xml"));
  const Group& moon = s.groups[2];
  ASSERT_EQ(moon.transforms.size(), 3u);
  EXPECT_EQ(op<Translate>(moon, 0).offset, glm::vec3(8, 0, 0));
  EXPECT_FLOAT_EQ(op<Rotate>(moon, 1).angle_degrees, -90.0f);
  EXPECT_EQ(op<Rotate>(moon, 1).axis, glm::vec3(1, 0, 0));
  EXPECT_EQ(op<Scale>(moon, 2).factors, glm::vec3(1, 2, 1));
  EXPECT_EQ(op<TimedRotate>(s.groups[3], 0).axis, glm::vec3(0, 0, 1));
}

TEST(SceneOld, material_and_texture_attributes_on_model) {
  const Scene s = load_scene(data("old_report.xml"));
  const Model& m = s.groups[1].models.at(0);
  EXPECT_TRUE(m.has_color);
  EXPECT_EQ(m.material.diffuse, glm::vec3(0.8f, 0.6f, 0.2f));
  EXPECT_EQ(m.material.emissive, glm::vec3(0.1f, 0, 0));
  EXPECT_EQ(m.material.ambient, Material{}.ambient);
  EXPECT_FLOAT_EQ(m.material.shininess, 32.0f);
  ASSERT_GE(m.texture, 0);
  EXPECT_EQ(s.groups[3].models.at(0).texture, m.texture);  // one texture, read once
  EXPECT_EQ(s.textures.size(), 1u);
  EXPECT_FALSE(s.groups[3].models.at(0).has_color);
}

TEST(SceneOld, upper_case_light_types_and_colours) {
  const Scene s = load_scene(data("old_report.xml"));
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].type, LightType::kPoint);
  EXPECT_EQ(s.lights[0].position, glm::vec3(0, 5, 0));
  EXPECT_EQ(s.lights[0].diffuse, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_EQ(s.lights[1].type, LightType::kDirectional);
  EXPECT_EQ(s.lights[1].direction, glm::vec3(1, 0, 0));
}

TEST(SceneOld, no_camera_gets_one_framing_the_scene) {
  const Scene s = load_scene(data("old_report.xml"));
  EXPECT_FALSE(s.camera.from_file);
  EXPECT_GT(glm::length(s.camera.position - s.camera.look_at), 1.0f);
  EXPECT_GT(s.camera.far_plane, s.camera.near_plane);
}

TEST(SceneOld, phase_one_models_directly_under_scene) {
  const Scene s = load_scene(data("old_phase1.xml"));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  ASSERT_EQ(s.groups.size(), 1u);
  EXPECT_EQ(s.groups[0].models.size(), 3u);
  EXPECT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.groups[0].models[2].where.line, 4);
  // framed around the unit box and the cone (y up to 2)
  EXPECT_NEAR(s.camera.look_at.y, 0.75f, 1e-5f);
}

}  // namespace
