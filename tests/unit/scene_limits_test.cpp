// Limits that keep loading linear and messages honest: capped warnings, attribute floods cut
// before tinyxml2, camera overflow named as such, script steps that no window can give refused
// at their line, and the engine's output rules (known extensions, never one of the run's inputs).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cg/error.hpp"
#include "cg/model_io.hpp"
#include "output/output_names.hpp"
#include "primitives/primitives.hpp"
#include "scene/scene.hpp"
#include "scene/load_context.hpp"
#include "scene/xml_limits.hpp"
#include "support/paths.hpp"
#include "view/input_script.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using namespace cg::scene;

class SceneLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cg::test::scratch_dir("scene_limits-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    cg::write_model_file(dir_ + "/m.3d", cg::primitives::box(1, 1), cg::ModelFormat::kTriangles);
    file_ = dir_ + "/scene.xml";
  }
  static std::string world(const std::string& group_content) {
    return "<world>\n<group>\n" + group_content + "\n<models><model file=\"m.3d\"/></models>\n</group>\n</world>\n";
  }
  // Read with --strict: the refusals that option keeps.
  std::string error_of(const std::string& text) const {
    try {
      LoadOptions strict;
      strict.strict = true;
      parse_scene(text, file_, strict);
    } catch (const cg::UserError& e) {
      return e.what();
    }
    return "";
  }
  std::string dir_, file_;
};

TEST_F(SceneLimits, warnings_past_ten_are_counted_in_one_line) {
  std::string unknown;
  for (int i = 0; i < 25; ++i) unknown += "<sparkle/>\n";
  const Scene s = parse_scene(world(unknown), file_);
  ASSERT_EQ(s.warnings.size(), kMaxWarnings + 1);
  EXPECT_EQ(s.warnings[0], file_ + ":3: warning: unknown element <sparkle> ignored");
  EXPECT_EQ(s.warnings[9], file_ + ":12: warning: unknown element <sparkle> ignored");
  EXPECT_EQ(s.warnings[10], file_ + ": warning: \u2026 and 15 more warnings");
  // Ten exactly: no count line.
  EXPECT_EQ(parse_scene(world(std::string(unknown, 0, 11 * 10)), file_).warnings.size(), 10u);
}

TEST_F(SceneLimits, notes_on_the_models_it_names_share_the_cap) {
  // Each model file in another group's layout adds a note of how it was read: a scene naming 25
  // of them still gives ten warnings and one count line.
  std::string models;
  for (int i = 0; i < 25; ++i) {
    const std::string name = "legacy" + std::to_string(i) + ".3d";
    std::ofstream(dir_ + "/" + name) << "3\n0 0 0\n1 0 0\n0 1 0\n";
    models += "<model file=\"" + name + "\"/>\n";
  }
  const Scene s = parse_scene("<world>\n<group>\n<models>\n" + models + "</models>\n</group>\n</world>\n", file_);
  ASSERT_EQ(s.meshes.size(), 25u);
  ASSERT_EQ(s.warnings.size(), kMaxWarnings + 1);
  EXPECT_THAT(s.warnings[0], HasSubstr(file_ + ":4: warning: read "));
  EXPECT_EQ(s.warnings[10], file_ + ": warning: \u2026 and 15 more warnings");
}

TEST_F(SceneLimits, attributes_past_the_cap_are_cut_and_named_without_moving_lines) {
  std::string many = "<translate x=\"1\" y=\"2\" z=\"3\"";
  for (int i = 0; i < 1000; ++i) many += (i == 500 ? "\n a" : " a") + std::to_string(i) + "=\"v\"";
  const Scene s = parse_scene(world("<transform>" + many + "/>\n<scale x=\"2\" y=\"2\" z=\"2\"/></transform>"), file_);
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_EQ(s.warnings[0], file_ + ":3: warning: <translate> has 1 003 attributes; those after the first 256 are ignored");
  EXPECT_EQ(s.groups[0].transforms.size(), 2u);
  EXPECT_EQ(s.groups[0].transforms[1].where.line, 5) << "the newline inside the cut attributes still counts";
  // An error at an element that was cut says so.
  std::string late_x = "<translate";
  for (int i = 0; i < 300; ++i) late_x += " a" + std::to_string(i) + "=\"v\"";
  late_x += " x=\"1\" y=\"2\" z=\"3\"/>";
  EXPECT_EQ(error_of(world("<transform>" + late_x + "</transform>")),
            file_ + ":3: <translate> needs attribute x (attributes after the first 256 of this element were ignored)");
}

TEST_F(SceneLimits, the_attribute_cut_reads_tags_as_tinyxml2_does) {
  std::string text = "<!-- <a " + std::string(5, ' ') + "b=\"1\" c=\"2\"> --><e p='>' q=\"2\" r=\"3\"/><![CDATA[<x y=\"1\" z=\"2\">]]>";
  const std::string before = text;
  EXPECT_TRUE(drop_excess_attributes(text, 3).empty());
  EXPECT_EQ(text, before) << "three attributes, a '>' inside quotes, comments and CDATA untouched";
  const auto dropped = drop_excess_attributes(text, 2);
  ASSERT_EQ(dropped.size(), 1u);
  EXPECT_EQ(dropped[0].element, "e");
  EXPECT_EQ(dropped[0].total, 3u);
  EXPECT_NE(text.find("<e p='>' q=\"2\"      />"), std::string::npos) << text;
}

