// Every export plays as the engine does in players that share no code with the exporter:
// three.js's own animation system (GLTFLoader and AnimationMixer in node, tests/player/
// play_three.mjs) and, where it is installed, Blender's glTF importer run headless
// (tests/player/play_blender.py). Each compares every group's node, at 200 times spread over the
// animation, with the engine's world matrices (tests/player/world_matrices.cpp): the staff's
// test_3_1 and the solar system demo, in both layouts (--export-animation cycle and loops; the
// loops over three cycles, as they stay exact for all time). A key moved on purpose must fail it.
// The three.js tests skip only where node is not installed; the Blender ones where blender is not.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/model_fixtures.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;

std::string player_dir() { return cg::test::binary_dir() + "/gltf-player"; }

bool installed(const char* program) {
  return cg::test::run_process({"/bin/sh", "-c", std::string("command -v ") + program + " >/dev/null"}).exit_code == 0;
}

// One scene exported in one layout, with the engine's world matrices beside it.
struct Export {
  std::string glb, engine_json;
};

// Exports `scene` (models found from `models`) as dir/name.glb with `layout`, and writes the
// engine's world matrices at 200 times over `laps` cycles as dir/name.json (with fps > 0, at
// whole frames of that rate).
Export export_scene(const std::string& scene, const std::string& models, const std::string& dir,
                    const std::string& name, const std::string& layout, double laps, int fps = 0) {
  Export e{dir + "/" + name + ".glb", dir + "/" + name + ".json"};
  auto r = cg::test::run_process({CG_ENGINE_EXE, scene, "--export", e.glb, "--export-animation", layout}, models);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::printf("%s", r.out.c_str());
  std::vector<std::string> argv = {CG_WORLD_MATRICES_EXE, scene, "200", std::to_string(laps)};
  if (fps > 0) argv.push_back(std::to_string(fps));
  r = cg::test::run_process(argv, models);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::ofstream(e.engine_json) << r.out;
  return e;
}

cg::test::ProcessResult play_three(const Export& e, bool corrupt = false) {
  std::vector<std::string> argv = {"/usr/bin/env", "node", player_dir() + "/play_three.mjs", e.glb, e.engine_json};
  if (corrupt) argv.push_back("--corrupt-key");
  const auto r = cg::test::run_process(argv);
  std::printf("three.js: %s%s", r.out.c_str(), r.err.c_str());
  return r;
}

// Blender plays whole frames, 24 a second by default: the engine's times for it are those.
constexpr int kBlenderFps = 24;

cg::test::ProcessResult play_blender(const Export& e, bool corrupt = false, double min_period = 0) {
  std::vector<std::string> argv = {"/usr/bin/env", "blender", "--background", "--factory-startup",
                                   "--python-exit-code", "2", "--python", player_dir() + "/play_blender.py",
                                   "--", e.glb, e.engine_json, "--min-period", std::to_string(min_period)};
  if (corrupt) argv.push_back("--corrupt-key");
  const auto r = cg::test::run_process(argv);
  // Blender's own chatter aside, the script prints one line starting with "blender: ".
  const auto at = r.out.find("blender: {");
  std::printf("%s\n", at == std::string::npos ? (r.out + r.err).c_str() : r.out.substr(at, r.out.find('\n', at) - at).c_str());
  return r;
}

class Players : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!installed("node")) GTEST_SKIP() << "node is not installed (scripts/install-deps.sh installs it)";
    ASSERT_TRUE(fs::exists(player_dir() + "/node_modules/three"))
        << "three.js is not installed in " << player_dir() << "; the gltf_player_install test installs it";
  }

  // test_3_1 with its models, made by the generator into a scratch folder.
  std::string staff_scene(const std::string& dir) {
    for (const auto& m : cg::test::staff_model_commands(cg::test::official_dir())) {
      std::vector<std::string> argv = {CG_GENERATOR_EXE};
      argv.insert(argv.end(), m.begin(), m.end());
      const auto r = cg::test::run_process(argv, dir);
      EXPECT_EQ(r.exit_code, 0) << r.err;
    }
    return cg::test::official_dir() + "/phase_3/test_3_1.xml";
  }

  static std::string demo() { return cg::test::source_dir() + "/examples/solar.xml"; }
  static std::string demo_models() { return cg::test::binary_dir() + "/examples"; }
};

