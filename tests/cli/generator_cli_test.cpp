// The real generator executable: the staff's commands, the output forms, and what a user sees on
// bad input (message, exit status, and no file left behind).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cg/model_io.hpp"
#include "cg/version.hpp"
#include "support/missing_tool.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;
using cg::test::ProcessResult;

ProcessResult generator(const std::vector<std::string>& args, const std::string& dir) {
  std::vector<std::string> argv{CG_GENERATOR_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  return cg::test::run_process(argv, dir);
}

std::string teapot() { return cg::test::source_dir() + "/examples/teapot.patch"; }

// Names of everything in `dir`, to show that a failed run left nothing (temporaries included).
std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A successful run prints exactly one line: "wrote <file>: <V> vertices, <T> triangles (...)".
// Checks it against the file, which must read back with that many triangles.
void expect_success(const ProcessResult& r, const std::string& dir, const std::string& file) {
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  std::smatch m;
  const std::regex line("wrote (\\S+): (\\d+) vertices, (\\d+) triangles \\([^)]*\\)\n");
  ASSERT_TRUE(std::regex_match(r.out, m, line)) << r.out;
  EXPECT_EQ(m[1].str(), file);
  const cg::Mesh mesh = cg::read_model_file(dir + "/" + file);
  EXPECT_EQ(std::to_string(mesh.triangle_count()), m[3].str());
  // (An OBJ reads back without the vertices no face uses, such as a sphere's spare pole copy.)
  if (file.size() < 4 || file.substr(file.size() - 4) != ".obj") {
    const std::size_t vertices = mesh.indexed() ? mesh.vertices.size() : mesh.triangle_count() * 3;
    EXPECT_EQ(std::to_string(vertices), m[2].str());
  }
}

// A refused command line: exit 2, the message on stderr followed by the usage, nothing on stdout.
void expect_usage_error(const ProcessResult& r, const std::string& message) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("generator: " + message), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("usage: generator"), std::string::npos) << r.err;
}

// ---- the staff's commands (../shared/official/README.md) --------------------------------------

TEST(GeneratorCli, staff_primitive_commands_succeed) {
  const std::string dir = cg::test::scratch_dir("cli_staff");
  const std::vector<std::vector<std::string>> commands = {
      {"cone", "1", "2", "4", "3", "cone_1_2_4_3.3d"}, {"sphere", "1", "10", "10", "sphere_1_10_10.3d"},
      {"sphere", "1", "8", "8", "sphere_1_8_8.3d"},     {"box", "2", "3", "box_2_3.3d"},
      {"plane", "2", "3", "plane_2_3.3d"}};
  for (const auto& c : commands) expect_success(generator(c, dir), dir, c.back());
  // The staff's scenes are wireframes of triangle lists: the plain file names, not .indexed.
  EXPECT_FALSE(cg::read_model_file(dir + "/box_2_3.3d").indexed());
  EXPECT_EQ(cg::read_model_file(dir + "/box_2_3.3d").triangle_count(), 6u * 2 * 3 * 3);
}

TEST(GeneratorCli, staff_patch_command_writes_the_indexed_file) {
  const std::string dir = cg::test::scratch_dir("cli_staff_patch");
  const ProcessResult r = generator({"patch", teapot(), "10", "bezier_10.3d"}, dir);
  expect_success(r, dir, "bezier_10.3d.indexed");
  const cg::Mesh mesh = cg::read_model_file(dir + "/bezier_10.3d.indexed");
  EXPECT_EQ(mesh.vertices.size(), 32u * 11 * 11);
  EXPECT_EQ(mesh.triangle_count(), 32u * 2 * 10 * 10);
  EXPECT_FALSE(fs::exists(dir + "/bezier_10.3d"));
}

TEST(GeneratorCli, staff_teapot_file_tessellates_like_ours) {
  const std::string staff = cg::test::official_dir() + "/phase_3/teapot.patch";
  if (!fs::exists(staff)) CG_SKIP_MISSING(std::string("staff files not found at ") + staff);
  const std::string dir = cg::test::scratch_dir("cli_staff_teapot");
  expect_success(generator({"patch", staff, "10", "theirs.3d"}, dir), dir, "theirs.3d.indexed");
  expect_success(generator({"patch", teapot(), "10", "ours.3d"}, dir), dir, "ours.3d.indexed");
  EXPECT_EQ(cg::read_model_file(dir + "/theirs.3d.indexed").vertices,
            cg::read_model_file(dir + "/ours.3d.indexed").vertices);
}

