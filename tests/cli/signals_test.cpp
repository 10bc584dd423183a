// SIGTERM, SIGINT and SIGHUP in the middle of writing: the generator and the engine remove their
// temporary files and end as the signal ends them; a file that was there before stays as it was,
// and frames finished before the signal stay whole. SIGKILL too, which cannot be caught: a
// temporary is unnamed until it is complete, so there is nothing to remove (where the file
// system has unnamed files; ext4, XFS, Btrfs and tmpfs do).
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cg/image.hpp"
#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

bool has_temporary(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Bytes `pid` has written so far (its /proc io "wchar"), or -1.
long long written_bytes(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/io");
  std::string key;
  long long value = -1;
  while (in >> key >> value)
    if (key == "wchar:") return value;
  return -1;
}

// Starts `argv` in `dir` with default signal dispositions and its output in `log`.
pid_t start(const std::vector<std::string>& argv, const std::string& dir, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (int sig : {SIGTERM, SIGINT, SIGHUP}) ::signal(sig, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    if (!std::freopen(log.c_str(), "w", stdout) || !std::freopen(log.c_str(), "a", stderr)) ::_exit(126);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  return pid;
}

// True when `pid` holds open a temporary in `dir`: a named one (".NAME.tmp-XXXXXX"), or an
// unnamed one (O_TMPFILE), which /proc shows as "DIR/#INODE (deleted)".
bool writes_temporary(pid_t pid, const std::string& dir, bool unnamed_only) {
  const std::string prefix = fs::canonical(dir).string() + "/";
  std::error_code error;
  for (const auto& e : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", error)) {
    const std::string target = fs::read_symlink(e.path(), error).string();
    if (error || !target.starts_with(prefix)) continue;
    const std::string name = target.substr(prefix.size());
    const bool unnamed = name.starts_with("#") && name.ends_with(" (deleted)");
    if (unnamed || (!unnamed_only && name.find(".tmp-") != std::string::npos)) return true;
  }
  return false;
}

// Waits (up to 120 s) until `pid` is writing a temporary in `dir` and has written at least
// `bytes` of output in all; false if the process ended first or that never came.
// With `unnamed_only`, only an unnamed (O_TMPFILE) temporary counts: a SIGKILL then lands outside
// the one moment a named temporary exists (OutputFile::commit()), which nothing can clean up.
bool wait_for_temporary(pid_t pid, const std::string& dir, long long bytes = 0, bool unnamed_only = false) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < until) {
    if (writes_temporary(pid, dir, unnamed_only) && written_bytes(pid) >= bytes) return true;
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

// The signal that ended `pid`, or -1 when it exited (or was not done in 120 s).
int wait_for_signal(pid_t pid) {
  for (int i = 0; i < 120000; ++i) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return WIFSIGNALED(status) ? WTERMSIG(status) : -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  return -1;
}

// Whether `dir`'s file system has unnamed files (O_TMPFILE): only then can SIGKILL leave nothing.
bool has_unnamed_files(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY, 0600);
  if (fd < 0) return false;
  ::close(fd);
  return true;
}

class Signals : public ::testing::TestWithParam<int> {};

TEST_P(Signals, generator_removes_its_temporary_and_keeps_the_old_output) {
  const int sig = GetParam();
  const std::string dir = cg::test::scratch_dir("signals_generator_" + std::to_string(sig));
  const std::string log = dir + ".log";
  if (sig == SIGKILL && !has_unnamed_files(dir)) GTEST_SKIP() << "this file system has no unnamed files (O_TMPFILE)";
  { std::ofstream(dir + "/big.3d.indexed") << "keep me\n"; }
  // About 480 MB of text: the temporary is there for seconds.
  const pid_t pid = start({CG_GENERATOR_EXE, "--indexed", "sphere", "1", "2000", "2000", "big.3d"}, dir, log);
  // 8 MiB written: the temporary holds data when the signal comes.
  ASSERT_TRUE(wait_for_temporary(pid, dir, 8ll << 20, sig == SIGKILL)) << "no temporary appeared while the generator ran: " << slurp(log);
  ASSERT_EQ(::kill(pid, sig), 0);
  EXPECT_EQ(wait_for_signal(pid), sig) << slurp(log);
  EXPECT_EQ(listing(dir), std::vector<std::string>{"big.3d.indexed"}) << "a temporary was left";
  EXPECT_EQ(slurp(dir + "/big.3d.indexed"), "keep me\n");
}

TEST_P(Signals, engine_removes_the_frame_it_was_writing_and_keeps_the_finished_ones) {
  if (std::string(CG_ENGINE_EXE).empty()) GTEST_SKIP() << "the engine is not built";
  const int sig = GetParam();
  const std::string dir = cg::test::scratch_dir("signals_engine_" + std::to_string(sig));
  const std::string log = dir + ".log";
  if (sig == SIGKILL && !has_unnamed_files(dir)) GTEST_SKIP() << "this file system has no unnamed files (O_TMPFILE)";
  fs::copy_file(cg::test::source_dir() + "/tests/bad_inputs/shared/tri.3d", dir + "/tri.3d");
  {
    std::ofstream(dir + "/scene.xml") << "<world><group><models><model file=\"tri.3d\"/></models></group></world>\n";
    std::ofstream(dir + "/f_0002.png") << "keep me\n";
  }
  // Large frames: PNG encoding takes long enough for the temporary to be seen.
  const pid_t pid = start({CG_ENGINE_EXE, "scene.xml", "--headless", "--output", "f.png", "--frames", "50", "--size",
                           "4096x4096"},
                          dir, log);
  ASSERT_TRUE(wait_for_temporary(pid, dir, 0, sig == SIGKILL)) << "no temporary appeared while the engine ran: " << slurp(log);
  ASSERT_EQ(::kill(pid, sig), 0);
  EXPECT_EQ(wait_for_signal(pid), sig) << slurp(log);
  EXPECT_FALSE(has_temporary(dir)) << ::testing::PrintToString(listing(dir));
  for (const std::string& name : listing(dir)) {
    if (!name.starts_with("f_") || name == "f_0002.png") continue;
    EXPECT_NO_THROW(cg::read_image(dir + "/" + name)) << name << " is not a whole PNG";
  }
  if (slurp(dir + "/f_0002.png") != "keep me\n") {
    EXPECT_NO_THROW(cg::read_image(dir + "/f_0002.png")) << "f_0002.png was replaced by a partial file";
  }
}

INSTANTIATE_TEST_SUITE_P(Each, Signals, ::testing::Values(SIGTERM, SIGINT, SIGHUP, SIGKILL), [](const auto& info) {
  switch (info.param) {
    case SIGTERM: return std::string("SIGTERM");
    case SIGINT: return std::string("SIGINT");
    case SIGHUP: return std::string("SIGHUP");
    default: return std::string("SIGKILL");
  }
});

}  // namespace