TEST_F(SceneLimits, a_camera_whose_view_overflows_a_float_says_so) {
  auto camera = [](const char* px, const char* lx, const char* up = "x=\"0\" y=\"1\" z=\"0\"") {
    return std::string("<world>\n<camera>\n<position x=\"") + px + "\" y=\"0\" z=\"0\"/>\n<lookAt x=\"" + lx +
           "\" y=\"0\" z=\"0\"/>\n<up " + up + "/>\n</camera>\n<group><models><model file=\"m.3d\"/></models></group>\n</world>\n";
  };
  EXPECT_EQ(error_of(camera("3e38", "-3e38")),
            file_ + ":4: camera lookAt (-3e+38 0 0) is too far from its position (3e+38 0 0): the view direction overflows a float");
  EXPECT_THAT(error_of(camera("1e20", "0")), HasSubstr("the view direction overflows a float"));
  EXPECT_EQ(error_of(camera("10", "0", "x=\"0\" y=\"3e38\" z=\"3e38\"")),
            file_ + ":5: camera up (0 3e+38 3e+38) is so long that its length overflows a float");
  const std::string tiny_fov = camera("10", "0");
  EXPECT_EQ(error_of(tiny_fov.substr(0, tiny_fov.find("</camera>")) + "<projection fov=\"1e-37\" near=\"1\" far=\"100\"/>\n" +
                     tiny_fov.substr(tiny_fov.find("</camera>"))),
            file_ + ":6: projection fov 1e-37 is so small that the projection overflows a float");
  // Large but representable: loads, and a real "parallel" is still called that.
  EXPECT_EQ(error_of(camera("1e15", "0")), "");
  EXPECT_THAT(error_of(camera("10", "0", "x=\"1e15\" y=\"0\" z=\"0\"")), HasSubstr("is parallel to the view direction"));
}

TEST(ScriptLimits, steps_no_window_can_give_are_refused_at_their_line) {
  auto error_of = [](const std::string& text) {
    try {
      cg::view::parse_input_script(text, "s.txt");
    } catch (const cg::UserError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of("key m\nresize 100000 100000\n"), "s.txt:2: resize needs a width and height in 0..8192, got \"100000\" \"100000\"");
  EXPECT_EQ(error_of("resize 0 0\nresize 8192 8192\n"), "") << "a minimised window reports 0 x 0";
  EXPECT_EQ(error_of("wheel 100000\n"), "s.txt:1: wheel needs a step count in -1000..1000, got \"100000\"");
  EXPECT_EQ(error_of("screenshot scene.xml\n"), "s.txt:1: screenshot needs a file name ending in .png, got \"scene.xml\"");
  EXPECT_EQ(error_of("screenshot SHOT.PNG\n"), "");
  std::string many;
  for (int i = 0; i < 1001; ++i) many += "wheel 1000\n";
  EXPECT_EQ(error_of(many), "s.txt:1001: the script has more than 1 000 000 steps");
  EXPECT_EQ(error_of("j\x1bump\n"), "s.txt:1: unknown script command \"j\\x1bump\" (key, press, release, move, click, "
                                     "drag, wheel, resize, advance, screenshot, click-panel, wait-reload, quit)");
}

TEST_F(SceneLimits, output_names_need_a_known_extension_unless_they_are_a_device_or_a_fifo) {
  EXPECT_EQ(cg::engine::output_name_problem("f.png"), "");
  EXPECT_EQ(cg::engine::output_name_problem("dir.v2/F.PNG"), "");
  EXPECT_EQ(cg::engine::output_name_problem("clip.MP4"), "") << "a video";
  EXPECT_EQ(cg::engine::output_name_problem("scene.xml"), "ends in \".xml\"; the engine writes .png, .mp4, .webm or .gif files (name it FILE.png)");
  EXPECT_EQ(cg::engine::output_name_problem("dir.v2/frame"), "has no extension; the engine writes .png, .mp4, .webm or .gif files (name it FILE.png)");
  EXPECT_EQ(cg::engine::output_name_problem("frame."), "has no extension; the engine writes .png, .mp4, .webm or .gif files (name it FILE.png)");
  ASSERT_EQ(::mkfifo((dir_ + "/pipe").c_str(), 0600), 0);
  EXPECT_EQ(cg::engine::output_name_problem(dir_ + "/pipe"), "") << "a FIFO is written in place, whatever its name";
  ASSERT_FALSE(cg::engine::output_formats().empty());
  EXPECT_EQ(cg::engine::output_formats()[0].extension, ".png");
}

TEST_F(SceneLimits, an_input_is_recognised_through_any_name_link_or_hard_link) {
  std::ofstream(dir_ + "/t.png") << "not read";
  std::ofstream(dir_ + "/script.txt") << "quit\n";
  Scene scene = parse_scene(world(""), file_, LoadOptions{.read_assets = false});
  std::ofstream(file_) << "<world/>";
  scene.textures.push_back(TextureAsset{dir_ + "/t.png", {}});
  const cg::engine::RunInputs inputs(scene, dir_ + "/script.txt");
  fs::create_symlink("t.png", dir_ + "/link.png");
  fs::create_hard_link(dir_ + "/m.3d", dir_ + "/hard.png");
  EXPECT_EQ(inputs.input_named(file_), "the scene file");
  EXPECT_EQ(inputs.input_named(dir_ + "/../" + fs::path(dir_).filename().string() + "/scene.xml"), "the scene file");
  EXPECT_THAT(inputs.input_named(dir_ + "/link.png"), HasSubstr("the texture"));
  EXPECT_THAT(inputs.input_named(dir_ + "/hard.png"), HasSubstr("the model file"));
  EXPECT_EQ(inputs.input_named(dir_ + "/script.txt"), "the input script");
  EXPECT_EQ(inputs.input_named(dir_ + "/new.png"), "");
}

}  // namespace
