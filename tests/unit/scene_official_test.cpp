// Every staff scene of ../shared/official loads, with the counts its file implies.
// The scenes come without models: each test writes the six models they name (from the
// generator's primitives and the staff's teapot.patch) and the staff's textures into a scratch
// folder, and parses the staff's XML as if it lived there.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "cg/model_io.hpp"
#include "cg/patch.hpp"
#include "cg/text.hpp"
#include "primitives/primitives.hpp"
#include "scene/scene.hpp"
#include "support/missing_tool.hpp"
#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;
using cg::scene::LightType;

// The scratch folder with every model and texture the staff scenes name (made once per run).
const std::string& staged_assets() {
  static const std::string dir = [] {
    const std::string d = cg::test::scratch_dir("scene_official");
    auto put = [&d](const char* name, const cg::Mesh& mesh) {
      cg::write_model_file(d + "/" + name, mesh, cg::ModelFormat::kTriangles);
    };
    put("cone_1_2_4_3.3d", cg::primitives::cone(1, 2, 4, 3));
    put("sphere_1_10_10.3d", cg::primitives::sphere(1, 10, 10));
    put("sphere_1_8_8.3d", cg::primitives::sphere(1, 8, 8));
    put("box_2_3.3d", cg::primitives::box(2, 3));
    put("plane_2_3.3d", cg::primitives::plane(2, 3));
    const cg::PatchSet teapot = cg::read_patch_file(cg::test::official_dir() + "/phase_3/teapot.patch");
    put("bezier_10.3d", cg::tessellate(teapot, 10));
    for (const char* tex : {"box.jpg", "cone.jpg", "earth.jpg", "relva.jpg", "teapot.jpg"})
      fs::copy_file(cg::test::official_dir() + "/phase_4/" + tex, d + "/" + tex);
    return d;
  }();
  return dir;
}

struct Expected {
  const char* scene;  // phase folder / file
  std::size_t groups, models, meshes, lights, textures;
  bool has_color;  // of every model
};

// Names the case in test output (instead of gtest's dump of the struct's bytes).
void PrintTo(const Expected& e, std::ostream* os) { *os << e.scene; }

class OfficialScene : public ::testing::TestWithParam<Expected> {};

TEST_P(OfficialScene, loads_with_the_counts_its_file_implies) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const Expected& e = GetParam();
  const std::string text = cg::read_file(cg::test::official_dir() + "/" + e.scene);
  const std::string as = staged_assets() + "/" + fs::path(e.scene).filename().string();
  const cg::scene::Scene s = cg::scene::parse_scene(text, as);

  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  EXPECT_EQ(s.dialect, cg::scene::Dialect::kWorld);
  EXPECT_EQ(s.groups.size(), e.groups);
  std::size_t models = 0;
  for (const auto& g : s.groups) {
    models += g.models.size();
    for (const auto& m : g.models) {
      EXPECT_EQ(m.has_color, e.has_color) << m.where.str();
      EXPECT_LT(m.mesh, s.meshes.size());
      EXPECT_GT(s.meshes[m.mesh].mesh.triangle_count(), 0u) << m.file;
      EXPECT_FALSE(s.meshes[m.mesh].bounds.empty);
    }
  }
  EXPECT_EQ(models, e.models);
  EXPECT_EQ(s.meshes.size(), e.meshes);
  EXPECT_EQ(s.lights.size(), e.lights);
  EXPECT_EQ(s.textures.size(), e.textures);
  for (const auto& t : s.textures) EXPECT_GT(t.image.width, 0);
  EXPECT_TRUE(s.window.from_file);
  EXPECT_EQ(s.window.width, 512);
  EXPECT_EQ(s.window.height, 512);
  EXPECT_TRUE(s.camera.from_file);
  EXPECT_EQ(s.groups[0].parent, -1);
  for (std::size_t i = 1; i < s.groups.size(); ++i) EXPECT_LT(s.groups[i].parent, static_cast<int>(i));
}

INSTANTIATE_TEST_SUITE_P(
    Staff, OfficialScene,
    ::testing::Values(Expected{"phase_1/test_1_1.xml", 1, 1, 1, 0, 0, false},
                      Expected{"phase_1/test_1_2.xml", 1, 1, 1, 0, 0, false},
                      Expected{"phase_1/test_1_3.xml", 1, 1, 1, 0, 0, false},
                      Expected{"phase_1/test_1_4.xml", 1, 1, 1, 0, 0, false},
                      Expected{"phase_1/test_1_5.xml", 1, 2, 2, 0, 0, false},
                      Expected{"phase_2/test_2_1.xml", 1, 1, 1, 0, 0, false},
                      Expected{"phase_2/test_2_2.xml", 3, 3, 3, 0, 0, false},
                      // two models name sphere_1_8_8.3d: one mesh
                      Expected{"phase_2/test_2_3.xml", 5, 3, 2, 0, 0, false},
                      // seven boxes, one mesh
                      Expected{"phase_2/test_2_4.xml", 8, 7, 1, 0, 0, false},
                      Expected{"phase_3/test_3_1.xml", 2, 1, 1, 0, 0, false},
                      Expected{"phase_3/test_3_2.xml", 1, 1, 1, 0, 0, false},
                      Expected{"phase_4/test_4_1.xml", 1, 1, 1, 1, 0, true},
                      Expected{"phase_4/test_4_2.xml", 1, 1, 1, 1, 0, true},
                      Expected{"phase_4/test_4_3.xml", 6, 5, 5, 2, 0, true},
                      Expected{"phase_4/test_4_4.xml", 6, 5, 5, 1, 0, true},
                      Expected{"phase_4/test_4_5.xml", 6, 5, 5, 1, 0, true},
                      Expected{"phase_4/test_4_6.xml", 6, 5, 5, 2, 5, false}),
    [](const ::testing::TestParamInfo<Expected>& info) {
      return fs::path(info.param.scene).stem().string();
    });

