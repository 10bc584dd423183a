// The engine's command line as users (and other tools) rely on it: flag names, outputs, exits.
#include <filesystem>

#include <gtest/gtest.h>

#include "cg/image.hpp"
#include "cg/model_io.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;
using cg::test::run_process;

class EngineCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cg::test::scratch_dir("engine_cli");
    const auto r = run_process({CG_GENERATOR_EXE, "sphere", "1", "10", "10", "sphere.3d"}, dir_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::FILE* f = std::fopen((dir_ + "/scene.xml").c_str(), "w");
    std::fputs(
        "<world>\n  <window width=\"120\" height=\"90\" />\n  <camera>\n"
        "    <position x=\"3\" y=\"2\" z=\"4\" />\n    <lookAt x=\"0\" y=\"0\" z=\"0\" />\n  </camera>\n"
        "  <group>\n    <transform><rotate time=\"4\" x=\"0\" y=\"1\" z=\"0\" /></transform>\n"
        "    <models><model file=\"sphere.3d\" /></models>\n  </group>\n</world>\n",
        f);
    std::fclose(f);
  }
  cg::test::ProcessResult engine(std::vector<std::string> args, std::vector<std::string> env = {}) {
    args.insert(args.begin(), CG_ENGINE_EXE);
    env.push_back("DISPLAY=");  // headless means no display at all
    return run_process(args, dir_, env);
  }
  std::string dir_;
};

TEST_F(EngineCli, headless_writes_a_png_of_the_window_size_without_a_display) {
  const auto r = engine({"scene.xml", "--headless", "--output", "out.png"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote out.png (120x90, t=0 s)"), std::string::npos) << r.out;
  const cg::Image image = cg::read_image(dir_ + "/out.png");
  EXPECT_EQ(image.width, 120);
  EXPECT_EQ(image.height, 90);
}

TEST_F(EngineCli, size_time_and_drawing_flags_are_accepted) {
  const auto r = engine({"scene.xml", "--headless", "--output", "o.png", "--time", "1.5", "--size", "64x48",
                         "--wireframe", "--axes", "--curves", "--no-lighting", "--no-textures", "--no-cull",
                         "--no-frustum-culling"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(cg::read_image(dir_ + "/o.png").width, 64);
}

TEST_F(EngineCli, frames_and_fps_write_a_numbered_sequence) {
  fs::create_directories(dir_ + "/seq");
  const auto again = engine({"scene.xml", "--headless", "--output", "seq/f.png", "--frames", "3", "--fps", "2"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  for (const char* name : {"f_0000.png", "f_0001.png", "f_0002.png"})
    EXPECT_TRUE(fs::exists(dir_ + "/seq/" + name)) << name;
  EXPECT_NE(again.out.find("t=1 s"), std::string::npos) << again.out;
}

TEST_F(EngineCli, frames_at_different_times_differ_and_the_same_time_repeats) {
  ASSERT_EQ(engine({"scene.xml", "--headless", "--output", "a.png", "--time", "0.5", "--wireframe"}).exit_code, 0);
  ASSERT_EQ(engine({"scene.xml", "--headless", "--output", "b.png", "--time", "0.5", "--wireframe"}).exit_code, 0);
  ASSERT_EQ(engine({"scene.xml", "--headless", "--output", "c.png", "--time", "1.5", "--wireframe"}).exit_code, 0);
  const auto a = cg::read_image(dir_ + "/a.png"), b = cg::read_image(dir_ + "/b.png"),
             c = cg::read_image(dir_ + "/c.png");
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_NE(a.pixels, c.pixels);
}

TEST_F(EngineCli, bad_command_lines_exit_2_with_usage) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{}, {"scene.xml", "--headless"}, {"scene.xml", "--bogus"},
        {"scene.xml", "--headless", "--output", "o.png", "--size", "0x10"},
        {"scene.xml", "--headless", "--output", "o.png", "--size", "100000x10"},
        {"scene.xml", "--headless", "--output", "o.png", "--frames", "-1"},
        {"scene.xml", "--headless", "--output", "o.png", "--time", "nan"},
        {"scene.xml", "--output", "o.png"}, {"a.xml", "b.xml"}}) {
    const auto r = engine(args);
    EXPECT_EQ(r.exit_code, 2) << testing::PrintToString(args) << "\n" << r.err;
    EXPECT_NE(r.err.find("usage: engine"), std::string::npos) << testing::PrintToString(args);
  }
}

TEST_F(EngineCli, headless_frames_never_show_the_panel) {
  ASSERT_EQ(engine({"scene.xml", "--headless", "--output", "a.png"}).exit_code, 0);
  ASSERT_EQ(engine({"scene.xml", "--headless", "--output", "b.png", "--no-ui"}).exit_code, 0);
  EXPECT_EQ(cg::read_image(dir_ + "/a.png").pixels, cg::read_image(dir_ + "/b.png").pixels);
}

TEST_F(EngineCli, a_bad_value_is_named_with_its_flag) {
  const auto r = engine({"scene.xml", "--headless", "--output", "o.png", "--size", "12by3"});
  EXPECT_NE(r.err.find("--size needs WIDTHxHEIGHT, got \"12by3\""), std::string::npos) << r.err;
}

TEST_F(EngineCli, a_missing_scene_file_is_named_and_exits_1) {
  const auto r = engine({"nope.xml", "--headless", "--output", "o.png"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nope.xml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ + "/o.png"));
}

TEST_F(EngineCli, without_a_display_the_window_mode_says_what_to_do) {
  const auto r = engine({"scene.xml"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--headless"), std::string::npos) << r.err;
}

TEST_F(EngineCli, an_unwritable_output_is_named) {
  const auto r = engine({"scene.xml", "--headless", "--output", "no/such/dir/o.png"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no/such/dir/o.png"), std::string::npos) << r.err;
}

TEST_F(EngineCli, help_and_version) {
  const auto help = engine({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  for (const char* flag : {"--headless", "--output", "--time", "--size", "--frames", "--fps", "--wireframe",
                           "--axes", "--curves", "--script", "--no-ui"})
    EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
  const auto version = engine({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("engine ", 0), 0u) << version.out;
}

}  // namespace