TEST(GeneratorCli, bezier_and_bezier_patch_are_names_of_patch) {
  const std::string dir = cg::test::scratch_dir("cli_aliases");
  fs::copy_file(teapot(), dir + "/teapot.patch");
  // The founding report's exact command: the output gains ".indexed".
  expect_success(generator({"bezier-patch", "teapot.patch", "20", "teapot.3d"}, dir), dir, "teapot.3d.indexed");
  expect_success(generator({"bezier", "teapot.patch", "3", "b.3d"}, dir), dir, "b.3d.indexed");
  expect_success(generator({"patch", "teapot.patch", "3", "p.3d"}, dir), dir, "p.3d.indexed");
  EXPECT_EQ(cg::read_model_file(dir + "/b.3d.indexed").vertices, cg::read_model_file(dir + "/p.3d.indexed").vertices);
  EXPECT_EQ(cg::read_model_file(dir + "/teapot.3d.indexed").triangle_count(), 32u * 2 * 20 * 20);
}

// ---- output forms -----------------------------------------------------------------------------

TEST(GeneratorCli, indexed_flag_writes_the_indexed_form_beside_the_name) {
  const std::string dir = cg::test::scratch_dir("cli_indexed");
  expect_success(generator({"--indexed", "sphere", "1", "10", "10", "s.3d"}, dir), dir, "s.3d.indexed");
  const cg::Mesh mesh = cg::read_model_file(dir + "/s.3d.indexed");
  EXPECT_TRUE(mesh.indexed());
  EXPECT_EQ(mesh.vertices.size(), 11u * 11);
  EXPECT_FALSE(fs::exists(dir + "/s.3d"));
  // The flag may come anywhere, and a name already ending in .indexed is kept.
  expect_success(generator({"box", "1", "2", "--indexed", "b.3d.indexed"}, dir), dir, "b.3d.indexed");
}

TEST(GeneratorCli, obj_extension_writes_wavefront_obj) {
  const std::string dir = cg::test::scratch_dir("cli_obj");
  expect_success(generator({"sphere", "1", "20", "20", "sphere.obj"}, dir), dir, "sphere.obj");
  std::ifstream in(dir + "/sphere.obj");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("\nv "), std::string::npos);
  EXPECT_NE(text.find("\nvn "), std::string::npos);
  EXPECT_NE(text.find("\nvt "), std::string::npos);
  // Faces name position/texcoord/normal, one index each, counted from 1.
  EXPECT_TRUE(std::regex_search(text, std::regex("\nf ([1-9][0-9]*)/\\1/\\1 ([1-9][0-9]*)/\\2/\\2 "))) << text.substr(0, 200);
}

TEST(GeneratorCli, every_primitive_writes_a_readable_file) {
  const std::string dir = cg::test::scratch_dir("cli_every");
  const std::vector<std::vector<std::string>> commands = {
      {"cylinder", "1", "2", "10", "3", "cyl.3d"}, {"torus", "2", "0.5", "12", "8", "torus.3d"},
      {"ring", "1.5", "3", "32", "ring.3d"},       {"ring", "0", "1", "8", "disc.3d"},
      {"plane", "1.5e0", "+4", "p.3d"}};
  for (const auto& c : commands) expect_success(generator(c, dir), dir, c.back());
}

TEST(GeneratorCli, help_lists_every_primitive_with_its_arguments) {
  const ProcessResult r = generator({"--help"}, "");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "");
  for (const char* usage :
       {"plane <length> <divisions> <file>", "box <length> <divisions> <file>",
        "sphere <radius> <slices> <stacks> <file>", "cone <radius> <height> <slices> <stacks> <file>",
        "cylinder <radius> <height> <slices> <stacks> <file>",
        "torus <radius> <tube-radius> <slices> <stacks> <file>",
        "ring <inner-radius> <outer-radius> <slices> <file>", "patch <patch-file> <tessellation> <file>",
        "bezier", "bezier-patch", "--indexed", "--version"})
    EXPECT_NE(r.out.find(usage), std::string::npos) << usage;
}