cg::scene::Scene staff(const char* scene) {
  return cg::scene::parse_scene(cg::read_file(cg::test::official_dir() + "/" + scene),
                                staged_assets() + "/" + fs::path(scene).filename().string());
}

TEST(OfficialSceneContent, test_1_1_camera_and_default_up) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const auto s = staff("phase_1/test_1_1.xml");
  EXPECT_EQ(s.camera.up, glm::vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(s.camera.fov_degrees, 60.0f);
  EXPECT_FLOAT_EQ(s.camera.near_plane, 1.0f);
  EXPECT_FLOAT_EQ(s.camera.far_plane, 1000.0f);
  EXPECT_FLOAT_EQ(s.camera.position.y, -2.0f);
}

TEST(OfficialSceneContent, test_3_1_timed_transforms_in_document_order) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const auto s = staff("phase_3/test_3_1.xml");
  ASSERT_EQ(s.groups[0].transforms.size(), 1u);
  const auto* spin = std::get_if<cg::scene::TimedRotate>(&s.groups[0].transforms[0].op);
  ASSERT_NE(spin, nullptr);
  EXPECT_DOUBLE_EQ(spin->period, 3.0);
  EXPECT_EQ(spin->axis, glm::vec3(0, 1, 0));
  ASSERT_EQ(s.groups[1].transforms.size(), 3u);
  const auto* path = std::get_if<cg::scene::TimedTranslate>(&s.groups[1].transforms[0].op);
  ASSERT_NE(path, nullptr);
  EXPECT_DOUBLE_EQ(path->period, 10.0);
  EXPECT_TRUE(path->align);
  ASSERT_EQ(path->points.size(), 4u);
  EXPECT_EQ(path->points[3], glm::vec3(-4, 10, 0));
  EXPECT_NE(std::get_if<cg::scene::Rotate>(&s.groups[1].transforms[1].op), nullptr);
  EXPECT_NE(std::get_if<cg::scene::Scale>(&s.groups[1].transforms[2].op), nullptr);
  EXPECT_EQ(s.groups[1].transforms[0].where.line, 15);  // the <translate time>
}

TEST(OfficialSceneContent, test_4_3_materials_and_point_lights) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const auto s = staff("phase_4/test_4_3.xml");
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].type, LightType::kPoint);
  EXPECT_EQ(s.lights[0].position, glm::vec3(2, 2, -2));
  const auto& cone = s.groups[2].models.at(0);
  EXPECT_EQ(cone.file, "cone_1_2_4_3.3d");
  EXPECT_FLOAT_EQ(cone.material.diffuse.g, 87.0f / 255.0f);
  EXPECT_FLOAT_EQ(cone.material.diffuse.b, 184.0f / 255.0f);
  EXPECT_EQ(cone.material.specular, glm::vec3(1.0f));
  EXPECT_FLOAT_EQ(cone.material.shininess, 128.0f);
}

TEST(OfficialSceneContent, test_4_1_and_4_5_directional_and_spot_lights) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const auto d = staff("phase_4/test_4_1.xml");
  ASSERT_EQ(d.lights.size(), 1u);
  EXPECT_EQ(d.lights[0].type, LightType::kDirectional);
  EXPECT_EQ(d.lights[0].direction, glm::vec3(1.0f, 0.7f, 0.5f));
  const auto s = staff("phase_4/test_4_5.xml");
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, LightType::kSpot);
  EXPECT_EQ(s.lights[0].position, glm::vec3(0, 2, 4));
  EXPECT_EQ(s.lights[0].direction, glm::vec3(0, -2, -4));
  EXPECT_FLOAT_EQ(s.lights[0].cutoff_degrees, 10.0f);
}

TEST(OfficialSceneContent, test_4_6_textures_with_default_material) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const auto s = staff("phase_4/test_4_6.xml");
  EXPECT_TRUE(s.groups[1].transforms.empty());  // the empty <transform>
  const auto& plane = s.groups[1].models.at(0);
  ASSERT_GE(plane.texture, 0);
  EXPECT_EQ(fs::path(s.textures[static_cast<std::size_t>(plane.texture)].path).filename(), "relva.jpg");
  EXPECT_EQ(plane.material, cg::scene::Material{});
}

TEST(OfficialSceneContent, every_staff_scene_loads_without_reading_assets) {
  CG_SKIP_WITHOUT_OFFICIAL();
  for (const char* phase : {"phase_1", "phase_2", "phase_3", "phase_4"}) {
    for (const auto& entry : fs::directory_iterator(cg::test::official_dir() + "/" + phase)) {
      if (entry.path().extension() != ".xml") continue;
      const std::string as = staged_assets() + "/" + entry.path().filename().string();
      const auto s = cg::scene::parse_scene(cg::read_file(entry.path().string()), as, {.read_assets = false});
      EXPECT_FALSE(s.groups.empty()) << entry.path();
      for (const auto& m : s.meshes) EXPECT_EQ(m.mesh.triangle_count(), 0u) << m.path;
    }
  }
}

}  // namespace
