// Outputs of several files, all or nothing (cg::OutputFile::complete, cg::gltf::write_gltf):
// a .gltf set whose last part fails replaces none of the old set; writes into a pipe whose
// reader quit fail with EPIPE instead of ending the process (cg/pipe_write.hpp); and the record
// of files read (cg/input_file.hpp) recognises an input through any name.
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cg/error.hpp"
#include "cg/gltf.hpp"
#include "cg/input_file.hpp"
#include "cg/output_file.hpp"
#include "cg/pipe_write.hpp"
#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string slurp(const std::string& path) { return cg::read_file(path); }
void spill(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string scratch() {
  return cg::test::scratch_dir("output_sets-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
}

// While alive, files this process writes cannot grow past `bytes` (writes past it fail with
// EFBIG; SIGXFSZ ignored): a full disk for one file, without a disk.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &old_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit capped = old_;
    capped.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &capped);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit old_{};
  void (*old_handler_)(int) = nullptr;
};

TEST(OutputSets, complete_writes_everything_but_replaces_nothing_until_commit) {
  const std::string dir = scratch();
  spill(dir + "/a.txt", "old");
  cg::OutputFile out(dir + "/a.txt");
  out.put("new");
  out.complete();
  EXPECT_EQ(slurp(dir + "/a.txt"), "old");
  out.commit();
  EXPECT_EQ(slurp(dir + "/a.txt"), "new");
}

TEST(OutputSets, a_gltf_set_whose_image_fails_leaves_the_whole_old_set) {
  const std::string dir = scratch();
  spill(dir + "/m.gltf", "old gltf");
  spill(dir + "/m.bin", "old bin");
  spill(dir + "/m_0.png", "old png");
  cg::gltf::Document doc("output_sets_test");
  doc.bin.assign(64, 7);  // fits under the limit
  doc.images.push_back({std::vector<std::uint8_t>(256 * 1024, 1), "image/png"});  // does not
  doc.json["images"] = cg::gltf::Json::array({cg::gltf::Json::object()});
  {
    const FileSizeLimit limit(64 * 1024);
    try {
      cg::gltf::write_gltf(doc, dir + "/m.gltf");
      ADD_FAILURE() << "the image's write did not fail";
    } catch (const cg::UserError& e) {
      EXPECT_THAT(e.what(), HasSubstr("m_0.png: write failed: File too large"));
    }
  }
  EXPECT_EQ(slurp(dir + "/m.bin"), "old bin") << "the .bin was replaced while the set failed";
  EXPECT_EQ(slurp(dir + "/m.gltf"), "old gltf");
  EXPECT_EQ(slurp(dir + "/m_0.png"), "old png");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 3u) << "a temporary was left";
}

TEST(OutputSets, a_pipe_whose_reader_quit_gives_epipe_and_the_process_lives_on) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ::close(fds[0]);
  errno = 0;
  EXPECT_EQ(cg::write_without_sigpipe(fds[1], "x", 1), -1);
  EXPECT_EQ(errno, EPIPE);
  sigset_t pending;
  sigemptyset(&pending);
  sigpending(&pending);
  EXPECT_FALSE(sigismember(&pending, SIGPIPE)) << "the SIGPIPE the write raised was left pending";
  ::close(fds[1]);
  // The process's own handling of SIGPIPE is untouched.
  struct sigaction now {};
  sigaction(SIGPIPE, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
}

TEST(OutputSets, files_read_are_recognised_through_links_once_recording) {
  const std::string dir = scratch();
  spill(dir + "/lib.mtl", "newmtl a\n");
  cg::read_file(dir + "/lib.mtl", 1024, "material library");
  EXPECT_EQ(cg::input_read_as(dir + "/lib.mtl"), "") << "nothing is recorded before record_inputs_read()";
  cg::record_inputs_read();
  cg::read_file(dir + "/lib.mtl", 1024, "material library");
  fs::create_symlink(dir + "/lib.mtl", dir + "/soft.png");
  fs::create_hard_link(dir + "/lib.mtl", dir + "/hard.png");
  for (const char* name : {"/lib.mtl", "/soft.png", "/hard.png", "/./lib.mtl"})
    EXPECT_THAT(cg::input_read_as(dir + name), HasSubstr("the material library ")) << name;
  EXPECT_EQ(cg::input_read_as(dir + "/other.png"), "");
}

}  // namespace