TEST(GeneratorCli, version_prints_name_and_version) {
  const ProcessResult r = generator({"--version"}, "");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, std::string("generator ") + cg::kVersion + "\n");
}

// ---- bad input --------------------------------------------------------------------------------

TEST(GeneratorCli, bad_counts_name_the_argument_and_the_value) {
  const std::string dir = cg::test::scratch_dir("cli_bad_counts");
  expect_usage_error(generator({"sphere", "1", "10.5", "10", "s.3d"}, dir),
                     "slices must be an integer >= 3, got \"10.5\"");
  expect_usage_error(generator({"sphere", "1", "2", "10", "s.3d"}, dir), "slices must be an integer >= 3, got \"2\"");
  expect_usage_error(generator({"sphere", "1", "10", "1", "s.3d"}, dir), "stacks must be an integer >= 2, got \"1\"");
  expect_usage_error(generator({"box", "2", "0", "b.3d"}, dir), "divisions must be an integer >= 1, got \"0\"");
  expect_usage_error(generator({"cone", "1", "2", "4", "x", "c.3d"}, dir), "stacks must be an integer >= 1, got \"x\"");
  expect_usage_error(generator({"plane", "1", "-3", "p.3d"}, dir), "divisions must be an integer >= 1, got \"-3\"");
  expect_usage_error(generator({"plane", "1", "99999999999999999999", "p.3d"}, dir), "divisions must be");
  expect_usage_error(generator({"patch", teapot(), "0", "t.3d"}, dir), "tessellation must be an integer >= 1, got \"0\"");
  EXPECT_TRUE(listing(dir).empty());
}

TEST(GeneratorCli, bad_sizes_are_refused_nan_and_infinity_included) {
  const std::string dir = cg::test::scratch_dir("cli_bad_sizes");
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "infinity", "-1", "0", "", "1,5", "2x", "+-1", "-+1", "0x10", "1e", ".", "1.5.2"})
    expect_usage_error(generator({"sphere", bad, "10", "10", "s.3d"}, dir),
                       std::string("radius must be a finite number > 0, got \"") + bad + "\"");
  // Past the limit: the limit is named, not finiteness.
  for (const char* big : {"1e39", "3e38", "1.5e30"})
    expect_usage_error(generator({"sphere", big, "10", "10", "s.3d"}, dir),
                       std::string("radius must be at most 1e30, got \"") + big + "\"");
  // Below the smallest normal float (1e-50 reads as 0): the lower limit, named.
  for (const char* tiny : {"1e-45", "1e-39", "1e-50", "-1e-50"})
    expect_usage_error(generator({"plane", tiny, "2", "p.3d"}, dir),
                       std::string("length must be at least 1.2e-38 (the smallest normal float; smaller sizes lose "
                                   "their precision), got \"") + tiny + "\"");
  expect_usage_error(generator({"cone", "1", "-2", "4", "3", "c.3d"}, dir), "height must be a finite number > 0, got \"-2\"");
  expect_usage_error(generator({"ring", "-1", "2", "8", "r.3d"}, dir), "inner-radius must be a finite number >= 0");
  expect_usage_error(generator({"ring", "2", "1", "8", "r.3d"}, dir), "inner-radius must be less than outer-radius");
  expect_usage_error(generator({"torus", "1", "1", "8", "8", "t.3d"}, dir), "tube-radius must be less than radius");
  EXPECT_TRUE(listing(dir).empty());
}

TEST(GeneratorCli, wrong_words_get_usage_and_exit_2) {
  const std::string dir = cg::test::scratch_dir("cli_bad_words");
  expect_usage_error(generator({}, dir), "missing primitive");
  expect_usage_error(generator({"pyramid", "1", "p.3d"}, dir), "unknown primitive \"pyramid\"");
  expect_usage_error(generator({"sphere", "1", "10", "s.3d"}, dir), "sphere takes 4 arguments");
  expect_usage_error(generator({"box", "1", "2", "3", "b.3d"}, dir), "box takes 3 arguments");
  expect_usage_error(generator({"--fast", "box", "1", "2", "b.3d"}, dir), "unknown option --fast");
  EXPECT_TRUE(listing(dir).empty());
}

