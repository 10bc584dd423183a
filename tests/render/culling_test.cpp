// View-frustum culling never changes the picture: every golden scene, and the solar-system demo,
// rendered with culling on and off from the scene's camera and from cameras that leave part (or
// all) of the scene out of view, gives identical pixels, while culling does skip models.
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "platform/headless_renderer.hpp"
#include "scene/scene.hpp"
#include "support/model_fixtures.hpp"
#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;

// The scene's camera, then closer and turned ones that leave parts of the scene out of view, and
// one looking away from everything.
std::vector<cg::scene::Camera> cameras_for(const cg::scene::Camera& c) {
  std::vector<cg::scene::Camera> out = {c};
  const glm::vec3 towards = c.look_at - c.position;
  for (float closer : {0.5f, 0.25f})
    for (const glm::vec3& sideways : {glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, -1)}) {
      cg::scene::Camera k = c;
      k.position = c.look_at - towards * closer;
      k.look_at = c.look_at + sideways * glm::length(towards) * 0.4f;
      if (glm::length(glm::cross(k.look_at - k.position, k.up)) < 1e-3f) k.up = glm::vec3(1, 0, 0);
      out.push_back(k);
    }
  cg::scene::Camera away = c;
  away.look_at = c.position - towards;
  out.push_back(away);
  return out;
}

struct Compared {
  std::size_t culled = 0, frames = 0;
};

// Renders every camera at every time with culling on and off; expects identical pixels.
Compared compare(const cg::scene::Scene& scene, int width, int height, const std::vector<double>& times,
                 const std::string& name) {
  Compared result;
  cg::platform::HeadlessRenderer renderer(scene, width, height);
  cg::render::RenderOptions on, off;
  off.frustum_culling = false;
  for (bool wire : {false, true}) {
    on.wireframe = off.wireframe = wire;
    for (double t : times)
      for (const cg::scene::Camera& camera : cameras_for(scene.camera)) {
        const cg::Image culled = renderer.render(t, on, camera);
        const cg::render::FrameStats with = renderer.last_stats();
        const cg::Image all = renderer.render(t, off, camera);
        const cg::render::FrameStats without = renderer.last_stats();
        EXPECT_TRUE(culled.pixels == all.pixels) << name << " t=" << t << (wire ? " wireframe" : "")
                                                 << ": culling changed the picture";
        EXPECT_EQ(without.models_culled, 0u);
        EXPECT_EQ(with.models_drawn + with.models_culled, without.models_drawn) << name;
        result.culled += with.models_culled;
        ++result.frames;
      }
  }
  return result;
}

TEST(FrustumCulling, never_changes_the_golden_scenes_pictures) {
  const std::string folder = cg::test::scratch_dir("culling_golden");
  cg::test::write_test_models(folder);
  std::size_t culled = 0;
  for (const char* name : {"animated", "eight_lights", "lit_specular", "nested_transforms", "primitive_box",
                           "primitive_cone", "primitive_cylinder", "primitive_plane", "primitive_ring",
                           "primitive_sphere", "primitive_teapot", "primitive_torus", "spot_lit", "textured",
                           "wire_box_axes"}) {
    const auto scene = cg::scene::load_scene(cg::test::copy_golden_scene(name, folder));
    culled += compare(scene, scene.window.width, scene.window.height, {0.0, 1.25, 3.1}, name).culled;
  }
  EXPECT_GT(culled, 100u) << "the cameras must leave models out of view, or this proves nothing";
  fs::remove_all(folder);
}

TEST(FrustumCulling, never_changes_a_field_of_models_that_never_move) {
  // 1 600 boxes and spheres in a grid, most of them still (the renderer's culling tree holds
  // those), every tenth row spinning, with nested groups: far more models than a tree's leaf.
  const std::string folder = cg::test::scratch_dir("culling_field");
  cg::test::write_test_models(folder);
  std::string groups;
  for (int row = 0; row < 40; ++row) {
    groups += "<group><transform><translate x=\"0\" y=\"0\" z=\"" + std::to_string(row * 3 - 60) + "\"/>";
    if (row % 10 == 3) groups += "<rotate time=\"4\" x=\"0\" y=\"1\" z=\"0\"/>";
    groups += "</transform>";
    for (int col = 0; col < 40; ++col)
      groups += "<group><transform><translate x=\"" + std::to_string(col * 3 - 60) +
                "\" y=\"0\" z=\"0\"/></transform><models><model file=\"" +
                ((row + col) % 2 ? "box.3d" : "sphere.3d") + "\"/></models></group>";
    groups += "</group>";
  }
  const std::string path = folder + "/field.xml";
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fprintf(f,
               "<world><window width=\"200\" height=\"150\"/><camera><position x=\"80\" y=\"40\" z=\"80\"/>"
               "<lookAt x=\"0\" y=\"0\" z=\"0\"/><up x=\"0\" y=\"1\" z=\"0\"/>"
               "<projection fov=\"60\" near=\"1\" far=\"400\"/></camera>"
               "<lights><light type=\"directional\" dirx=\"0.3\" diry=\"1\" dirz=\"0.5\"/></lights>%s</world>\n",
               groups.c_str());
  std::fclose(f);
  const auto scene = cg::scene::load_scene(path);
  const Compared r = compare(scene, 200, 150, {0.0, 1.3}, "field.xml");
  EXPECT_GT(r.culled, 10000u) << "the cameras must leave much of the field out of view";
  fs::remove_all(folder);
}

TEST(FrustumCulling, never_changes_the_demos_pictures) {
  const fs::path examples = fs::path(cg::test::binary_dir()) / "examples";
  if (!fs::exists(examples / "planet.3d")) GTEST_SKIP() << "the demo's models are not built in " << examples;
  const fs::path before = fs::current_path();
  fs::current_path(examples);  // the demo's models resolve through the working directory
  const auto scene = cg::scene::load_scene((fs::path(cg::test::source_dir()) / "examples" / "solar.xml").string());
  const Compared r = compare(scene, 512, 384, {0.0, 2.5}, "solar.xml");
  fs::current_path(before);
  EXPECT_GT(r.culled, 1000u) << "the demo's asteroid belt must be partly out of view somewhere";
}

}  // namespace
