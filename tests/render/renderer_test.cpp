// Renderer facts that are not about pixels: what gets uploaded, and that every model form draws.
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "cg/model_io.hpp"
#include "platform/headless_renderer.hpp"
#include "primitives/primitives.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;

std::string write_scene(const std::string& dir, const std::string& models_xml) {
  const std::string path = dir + "/scene.xml";
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fprintf(f,
               "<world><window width=\"64\" height=\"64\"/><camera><position x=\"0\" y=\"0\" z=\"5\"/>"
               "<lookAt x=\"0\" y=\"0\" z=\"0\"/></camera><group>%s</group></world>",
               models_xml.c_str());
  std::fclose(f);
  return path;
}

long lit_pixels(const cg::Image& image) {
  long n = 0;
  for (std::size_t i = 0; i < image.pixels.size(); i += 4) n += image.pixels[i] > 0;
  return n;
}

TEST(Renderer, uploads_each_distinct_file_once_however_many_models_use_it) {
  const std::string dir = cg::test::scratch_dir("renderer_once");
  cg::write_model_file(dir + "/s.3d", cg::primitives::sphere(1, 8, 8), cg::ModelFormat::kTriangles);
  cg::write_model_file(dir + "/b.3d", cg::primitives::box(1, 1), cg::ModelFormat::kTriangles);
  std::string groups;
  for (int i = 0; i < 50; ++i) groups += "<group><models><model file=\"s.3d\"/></models></group>";
  groups += "<group><models><model file=\"b.3d\"/><model file=\"./s.3d\"/></models></group>";
  const auto scene = cg::scene::load_scene(write_scene(dir, groups));
  cg::platform::HeadlessRenderer renderer(scene, 64, 64);
  EXPECT_EQ(renderer.renderer().uploaded_mesh_count(), 2u);
  fs::remove_all(dir);
}

TEST(Renderer, counts_the_models_draw_calls_and_triangles_of_each_frame) {
  const std::string dir = cg::test::scratch_dir("renderer_stats");
  cg::write_model_file(dir + "/s.3d", cg::primitives::sphere(1, 8, 8), cg::ModelFormat::kTriangles);
  cg::write_model_file(dir + "/b.3d", cg::primitives::box(1, 1), cg::ModelFormat::kIndexed);
  const auto scene = cg::scene::load_scene(write_scene(
      dir, "<models><model file=\"s.3d\"/><model file=\"s.3d\"/><model file=\"b.3d\"/></models>"));
  cg::platform::HeadlessRenderer renderer(scene, 64, 64);
  renderer.render(0, {});
  const cg::render::FrameStats& stats = renderer.last_stats();
  EXPECT_EQ(stats.models_drawn, 3u);
  EXPECT_EQ(stats.draw_calls, 3u);
  EXPECT_EQ(stats.models_culled, 0u);
  EXPECT_EQ(stats.triangles, 2 * cg::primitives::sphere(1, 8, 8).triangle_count() + 12u);
  fs::remove_all(dir);
}

TEST(Renderer, draws_triangle_lists_indexed_meshes_and_obj_files_alike) {
  const std::string dir = cg::test::scratch_dir("renderer_forms");
  const cg::Mesh sphere = cg::primitives::sphere(1, 12, 8);
  cg::write_model_file(dir + "/list.3d", sphere, cg::ModelFormat::kTriangles);
  cg::write_model_file(dir + "/shared.3d.indexed", sphere, cg::ModelFormat::kIndexed);
  cg::write_model_file(dir + "/wave.obj", sphere, cg::ModelFormat::kObj);
  std::vector<cg::Image> images;
  for (const char* file : {"list.3d", "shared.3d.indexed", "wave.obj"}) {
    const auto scene = cg::scene::load_scene(
        write_scene(dir, std::string("<models><model file=\"") + file + "\"/></models>"));
    cg::platform::HeadlessRenderer renderer(scene, 64, 64);
    images.push_back(renderer.render(0, {}));
    EXPECT_GT(lit_pixels(images.back()), 300) << file;
  }
  EXPECT_EQ(images[0].pixels, images[1].pixels) << "indexed and non-indexed draw the same pixels";
  EXPECT_EQ(images[0].pixels, images[2].pixels) << "OBJ draws the same pixels";
  fs::remove_all(dir);
}

TEST(Renderer, warns_once_about_lights_beyond_the_eighth) {
  const std::string dir = cg::test::scratch_dir("renderer_lights");
  cg::write_model_file(dir + "/s.3d", cg::primitives::sphere(1, 8, 8), cg::ModelFormat::kTriangles);
  std::string lights = "<lights>";
  for (int i = 0; i < 10; ++i) lights += "<light type=\"point\" posx=\"1\" posy=\"2\" posz=\"3\"/>\n";
  lights += "</lights>";
  const std::string path = dir + "/scene.xml";
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fprintf(f, "<world><camera><position x=\"0\" y=\"0\" z=\"5\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/></camera>\n%s"
               "<group><models><model file=\"s.3d\"/></models></group></world>", lights.c_str());
  std::fclose(f);
  const auto scene = cg::scene::load_scene(path);
  cg::platform::HeadlessRenderer renderer(scene, 32, 32);
  ASSERT_EQ(renderer.renderer().warnings().size(), 1u);
  EXPECT_NE(renderer.renderer().warnings()[0].find("only the first 8 lights"), std::string::npos);
  EXPECT_NE(renderer.renderer().warnings()[0].find("scene.xml:10"), std::string::npos)
      << renderer.renderer().warnings()[0];
  fs::remove_all(dir);
}

}  // namespace
