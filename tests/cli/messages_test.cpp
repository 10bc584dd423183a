// What users see when their input is hostile: every error and warning is one short line of valid
// UTF-8 without control bytes, whatever the names and values in the input hold (50 MB names,
// newlines, ESC, 0xff), and floods of warnings or attributes cost linear time and a few lines.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/limits.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;
using cg::test::ProcessResult;

constexpr int kSeconds = 60;

// True when `text` is valid UTF-8 with no control bytes except the newlines ending its lines.
bool clean_lines(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') { ++i; continue; }
    if (c < 0x20 || c == 0x7f) return false;
    std::size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (n == 0 || i + n > text.size()) return false;
    for (std::size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return false;
    i += n;
  }
  return true;
}

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

class Messages : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cg::test::scratch_dir("messages-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::copy_file(cg::test::source_dir() + "/tests/bad_inputs/shared/tri.3d", dir_ + "/tri.3d");
  }
  ProcessResult run(const std::string& exe, const std::vector<std::string>& args) {
    std::vector<std::string> argv{exe};
    argv.insert(argv.end(), args.begin(), args.end());
    const ProcessResult r = cg::test::run_process(cg::test::with_limits(argv, kSeconds, cg::test::kHostileRunBytes), dir_);
    EXPECT_NE(r.exit_code, 124) << "killed after " << kSeconds << " s";
    EXPECT_LT(r.exit_code, 128) << "ended by a signal";
    return r;
  }
  ProcessResult engine_on(const std::string& scene_text) {
    std::ofstream(dir_ + "/scene.xml", std::ios::binary) << scene_text;
    return run(CG_ENGINE_EXE, {"scene.xml", "--headless", "--output", "out.png", "--size", "16x16"});
  }
  static std::string with_model(const std::string& model) {
    return "<world>\n<group>\n<models>\n" + model + "\n</models>\n</group>\n</world>\n";
  }
  bool engine_built() const { return !std::string(CG_ENGINE_EXE).empty(); }
  std::string dir_;
};

TEST_F(Messages, a_fifty_megabyte_file_name_gives_one_short_line) {
  if (!engine_built()) GTEST_SKIP();
  const ProcessResult r = engine_on(with_model("<model file=\"" + std::string(50u << 20, 'a') + "\"/>"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(lines(r.err), 1u) << r.err.substr(0, 300);
  EXPECT_LT(r.err.size(), 300u) << r.err.substr(0, 300);
  EXPECT_NE(r.err.find("scene.xml:4: model file name \"aaaa"), std::string::npos) << r.err.substr(0, 300);
  EXPECT_NE(r.err.find("is 52 428 800 bytes long; a path holds at most 4096"), std::string::npos) << r.err.substr(0, 300);
}

TEST_F(Messages, a_long_name_within_path_limits_is_shortened_in_the_places_looked_at) {
  if (!engine_built()) GTEST_SKIP();
  const ProcessResult r = engine_on(with_model("<model file=\"" + std::string(4000, 'b') + ".3d\"/>"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(lines(r.err), 1u);
  EXPECT_LT(r.err.size(), 1000u) << r.err;
  EXPECT_NE(r.err.find("not found; looked for"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bbb.3d.indexed"), std::string::npos) << "the end of a long path (its file name) shows: " << r.err;
}

TEST_F(Messages, control_bytes_and_bad_utf8_in_names_are_escaped) {
  if (!engine_built()) GTEST_SKIP();
  const ProcessResult r = engine_on(with_model("<model file=\"x&#10;y\x1b[2J\xff\xfe.3d\"/>"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(clean_lines(r.err)) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("\"x\\x0ay\\x1b[2J\\xff\\xfe.3d\""), std::string::npos) << r.err;
  // Valid UTF-8 (a name in Portuguese) is kept as it is.
  const ProcessResult pt = engine_on(with_model("<model file=\"maçã.3d\"/>"));
  EXPECT_NE(pt.err.find("\"maçã.3d\" not found"), std::string::npos) << pt.err;
}

TEST_F(Messages, command_line_words_with_control_bytes_are_escaped) {
  const ProcessResult prim = run(CG_GENERATOR_EXE, {"sph\x1b[31mere", "1", "8", "8", "s.3d"});
  EXPECT_EQ(prim.exit_code, 2);
  const std::string first = prim.err.substr(0, prim.err.find('\n') + 1);
  EXPECT_EQ(first, "generator: unknown primitive \"sph\\x1b[31mere\"\n");
  const ProcessResult option = run(CG_GENERATOR_EXE, {"--fast\nlane", "box", "1", "2", "b.3d"});
  EXPECT_EQ(option.err.substr(0, option.err.find('\n') + 1), "generator: unknown option --fast\\x0alane\n");
  // An output name with control bytes is written under its real name, and shown escaped.
  const std::string odd = "odd\x1b\n.3d";
  const ProcessResult written = run(CG_GENERATOR_EXE, {"box", "1", "1", odd});
  EXPECT_EQ(written.exit_code, 0) << written.err;
  EXPECT_TRUE(fs::exists(dir_ + "/" + odd));
  EXPECT_TRUE(clean_lines(written.out)) << written.out;
  EXPECT_EQ(written.out.rfind("wrote odd\\x1b\\x0a.3d: ", 0), 0u) << written.out;
  if (engine_built()) {
    const ProcessResult e = run(CG_ENGINE_EXE, {"scene.xml", "--bogus\x1b"});
    EXPECT_EQ(e.err.substr(0, e.err.find('\n') + 1), "engine: unknown option --bogus\\x1b\n");
  }
}

TEST_F(Messages, a_hundred_thousand_unknown_attributes_load_in_linear_time_with_capped_warnings) {
  if (!engine_built()) GTEST_SKIP();
  // tinyxml2 compares each attribute with every one before it; 100 000 of them took 36 s before
  // the loader cut them (the time limit above kills a run that slow; no speed is asserted).
  std::string attributes;
  for (int i = 0; i < 200000; ++i) attributes += " a" + std::to_string(i) + "=\"1\"";
  const ProcessResult r =
      engine_on("<world>\n<group>\n<transform><translate x=\"1\" y=\"0\" z=\"0\"" + attributes +
                "/></transform>\n<models><model file=\"tri.3d\"/></models>\n</group>\n</world>\n");
  EXPECT_EQ(r.exit_code, 0) << r.err.substr(0, 500);
  EXPECT_EQ(lines(r.err), 11u) << r.err;
  EXPECT_NE(r.err.find("scene.xml:3: warning: <translate> has 200 003 attributes; those after the first 256 are ignored\n"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("scene.xml:3: warning: unknown attribute a0 on <translate> ignored\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("scene.xml: warning: \u2026 and 244 more warnings\n"), std::string::npos) << r.err;
}

TEST_F(Messages, a_flood_of_unknown_elements_gives_ten_warnings_and_a_count) {
  if (!engine_built()) GTEST_SKIP();
  std::string elements;
  for (int i = 0; i < 100000; ++i) elements += "<sparkle/>\n";
  const ProcessResult r = engine_on("<world>\n<group>\n" + elements + "<models><model file=\"tri.3d\"/></models>\n</group>\n</world>\n");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(lines(r.err), 11u) << r.err;
  EXPECT_NE(r.err.find("scene.xml:3: warning: unknown element <sparkle> ignored\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("scene.xml: warning: \u2026 and 99 990 more warnings\n"), std::string::npos) << r.err;
}

}  // namespace