TEST(GeneratorCli, too_large_requests_are_refused_before_any_work) {
  const std::string dir = cg::test::scratch_dir("cli_too_large");
  // Each would write far more than 4 GiB; refused from the formula, so no time and no file.
  for (const auto& c : std::vector<std::vector<std::string>>{{"sphere", "1", "100000", "100000", "s.3d"},
                                                             {"plane", "1", "1000000", "p.3d"},
                                                             {"--indexed", "box", "1", "100000", "b.3d"},
                                                             {"patch", teapot(), "100000", "t.3d"}}) {
    const ProcessResult r = generator(c, dir);
    expect_usage_error(r, "this would write about");
    EXPECT_NE(r.err.find("the limit is 4 GiB"), std::string::npos) << r.err;
  }
  expect_usage_error(generator({"sphere", "1", "1000001", "3", "s.3d"}, dir), "slices must be at most 1000000");
  EXPECT_TRUE(listing(dir).empty());
}

TEST(GeneratorCli, bad_patch_file_gets_file_line_and_exit_1) {
  const std::string dir = cg::test::scratch_dir("cli_bad_patch");
  {
    std::ofstream bad(dir + "/bad.patch");
    bad << "1\n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 99\n16\n";
    for (int k = 0; k < 16; ++k) bad << k << ", 0, 0\n";
  }
  const ProcessResult r = generator({"patch", "bad.patch", "4", "t.3d"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "generator: bad.patch:2: control-point index 99 out of range (the file has 16 points)\n");
  {
    std::ofstream(dir + "/empty.patch") << "";
  }
  const ProcessResult e = generator({"patch", "empty.patch", "4", "t.3d"}, dir);
  EXPECT_EQ(e.exit_code, 1);
  EXPECT_EQ(e.err, "generator: empty.patch: patch file is empty\n");
  const ProcessResult missing = generator({"patch", "nowhere.patch", "4", "t.3d"}, dir);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("nowhere.patch"), std::string::npos) << missing.err;
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"bad.patch", "empty.patch"}));
}

TEST(GeneratorCli, unwritable_output_path_is_named) {
  const std::string dir = cg::test::scratch_dir("cli_unwritable");
  const ProcessResult r = generator({"box", "1", "2", "no/such/dir/b.3d"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("generator: no/such/dir/b.3d: cannot write: ", 0), 0u) << r.err;
  EXPECT_TRUE(listing(dir).empty());
}

TEST(GeneratorCli, failed_run_leaves_no_output_and_no_temporary) {
  const std::string dir = cg::test::scratch_dir("cli_no_leftovers");
  // The output name is a folder: the data is written to a temporary beside it, then the rename
  // fails. The temporary must be gone and the folder untouched.
  fs::create_directory(dir + "/taken.3d");
  const ProcessResult r = generator({"sphere", "1", "30", "30", "taken.3d"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("taken.3d"), std::string::npos) << r.err;
  EXPECT_EQ(listing(dir), std::vector<std::string>{"taken.3d"});
  EXPECT_TRUE(fs::is_empty(dir + "/taken.3d"));
  // An existing file survives a run that fails before writing.
  { std::ofstream(dir + "/old.3d") << "keep me"; }
  expect_usage_error(generator({"sphere", "1", "2", "10", "old.3d"}, dir), "slices must be");
  std::ifstream in(dir + "/old.3d");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), {}), "keep me");
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"old.3d", "taken.3d"}));
}

TEST(GeneratorCli, extreme_accepted_sizes_write_finite_unit_normals) {
  const std::string dir = cg::test::scratch_dir("cli_extreme_sizes");
  // Once: plane 1e-45 and sizes 1e-38 .. 1e-19 and 1e20 .. 1e30 wrote "-nan" for every normal.
  for (const char* size : {"1.2e-38", "1e-30", "1e-19", "1e20", "1e30"}) {
    for (const std::vector<std::string>& c : std::vector<std::vector<std::string>>{
             {"plane", size, "2", "p.3d"}, {"box", size, "2", "b.3d"}, {"cone", "1", size, "6", "2", "c.3d"},
             {"cylinder", size, size, "6", "2", "y.3d"}, {"sphere", size, "6", "4", "s.3d"}}) {
      const ProcessResult r = generator(c, dir);
      ASSERT_EQ(r.exit_code, 0) << c[0] << " " << size << ": " << r.err;
      const cg::Mesh mesh = cg::read_model_file(dir + "/" + c.back());
      for (const cg::Vertex& v : mesh.vertices)
        ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-5f) << c[0] << " " << size;
    }
  }
}

