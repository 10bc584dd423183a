// Every glTF file the toolchain writes passes the Khronos glTF-Validator with no error and no
// warning (infos and hints, such as "this TEXCOORD_0 is unused" for an untextured model, are
// allowed): each primitive and the teapot from the generator, every golden scene, every staff
// scene and the solar system demo from `engine --export`, as .glb and as .gltf, in both animation
// layouts (the staff's scenes with cubic paths too).
// The validator is the pinned npm package installed by the gltf_validator_install fixture; the
// tests skip, saying so, only where node is not installed at all.
#include <cstdlib>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "cg/text.hpp"
#include "support/missing_tool.hpp"
#include "support/model_fixtures.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;

std::string validator_dir() { return cg::test::binary_dir() + "/gltf-validator"; }

bool node_installed() {
  return cg::test::run_process({"/bin/sh", "-c", "command -v node >/dev/null"}).exit_code == 0;
}

// Runs the validator on `files` (in `dir`); every file must report 0 errors and 0 warnings.
void expect_valid(const std::string& dir, const std::vector<std::string>& files) {
  ASSERT_TRUE(fs::exists(validator_dir() + "/node_modules/gltf-validator"))
      << "the validator is not installed in " << validator_dir()
      << "; the gltf_validator_install test installs it (ctest -R gltf)";
  std::vector<std::string> argv = {"node", validator_dir() + "/validate.mjs"};
  argv.insert(argv.end(), files.begin(), files.end());
  argv.insert(argv.begin(), "/usr/bin/env");
  const cg::test::ProcessResult r = cg::test::run_process(argv, dir);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const std::string& f : files)
    EXPECT_NE(r.out.find(f + ": 0 errors, 0 warnings"), std::string::npos) << "validator on " << f << ":\n" << r.out;
  std::printf("%s", r.out.c_str());
}

void run_ok(const std::vector<std::string>& argv, const std::string& dir) {
  const cg::test::ProcessResult r = cg::test::run_process(argv, dir);
  ASSERT_EQ(r.exit_code, 0) << argv[0] << " " << argv[1] << ": " << r.err;
}

class Validator : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!node_installed()) CG_SKIP_MISSING("node is not installed (scripts/install-deps.sh installs it)");
  }
};

// The check bites: a file with a mistake in it does not pass.
TEST_F(Validator, a_broken_file_fails_it) {
  const std::string dir = cg::test::scratch_dir("gltf_broken");
  run_ok({CG_GENERATOR_EXE, "box", "1", "1", "box.gltf"}, dir);
  std::string json = cg::read_file(dir + "/box.gltf");
  const auto at = json.find("\"POSITION\": 0");
  ASSERT_NE(at, std::string::npos) << json;
  json.replace(at, std::strlen("\"POSITION\": 0"), "\"POSITION\": 1");  // the normals: no min/max
  std::ofstream(dir + "/box.gltf", std::ios::trunc) << json;
  ASSERT_TRUE(fs::exists(validator_dir() + "/node_modules/gltf-validator"));
  const auto r = cg::test::run_process({"/usr/bin/env", "node", validator_dir() + "/validate.mjs", "box.gltf"}, dir);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_EQ(r.out.find("box.gltf: 0 errors"), std::string::npos) << r.out;
}

TEST_F(Validator, every_primitive_and_the_teapot_from_the_generator) {
  const std::string dir = cg::test::scratch_dir("gltf_primitives");
  const std::vector<std::vector<std::string>> commands = {
      {"plane", "2", "3"},         {"box", "2", "3"},          {"sphere", "1", "10", "10"},
      {"cone", "1", "2", "4", "3"}, {"cylinder", "1", "2", "12", "3"}, {"torus", "1", "0.3", "16", "8"},
      {"ring", "1", "2", "24"},    {"ring", "0", "2", "24"},
      {"patch", cg::test::source_dir() + "/examples/teapot.patch", "10"}};
  std::vector<std::string> files;
  for (const auto& c : commands)
    for (const char* ext : {".glb", ".gltf"}) {
      std::vector<std::string> argv = {CG_GENERATOR_EXE};
      argv.insert(argv.end(), c.begin(), c.end());
      files.push_back(c[0] + std::to_string(files.size()) + ext);
      argv.push_back(files.back());
      run_ok(argv, dir);
    }
  expect_valid(dir, files);
}

TEST_F(Validator, every_golden_scene_exported) {
  const std::string dir = cg::test::scratch_dir("gltf_golden");
  cg::test::write_test_models(dir);
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(cg::test::source_dir() + "/tests/data/golden_scenes")) {
    const std::string name = e.path().stem().string();
    const std::string scene = cg::test::copy_golden_scene(name, dir);
    for (const char* ext : {".glb", ".gltf"}) {
      files.push_back(name + ext);
      run_ok({CG_ENGINE_EXE, scene, "--export", files.back()}, dir);
    }
  }
  expect_valid(dir, files);
}

TEST_F(Validator, every_staff_scene_exported) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const std::string dir = cg::test::scratch_dir("gltf_staff");
  const std::string official = cg::test::official_dir();
  for (const auto& m : cg::test::staff_model_commands(official)) {
    std::vector<std::string> argv = {CG_GENERATOR_EXE};
    argv.insert(argv.end(), m.begin(), m.end());
    run_ok(argv, dir);
  }
  std::vector<std::string> files;
  for (const char* phase : {"phase_1", "phase_2", "phase_3", "phase_4"})
    for (const auto& e : fs::directory_iterator(official + "/" + phase)) {
      if (e.path().extension() != ".xml") continue;
      files.push_back(e.path().stem().string() + (files.size() % 2 ? ".gltf" : ".glb"));
      run_ok({CG_ENGINE_EXE, e.path().string(), "--export", files.back()}, dir);
      // Each in the other layout and with cubic paths too.
      const std::string stem = e.path().stem().string();
      run_ok({CG_ENGINE_EXE, e.path().string(), "--export", stem + "_loops.glb", "--export-animation", "loops"}, dir);
      run_ok({CG_ENGINE_EXE, e.path().string(), "--export", stem + "_cubic.glb", "--export-interpolation", "cubic"},
             dir);
      files.push_back(stem + "_loops.glb");
      files.push_back(stem + "_cubic.glb");
    }
  EXPECT_GE(files.size(), 3 * 17u);
  expect_valid(dir, files);
}

TEST_F(Validator, the_solar_system_demo_exported) {
  // The demo's models and textures are made by the build into <build>/examples.
  const std::string models = cg::test::binary_dir() + "/examples";
  const std::string dir = cg::test::scratch_dir("gltf_demo");
  const std::string scene = cg::test::source_dir() + "/examples/solar.xml";
  run_ok({CG_ENGINE_EXE, scene, "--export", dir + "/solar.glb"}, models);
  run_ok({CG_ENGINE_EXE, scene, "--export", dir + "/solar_loops.glb", "--export-animation", "loops"}, models);
  expect_valid(dir, {"solar.glb", "solar_loops.glb"});
}

}  // namespace
