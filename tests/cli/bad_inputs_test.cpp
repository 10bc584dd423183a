// Runs every case of tests/bad_inputs/cases.tsv (format: tests/bad_inputs/README.md) against the
// real generator and engine, one test per case. Each case must end with its exit status and its
// message words, never with a signal or a hang; a refused run must leave its folder exactly as it
// found it (no output file, no temporary), a successful one must leave its output.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/limits.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;

// Seconds a case may run before it counts as a hang (generous: sanitizer builds are slow). Every
// case also runs under the memory cap of support/limits.hpp, so an input that makes a tool
// allocate gigabytes fails its case even where the machine has them.
constexpr int kHangSeconds = 120;

struct BadInputCase {
  std::string name;
  std::string tool;  // generator | engine | scene
  std::vector<std::string> args;
  int exit_code = 0;
  std::vector<std::string> fragments;  // each must occur in stderr
  int manifest_line = 0;
  std::string manifest_error;  // non-empty: the manifest line itself is wrong
};

// gtest prints a failing parameter with this (instead of its bytes).
void PrintTo(const BadInputCase& c, std::ostream* os) { *os << c.name; }

std::string bad_inputs_dir() { return cg::test::source_dir() + "/tests/bad_inputs"; }

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) out.push_back(item);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// Arguments are separated by spaces; '' stands for an empty argument.
std::vector<std::string> split_args(const std::string& s) {
  std::vector<std::string> out;
  for (const std::string& word : split(s, ' '))
    if (!word.empty()) out.push_back(word == "''" ? std::string() : word);
  return out;
}

BadInputCase parse_case(const std::string& line, int number) {
  BadInputCase c;
  c.manifest_line = number;
  const std::vector<std::string> columns = split(line, '\t');
  c.name = columns.empty() ? "" : trimmed(columns[0]);
  if (c.name.empty() || !std::all_of(c.name.begin(), c.name.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
      })) {
    c.manifest_error = "case name must be letters, digits and _";
    c.name = "manifest_line_" + std::to_string(number);
    return c;
  }
  if (columns.size() != 5) {
    c.manifest_error = "needs 5 TAB-separated columns, has " + std::to_string(columns.size());
    return c;
  }
  c.tool = trimmed(columns[1]);
  if (c.tool != "generator" && c.tool != "engine" && c.tool != "scene")
    c.manifest_error = "tool must be generator, engine or scene, got \"" + c.tool + "\"";
  c.args = split_args(columns[2]);
  const std::string code = trimmed(columns[3]);
  if (code != "0" && code != "1" && code != "2") c.manifest_error = "exit must be 0, 1 or 2";
  else c.exit_code = std::stoi(code);
  for (const std::string& f : split(columns[4], '|'))
    if (!trimmed(f).empty()) c.fragments.push_back(trimmed(f));
  return c;
}

std::vector<BadInputCase> load_cases() {
  std::vector<BadInputCase> cases;
  std::ifstream in(bad_inputs_dir() + "/cases.tsv");
  if (!in) {
    BadInputCase missing;
    missing.name = "manifest_missing";
    missing.manifest_error = "cannot open " + bad_inputs_dir() + "/cases.tsv";
    return {missing};
  }
  std::string line;
  std::set<std::string> seen;
  for (int number = 1; std::getline(in, line); ++number) {
    if (trimmed(line).empty() || line[0] == '#') continue;
    BadInputCase c = parse_case(line, number);
    if (!seen.insert(c.name).second) {
      c.manifest_error = "case name repeats an earlier line";
      c.name += "_line_" + std::to_string(number);
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

// Every file under `dir`, as paths relative to it, sorted.
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    names.push_back(fs::relative(e.path(), dir).string());
  std::sort(names.begin(), names.end());
  return names;
}

void copy_into(const fs::path& from, const fs::path& to) {
  if (fs::exists(from))
    fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + (w.empty() ? "''" : w);
  return out;
}

class BadInput : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(BadInput, ends_as_the_manifest_says) {
  const BadInputCase& c = GetParam();
  ASSERT_TRUE(c.manifest_error.empty()) << "cases.tsv:" << c.manifest_line << ": " << c.manifest_error;
  const bool engine = c.tool != "generator";
  const std::string exe = engine ? CG_ENGINE_EXE : CG_GENERATOR_EXE;
  if (exe.empty()) GTEST_SKIP() << "the engine is not built (CG_BUILD_ENGINE=OFF)";

  const fs::path dir = cg::test::scratch_dir("bad_inputs/" + c.name);
  copy_into(bad_inputs_dir() + "/shared", dir);
  copy_into(bad_inputs_dir() + "/cases/" + c.name, dir);
  const std::vector<std::string> before = listing(dir);

  std::vector<std::string> args = c.args;
  if (c.tool == "scene") args.insert(args.end(), {"--headless", "--output", "out.png", "--size", "32x32"});
  std::vector<std::string> command{exe};
  command.insert(command.end(), args.begin(), args.end());
  const cg::test::ProcessResult r =
      cg::test::run_process(cg::test::with_limits(command, kHangSeconds, cg::test::kHostileRunBytes), dir.string());

  const std::string what = "cases.tsv:" + std::to_string(c.manifest_line) + " (" + c.name + "): " +
                           fs::path(exe).filename().string() + " " + joined(args) + "\nstderr:\n" + r.err;
  ASSERT_NE(r.exit_code, 124) << "hung (killed after " << kHangSeconds << " s): " << what;
  ASSERT_LT(r.exit_code, 128) << "crashed with signal " << r.exit_code - 128 << ": " << what;
  EXPECT_EQ(r.exit_code, c.exit_code) << what;
  for (const std::string& f : c.fragments)
    EXPECT_NE(r.err.find(f), std::string::npos) << "stderr lacks \"" << f << "\": " << what;

  const std::vector<std::string> after = listing(dir);
  if (c.exit_code != 0) {
    const std::string prefix = fs::path(exe).filename().string() + ": ";
    EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << "stderr should start with \"" << prefix << "\": " << what;
    if (c.exit_code == 2) {
      EXPECT_NE(r.err.find("usage:"), std::string::npos) << what;
    }
    EXPECT_EQ(r.out, "") << what;
    EXPECT_EQ(after, before) << "a refused run left files behind (output or temporary): " << what;
  } else {
    if (c.fragments.empty()) {
      EXPECT_EQ(r.err, "") << "no warning expected: " << what;
    }
    EXPECT_GT(after.size(), before.size()) << "a successful run wrote nothing: " << what;
    for (const std::string& name : after)
      EXPECT_EQ(name.find(".tmp-"), std::string::npos) << "temporary left behind: " << name << ": " << what;
    if (engine) {
      EXPECT_TRUE(fs::is_regular_file(dir / "out.png")) << what;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInput, ::testing::ValuesIn(load_cases()),
                         [](const ::testing::TestParamInfo<BadInputCase>& info) { return info.param.name; });

// The corpus keeps the size the hardening issue asks for.
TEST(BadInputManifest, has_at_least_sixty_cases) { EXPECT_GE(load_cases().size(), 60u); }

}  // namespace
