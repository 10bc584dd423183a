#include "support/model_fixtures.hpp"

#include <filesystem>

#include "cg/image.hpp"
#include "cg/model_io.hpp"
#include "cg/patch.hpp"
#include "primitives/primitives.hpp"
#include "support/paths.hpp"

namespace cg::test {

void write_checker_texture(const std::string& path) {
  // 8 x 8 squares, white and blue, with a red top-left square so orientation shows.
  Image image;
  image.width = image.height = 128;
  image.pixels.resize(128 * 128 * 4);
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      std::uint8_t* p = image.at(x, y);
      const bool light = ((x / 16) + (y / 16)) % 2 == 0;
      const bool marker = x < 16 && y < 16;
      p[0] = marker ? 220 : light ? 235 : 40;
      p[1] = marker ? 30 : light ? 235 : 80;
      p[2] = marker ? 30 : light ? 235 : 200;
      p[3] = 255;
    }
  write_png(path, image);
}

void write_test_models(const std::string& folder) {
  namespace p = cg::primitives;
  auto out = [&](const char* name) { return folder + "/" + name; };
  write_model_file(out("plane.3d"), p::plane(2, 4), ModelFormat::kTriangles);
  write_model_file(out("box.3d"), p::box(1, 3), ModelFormat::kTriangles);
  write_model_file(out("sphere.3d.indexed"), p::sphere(1, 24, 16), ModelFormat::kIndexed);
  write_model_file(out("cone.3d"), p::cone(1, 2, 16, 4), ModelFormat::kTriangles);
  write_model_file(out("cylinder.3d"), p::cylinder(0.8f, 2, 16, 3), ModelFormat::kTriangles);
  write_model_file(out("torus.3d"), p::torus(1, 0.35f, 32, 16), ModelFormat::kTriangles);
  write_model_file(out("ring.3d"), p::ring(1.2f, 2, 48), ModelFormat::kTriangles);
  write_model_file(out("plane_fine.3d"), p::plane(2, 40), ModelFormat::kTriangles);
  write_checker_texture(out("checker.png"));
  const PatchSet teapot = read_patch_file(source_dir() + "/examples/teapot.patch");
  write_model_file(out("teapot.3d.indexed"), tessellate(teapot, 10), ModelFormat::kIndexed);
}

std::string copy_golden_scene(const std::string& name, const std::string& folder) {
  namespace fs = std::filesystem;
  const fs::path from = fs::path(source_dir()) / "tests" / "data" / "golden_scenes" / (name + ".xml");
  const fs::path to = fs::path(folder) / (name + ".xml");
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  return to.string();
}

std::vector<std::vector<std::string>> staff_model_commands(const std::string& official) {
  return {{"cone", "1", "2", "4", "3", "cone_1_2_4_3.3d"},
          {"sphere", "1", "10", "10", "sphere_1_10_10.3d"},
          {"sphere", "1", "8", "8", "sphere_1_8_8.3d"},
          {"box", "2", "3", "box_2_3.3d"},
          {"plane", "2", "3", "plane_2_3.3d"},
          {"patch", official + "/phase_3/teapot.patch", "10", "bezier_10.3d"}};
}

}  // namespace cg::test