TEST_F(Players, test_3_1_plays_in_three_js_as_in_the_engine_in_both_layouts) {
  if (!cg::test::official_available()) GTEST_SKIP() << "no staff scenes in " << cg::test::official_dir();
  const std::string dir = cg::test::scratch_dir("player_three_test_3_1");
  const std::string scene = staff_scene(dir);
  EXPECT_EQ(play_three(export_scene(scene, dir, dir, "cycle", "cycle", 1)).exit_code, 0);
  EXPECT_EQ(play_three(export_scene(scene, dir, dir, "loops", "loops", 3)).exit_code, 0);
}

TEST_F(Players, the_demo_plays_in_three_js_as_in_the_engine_in_both_layouts) {
  const std::string dir = cg::test::scratch_dir("player_three_demo");
  EXPECT_EQ(play_three(export_scene(demo(), demo_models(), dir, "cycle", "cycle", 1)).exit_code, 0);
  // Two cycles: 1.8 hours, past the hour within which the loops' float lengths keep their drift
  // inside the bounds (docs/formats.md); it grows slowly on from there.
  const Export loops = export_scene(demo(), demo_models(), dir, "loops", "loops", 2);
  EXPECT_EQ(play_three(loops).exit_code, 0);
  EXPECT_LE(fs::file_size(loops.glb), 2u << 20) << "the demo in loops is meant to be at most 2 MiB";
}

// The demo in loops, and test_3_1 in cycle where the staff's scenes are here.
TEST_F(Players, a_key_moved_on_purpose_fails_the_three_js_comparison) {
  const std::string dir = cg::test::scratch_dir("player_three_corrupt");
  std::vector<Export> exports = {export_scene(demo(), demo_models(), dir, "demo", "loops", 1)};
  if (cg::test::official_available()) exports.push_back(export_scene(staff_scene(dir), dir, dir, "t31", "cycle", 1));
  for (const Export& e : exports) {
    EXPECT_EQ(play_three(e).exit_code, 0) << e.glb;
    const auto r = play_three(e, true);
    EXPECT_EQ(r.exit_code, 1) << e.glb << ": " << r.out << r.err;
    EXPECT_NE(r.out.find("\"corrupted\":{"), std::string::npos) << r.out;
  }
}

class BlenderPlayer : public Players {
 protected:
  void SetUp() override {
    Players::SetUp();
    if (!installed("blender")) GTEST_SKIP() << "blender is not installed (optional: apt-get install blender)";
  }
};

TEST_F(BlenderPlayer, test_3_1_plays_in_blender_as_in_the_engine_in_both_layouts) {
  if (!cg::test::official_available()) GTEST_SKIP() << "no staff scenes in " << cg::test::official_dir();
  const std::string dir = cg::test::scratch_dir("player_blender_test_3_1");
  const std::string scene = staff_scene(dir);
  EXPECT_EQ(play_blender(export_scene(scene, dir, dir, "cycle", "cycle", 1, kBlenderFps)).exit_code, 0);
  const Export loops = export_scene(scene, dir, dir, "loops", "loops", 3, kBlenderFps);
  EXPECT_EQ(play_blender(loops).exit_code, 0);
  EXPECT_EQ(play_blender(loops, true).exit_code, 1) << "a key moved on purpose must fail it";
}

// Over the demo's 3296 s, every group that turns no faster than once a second; the faster ones
// (the moons' 0.0175 s to 0.9 s spins) are reported apart: Blender's float frame clock is too
// coarse for them late in the cycle (docs/formats.md has the figures).
TEST_F(BlenderPlayer, the_demo_plays_in_blender_as_in_the_engine_in_both_layouts) {
  const std::string dir = cg::test::scratch_dir("player_blender_demo");
  const Export loops = export_scene(demo(), demo_models(), dir, "loops", "loops", 1, kBlenderFps);
  EXPECT_EQ(play_blender(loops, false, 1.0).exit_code, 0);
  EXPECT_EQ(play_blender(export_scene(demo(), demo_models(), dir, "cycle", "cycle", 1, kBlenderFps), false, 1.0).exit_code, 0);
}

}  // namespace