TEST(GeneratorCli, successful_run_leaves_only_its_output) {
  const std::string dir = cg::test::scratch_dir("cli_only_output");
  expect_success(generator({"torus", "1", "0.25", "16", "8", "t.3d"}, dir), dir, "t.3d");
  EXPECT_EQ(listing(dir), std::vector<std::string>{"t.3d"});
}

// ---- convert --------------------------------------------------------------------------------

TEST(GeneratorConvert, reads_another_groups_layout_and_writes_ours_obj_and_gltf_saying_how_it_read) {
  const std::string dir = cg::test::scratch_dir("generator_convert");
  std::ofstream(dir + "/planet.3d") << "4 2\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 1 2\n1 3 2\n";
  for (const std::string out : {"ours.3d", "ours.3d.indexed", "planet.obj", "planet.glb"}) {
    const ProcessResult r = generator({"convert", "planet.3d", out}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "generator: read planet.3d as \"nV nT header, x y z lines, index triples\" (4 vertices, 2 triangles, "
                     "indices counted from 0)\n");
    if (out != "planet.glb") {
      const cg::Mesh mesh = cg::read_model_file(dir + "/" + out);
      EXPECT_EQ(mesh.triangle_count(), 2u) << out;
      EXPECT_EQ(mesh.corner(1, 1).position, glm::vec3(1, 1, 0)) << out;
    }
  }
  const ProcessResult indexed = generator({"--indexed", "convert", "planet.3d", "welded.3d"}, dir);
  EXPECT_EQ(indexed.out.substr(0, indexed.out.find('(')), "wrote welded.3d.indexed: 4 vertices, 2 triangles ");
}

TEST(GeneratorConvert, a_file_no_layout_fits_is_refused_and_nothing_is_written) {
  const std::string dir = cg::test::scratch_dir("generator_convert_refused");
  std::ofstream(dir + "/bad.3d") << "6\n0 0 0\n1 0 0\n0 1 0\n";
  const ProcessResult r = generator({"convert", "bad.3d", "out.obj"}, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("generator: bad.3d:4: not ours, not OBJ"), std::string::npos) << r.err;
  EXPECT_EQ(listing(dir), std::vector<std::string>{"bad.3d"});
  expect_usage_error(generator({"--layout", "bogus", "convert", "bad.3d", "out.obj"}, dir), "--layout: unknown model layout \"bogus\"");
  expect_usage_error(generator({"--layout", "nine", "sphere", "1", "8", "8", "s.3d"}, dir), "--layout is for convert");
  const ProcessResult named = generator({"--layout", "count-lines", "convert", "bad.3d", "out.obj"}, dir);
  EXPECT_NE(named.err.find("not in layout \"count-lines\""), std::string::npos) << named.err;
}

}  // namespace

// Progress goes to stderr only when it is a terminal: run under script(1), which gives the
// generator a pseudo-terminal, and without one.
TEST(GeneratorCli, long_runs_show_progress_on_a_terminal_only) {
  if (access("/usr/bin/script", X_OK) != 0) CG_SKIP_MISSING("script(1) is not installed");
  const std::string dir = cg::test::scratch_dir("cli_progress");
  const std::string command = std::string("'") + CG_GENERATOR_EXE + "' --indexed sphere 1 800 800 big.3d";
  const auto tty = cg::test::run_process({"/usr/bin/script", "-qec", command, "/dev/null"}, dir);
  ASSERT_EQ(tty.exit_code, 0) << tty.out << tty.err;
  EXPECT_NE(tty.out.find("generator: building"), std::string::npos) << tty.out;
  EXPECT_NE(tty.out.find("generator: writing big.3d.indexed"), std::string::npos) << tty.out;
  const auto plain = generator({"--indexed", "sphere", "1", "800", "800", "big.3d"}, dir);
  ASSERT_EQ(plain.exit_code, 0);
  EXPECT_EQ(plain.err, "") << "no progress when stderr is not a terminal";
}
