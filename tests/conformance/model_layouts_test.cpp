// The staff's scenes drawn with their models rewritten in every layout of other groups'
// generators (docs/formats.md) give the same pixels as with ours: each layout reads back to the
// same triangles, in the same order, with the same attributes where it carries them.
#include <cstring>
#include <filesystem>
#include <map>
#include <fstream>

#include <gtest/gtest.h>

#include "cg/model_io.hpp"
#include "platform/headless_renderer.hpp"
#include "scene/scene.hpp"
#include "support/layout_writers.hpp"
#include "support/model_fixtures.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;

struct StaffScene {
  std::string phase, name;
  bool lit;  // drawn filled and lit: only layouts that carry normals draw it alike
};

// Pixels that differ between two frames of the same size.
long differing_pixels(const cg::Image& a, const cg::Image& b) {
  long n = 0;
  for (std::size_t k = 0; k + 3 < a.pixels.size(); k += 4)
    if (std::memcmp(&a.pixels[k], &b.pixels[k], 3) != 0) ++n;
  return n;
}

cg::Image draw(const fs::path& scene_file, bool lit) {
  const cg::scene::Scene scene = cg::scene::load_scene(scene_file.string());
  cg::platform::HeadlessRenderer renderer(scene, 256, 256);
  cg::render::RenderOptions options;
  options.wireframe = !lit;
  return renderer.render(0.0, options);
}

TEST(StaffScenesInEveryLayout, draw_the_same_pixels_as_with_our_models) {
  if (!cg::test::official_available()) GTEST_SKIP() << "the staff's scenes are not at " << cg::test::official_dir();
  const fs::path ours = cg::test::scratch_dir("layouts_ours");
  std::vector<std::string> models;
  for (const std::vector<std::string>& command : cg::test::staff_model_commands(cg::test::official_dir())) {
    std::vector<std::string> argv = {CG_GENERATOR_EXE};
    argv.insert(argv.end(), command.begin(), command.end());
    const auto r = cg::test::run_process(argv, ours.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const auto& entry : fs::directory_iterator(ours)) models.push_back(entry.path().filename().string());
  const std::vector<StaffScene> scenes = {{"phase_1", "test_1_1", false}, {"phase_1", "test_1_2", false},
                                          {"phase_1", "test_1_3", false}, {"phase_1", "test_1_4", false},
                                          {"phase_1", "test_1_5", false}, {"phase_2", "test_2_1", false},
                                          {"phase_2", "test_2_2", false}, {"phase_2", "test_2_3", false},
                                          {"phase_2", "test_2_4", false}, {"phase_4", "test_4_3", true}};
  for (const StaffScene& s : scenes)
    fs::copy_file(fs::path(cg::test::official_dir()) / s.phase / (s.name + ".xml"), ours / (s.name + ".xml"),
                  fs::copy_options::overwrite_existing);
  // Every model in every layout: samples[model][k] is model's k-th layout.
  std::vector<std::vector<cg::test::LayoutSample>> samples;
  for (const std::string& m : models) samples.push_back(cg::test::write_in_every_layout(cg::read_model_file((ours / m).string())));
  const std::size_t layouts = samples.front().size();
  std::map<std::string, cg::Image> reference;
  const cg::Image black{256, 256, std::vector<std::uint8_t>(256 * 256 * 4, 0)};
  for (const StaffScene& s : scenes) {
    reference[s.name] = draw(ours / (s.name + ".xml"), s.lit);
    const long drawn_pixels = differing_pixels(reference[s.name], black);
    EXPECT_GT(drawn_pixels, 200) << s.name << " draws " << drawn_pixels << " pixels: the comparison would prove little";
  }
  int drawn = 0;
  for (std::size_t k = 0; k < layouts; ++k) {
    const fs::path folder = cg::test::scratch_dir("layouts_" + samples.front()[k].name);
    for (std::size_t m = 0; m < models.size(); ++m) {
      std::ofstream(folder / models[m], std::ios::binary) << samples[m][k].text;
    }
    for (const StaffScene& s : scenes) {
      if (s.lit && !(samples.front()[k].attributes & cg::kNormal)) continue;
      fs::copy_file(ours / (s.name + ".xml"), folder / (s.name + ".xml"), fs::copy_options::overwrite_existing);
      const long differ = differing_pixels(reference[s.name], draw(folder / (s.name + ".xml"), s.lit));
      EXPECT_EQ(differ, 0) << s.name << " with its models in layout " << samples.front()[k].name;
      ++drawn;
    }
    fs::remove_all(folder);
  }
  EXPECT_GE(drawn, 9 * static_cast<int>(layouts));
  fs::remove_all(ours);
}

}  // namespace
