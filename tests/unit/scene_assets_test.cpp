// Where model and texture files are found, and that each distinct file is read once.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cg/error.hpp"
#include "cg/image.hpp"
#include "cg/model_io.hpp"
#include "primitives/primitives.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cg::scene;

// Restores the working directory when it goes out of scope.
struct CwdGuard {
  fs::path saved = fs::current_path();
  ~CwdGuard() { fs::current_path(saved); }
};

std::string models(const std::string& list) {
  return "<world><group><models>" + list + "</models></group></world>";
}

class SceneAssets : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cg::test::scratch_dir("scene_assets");
    fs::create_directories(dir_ + "/scenes/sub");
    fs::create_directories(dir_ + "/cwd");
    cg::write_model_file(dir_ + "/scenes/box.3d", cg::primitives::box(1, 1), cg::ModelFormat::kTriangles);
    cg::write_model_file(dir_ + "/scenes/ball.3d.indexed", cg::primitives::sphere(1, 4, 3), cg::ModelFormat::kIndexed);
    cg::write_model_file(dir_ + "/cwd/cone.3d", cg::primitives::cone(1, 2, 4, 1), cg::ModelFormat::kTriangles);
    cg::write_model_file(dir_ + "/cwd/box.3d", cg::primitives::plane(1, 1), cg::ModelFormat::kTriangles);
    cg::Image img;
    img.width = img.height = 1;
    img.pixels = {255, 0, 0, 255};
    cg::write_png(dir_ + "/scenes/sub/red.png", img);
    scene_ = dir_ + "/scenes/scene.xml";
  }
  std::string dir_, scene_;
};

TEST_F(SceneAssets, scene_folder_first_then_working_directory) {
  CwdGuard guard;
  fs::current_path(dir_ + "/cwd");
  const Scene s = parse_scene(models("<model file=\"box.3d\"/><model file=\"cone.3d\"/>"), scene_);
  ASSERT_EQ(s.meshes.size(), 2u);
  // box.3d exists in both: the scene's folder wins (a box, 12 triangles, not the cwd's plane)
  EXPECT_EQ(s.meshes[0].path, dir_ + "/scenes/box.3d");
  EXPECT_EQ(s.meshes[0].mesh.triangle_count(), 12u);
  EXPECT_EQ(fs::path(s.meshes[1].path), fs::current_path() / "cone.3d");
}

TEST_F(SceneAssets, indexed_name_found_for_the_plain_one) {
  const Scene s = parse_scene(models("<model file=\"ball.3d\"/><model file=\"ball.3d.indexed\"/>"), scene_);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].path, dir_ + "/scenes/ball.3d.indexed");
  EXPECT_TRUE(s.meshes[0].mesh.indexed());
  EXPECT_EQ(s.groups[0].models[0].mesh, s.groups[0].models[1].mesh);
}

TEST_F(SceneAssets, one_file_under_many_spellings_loads_once) {
  const std::string abs = dir_ + "/scenes/box.3d";
  const Scene s = parse_scene(models("<model file=\"box.3d\"/><model file=\"./box.3d\"/><model file=\"sub/../box.3d\"/>"
                                     "<model file=\"" + abs + "\"/><model file=\"sub\\..\\box.3d\"/>"),
                              scene_);
  EXPECT_EQ(s.meshes.size(), 1u);
  for (const Model& m : s.groups[0].models) EXPECT_EQ(m.mesh, 0u) << m.file;
  EXPECT_EQ(s.groups[0].models[3].file, abs);  // the name as written is kept
}

TEST_F(SceneAssets, textures_resolve_and_dedupe_too) {
  const Scene s = parse_scene(models("<model file=\"box.3d\"><texture file=\"sub/red.png\"/></model>"
                                     "<model file=\"ball.3d\" texture=\"./sub/red.png\"/>"),
                              scene_);
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(s.textures[0].image.width, 1);
  EXPECT_EQ(s.textures[0].image.pixels[0], 255);
  EXPECT_EQ(s.groups[0].models[0].texture, 0);
  EXPECT_EQ(s.groups[0].models[1].texture, 0);
}

TEST_F(SceneAssets, load_scene_reads_the_file_and_anchors_paths_to_its_folder) {
  std::ofstream(scene_) << models("<model file=\"box.3d\"/>");
  CwdGuard guard;
  fs::current_path(dir_ + "/cwd");
  const Scene s = load_scene(scene_);
  EXPECT_EQ(s.file, scene_);
  EXPECT_EQ(s.meshes.at(0).mesh.triangle_count(), 12u);
}

TEST_F(SceneAssets, missing_scene_file_names_it) {
  try {
    load_scene(dir_ + "/nothing.xml");
    FAIL() << "loaded";
  } catch (const cg::UserError& e) {
    EXPECT_NE(std::string(e.what()).find(dir_ + "/nothing.xml"), std::string::npos) << e.what();
  }
}

TEST_F(SceneAssets, a_folder_is_not_a_model_file) {
  fs::create_directories(dir_ + "/scenes/folder.3d");
  EXPECT_THROW(parse_scene(models("<model file=\"folder.3d\"/>"), scene_), cg::UserError);
}

TEST_F(SceneAssets, frame_scene_camera_sees_the_loaded_bounds) {
  const Scene s = parse_scene("<scene><model file=\"box.3d\"/></scene>", scene_);
  EXPECT_FALSE(s.camera.from_file);
  EXPECT_NEAR(glm::length(s.camera.look_at), 0.0f, 1e-6f);  // the box is centred
  EXPECT_GT(glm::length(s.camera.position), 0.87f);         // outside its bounding sphere
}

}  // namespace
