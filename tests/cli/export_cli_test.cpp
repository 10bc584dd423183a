// glTF from the command line: `engine SCENE --export FILE.glb|.gltf` (no display needed) and the
// generator's .glb / .gltf outputs; their messages, files and refusals.
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "cg/model_io.hpp"
#include "cg/text.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;

const char* kScene = R"(<world>
  <camera><position x="4" y="3" z="5"/><lookAt x="0" y="0" z="0"/></camera>
  <group>
    <transform><rotate time="4" x="0" y="1" z="0"/></transform>
    <models><model file="box.3d"/></models>
  </group>
</world>)";

class ExportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::string(CG_ENGINE_EXE).empty()) GTEST_SKIP() << "the engine is not built";
    dir_ = cg::test::scratch_dir("export_cli");
    const auto r = cg::test::run_process({CG_GENERATOR_EXE, "box", "1", "2", "box.3d"}, dir_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::ofstream(dir_ + "/scene.xml") << kScene;
  }
  cg::test::ProcessResult engine(std::vector<std::string> args) {
    args.insert(args.begin(), CG_ENGINE_EXE);
    return cg::test::run_process(args, dir_, {"DISPLAY="});
  }
  std::string dir_;
};

TEST_F(ExportCli, glb_without_a_display_says_what_it_wrote) {
  const auto r = engine({"scene.xml", "--export", "out.glb"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("wrote out.glb ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 mesh, 1 material, 0 textures, 0 lights, 1 camera"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("animation: 1 animation repeating every 4 s (the common cycle: seamless); 1 channel, 21 keys"),
            std::string::npos)
      << r.out;
  const std::string bytes = cg::read_file(dir_ + "/out.glb");
  ASSERT_GT(bytes.size(), 20u);
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
}

TEST_F(ExportCli, gltf_writes_its_bin_beside_it) {
  const auto r = engine({"scene.xml", "--export", "out.gltf"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote out.gltf with out.bin ("), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir_ + "/out.bin"));
  EXPECT_NE(cg::read_file(dir_ + "/out.gltf").find("\"uri\": \"out.bin\""), std::string::npos);
}

TEST_F(ExportCli, export_cycle_sets_the_animations_length) {
  const auto r = engine({"scene.xml", "--export", "out.glb", "--export-cycle", "6"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("repeating every 6 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of 1 motions jump back to their start at each repeat (--export-animation loops: one "
                       "animation a period, which a player loops on its own, never jumping)\n"),
            std::string::npos)
      << r.out;
}

TEST_F(ExportCli, export_animation_loops_writes_one_loop_a_period) {
  const auto r = engine({"scene.xml", "--export", "out.glb", "--export-animation", "loops"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("animation: 1 loop, one a period (4 s to 4 s), each looped by the player, together "
                       "repeating every 4 s; drift from the engine at most 0 laps an hour; 1 channel, 21 keys"),
            std::string::npos)
      << r.out;
}

TEST_F(ExportCli, export_layout_and_interpolation_refuse_what_they_do_not_know) {
  auto r = engine({"scene.xml", "--export", "out.glb", "--export-animation", "loop"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--export-animation needs cycle or loops, got \"loop\""), std::string::npos) << r.err;
  r = engine({"scene.xml", "--export", "out.glb", "--export-interpolation", "step"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--export-interpolation needs linear or cubic, got \"step\""), std::string::npos) << r.err;
  r = engine({"scene.xml", "--export", "out.glb", "--export-animation", "loops", "--export-cycle", "8"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--export-cycle is for --export-animation cycle"), std::string::npos) << r.err;
  r = engine({"scene.xml", "--export-interpolation", "cubic"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir_ + "/out.glb"));
}

TEST_F(ExportCli, export_with_headless_also_renders) {
  const auto r = engine({"scene.xml", "--export", "out.glb", "--headless", "--output", "f.png", "--size", "32x32"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ + "/out.glb"));
  EXPECT_TRUE(fs::exists(dir_ + "/f.png"));
}

TEST_F(ExportCli, refusals_name_the_argument_and_leave_nothing) {
  auto r = engine({"scene.xml", "--export", "out.obj"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--export needs a FILE.glb or FILE.gltf, got \"out.obj\""), std::string::npos) << r.err;
  r = engine({"scene.xml", "--export-cycle", "5"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--export-cycle is for --export"), std::string::npos) << r.err;
  r = engine({"scene.xml", "--export", "no/such/folder/out.glb"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no/such/folder/out.glb: cannot write"), std::string::npos) << r.err;
  r = engine({"missing.xml", "--export", "out.glb"});
  EXPECT_EQ(r.exit_code, 1);
  for (const auto& e : fs::directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "box.3d" || name == "scene.xml") << "left behind: " << name;
  }
}

TEST(GeneratorGltf, glb_and_gltf_by_extension) {
  const std::string dir = cg::test::scratch_dir("generator_gltf");
  auto r = cg::test::run_process({CG_GENERATOR_EXE, "sphere", "1", "8", "6", "s.glb"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote s.glb: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(glTF, "), std::string::npos) << r.out;
  EXPECT_EQ(cg::read_file(dir + "/s.glb").substr(0, 4), "glTF");
  r = cg::test::run_process({CG_GENERATOR_EXE, "--indexed", "box", "1", "1", "b.gltf"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/b.gltf"));  // not b.gltf.indexed: glTF is always indexed
  EXPECT_TRUE(fs::exists(dir + "/b.bin"));
  EXPECT_EQ(cg::format_for_path("x.GLB", false), cg::ModelFormat::kGltf);
}

}  // namespace
