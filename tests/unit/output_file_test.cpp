// cg::OutputFile: regular files appear whole or not at all; devices and FIFOs are written in
// place and never replaced; names that fit keep fitting with their temporary; the signal-path
// cleanup removes open temporaries.
#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cg/error.hpp"
#include "cg/output_file.hpp"
#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

class OutputFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cg::test::scratch_dir("output_file-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  std::string error_of(const std::string& target) const {
    try {
      cg::OutputFile out(target);
      out.put("x");
      out.commit();
    } catch (const cg::UserError& e) {
      return e.what();
    }
    return "";
  }
  std::string dir_;
};

// Whether this folder's file system has unnamed files (O_TMPFILE), which OutputFile uses.
bool has_unnamed_files(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY, 0600);
  if (fd < 0) return false;
  ::close(fd);
  return ::access("/proc/self/fd", X_OK) == 0;
}

TEST_F(OutputFiles, a_new_file_appears_only_on_commit_and_nothing_is_in_the_folder_before) {
  if (!has_unnamed_files(dir_)) GTEST_SKIP() << "no O_TMPFILE here: the temporary is named from the start";
  {
    cg::OutputFile out(path("a.3d"));
    out.put("hello");
    EXPECT_FALSE(fs::exists(path("a.3d")));
    EXPECT_EQ(listing(), std::vector<std::string>{}) << "the temporary should be unnamed until commit()";
    out.commit();
  }
  EXPECT_EQ(listing(), std::vector<std::string>{"a.3d"});
  EXPECT_EQ(slurp(path("a.3d")), "hello");
}

TEST_F(OutputFiles, the_temporary_is_named_only_at_commit_and_replaces_the_old_file_whole) {
  std::ofstream(path("b.3d")) << "old";
  {
    cg::OutputFile out(path("b.3d"));
    for (int i = 0; i < 300000; ++i) out.put("0123456789");  // past the 1 MiB buffer: written out
    EXPECT_EQ(slurp(path("b.3d")), "old");
    out.commit();
  }
  EXPECT_EQ(listing(), std::vector<std::string>{"b.3d"});
  EXPECT_EQ(slurp(path("b.3d")).size(), 3000000u);
}

TEST_F(OutputFiles, an_abandoned_output_leaves_the_old_file_and_no_temporary) {
  std::ofstream(path("old.3d")) << "keep me";
  {
    cg::OutputFile out(path("old.3d"));
    out.put("half of a new file");
  }
  EXPECT_EQ(listing(), std::vector<std::string>{"old.3d"});
  EXPECT_EQ(slurp(path("old.3d")), "keep me");
}

TEST_F(OutputFiles, a_replaced_file_keeps_its_permissions) {
  std::ofstream(path("m.3d")) << "old";
  ASSERT_EQ(::chmod(path("m.3d").c_str(), 0640), 0);
  cg::OutputFile out(path("m.3d"));
  out.put("new");
  out.commit();
  struct stat info {};
  ASSERT_EQ(::stat(path("m.3d").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 07777, 0640u);
  EXPECT_EQ(slurp(path("m.3d")), "new");
}

TEST_F(OutputFiles, a_link_to_a_file_stays_a_link_and_the_file_it_names_is_replaced) {
  fs::create_directory(path("models"));
  std::ofstream(path("models/real.3d")) << "old";
  fs::create_symlink("models/real.3d", path("link.3d"));
  fs::create_symlink("models/new.3d", path("dangling.3d"));
  for (const char* name : {"link.3d", "dangling.3d"}) {
    cg::OutputFile out(path(name));
    out.put(name);
    out.commit();
  }
  EXPECT_TRUE(fs::is_symlink(path("link.3d")));
  EXPECT_EQ(slurp(path("models/real.3d")), "link.3d");
  EXPECT_TRUE(fs::is_symlink(path("dangling.3d")));
  EXPECT_EQ(slurp(path("models/new.3d")), "dangling.3d");
  EXPECT_EQ(listing(), (std::vector<std::string>{"dangling.3d", "link.3d", "models"}));
}

TEST_F(OutputFiles, the_longest_name_a_folder_allows_works_and_its_temporary_fits) {
  const long max = ::pathconf(dir_.c_str(), _PC_NAME_MAX);
  ASSERT_GT(max, 20);
  const std::string name = std::string(static_cast<std::size_t>(max) - 3, 'n') + ".3d";
  {
    cg::OutputFile out(path(name));
    for (const auto& n : listing()) EXPECT_LE(static_cast<long>(n.size()), max) << n;
    out.put("x");
    out.commit();
  }
  EXPECT_EQ(listing(), std::vector<std::string>{name});
  EXPECT_THAT(error_of(path(name + "x")), HasSubstr("cannot write: the name is " + std::to_string(max + 1) +
                                                    " bytes long; this folder allows " + std::to_string(max)));
}

TEST_F(OutputFiles, folders_sockets_and_missing_folders_are_refused_before_any_work) {
  fs::create_directory(path("dir"));
  EXPECT_THAT(error_of(path("dir")), HasSubstr("dir: is a folder; give a file name to write"));
  EXPECT_THAT(error_of(path("dir") + "/"), HasSubstr("is a folder"));
  EXPECT_THAT(error_of(dir_ + "/."), HasSubstr("is a folder"));
  EXPECT_THAT(error_of(path("no/such/x.3d")), HasSubstr("x.3d: cannot write: No such file or directory"));
  const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  const std::string socket_path = path("sock");
  if (socket_path.size() < sizeof address.sun_path) {
    std::strcpy(address.sun_path, socket_path.c_str());
    ASSERT_EQ(::bind(s, reinterpret_cast<sockaddr*>(&address), sizeof address), 0) << std::strerror(errno);
    EXPECT_THAT(error_of(socket_path), HasSubstr("sock: is a socket"));
    EXPECT_THROW(cg::check_output_path(socket_path), cg::UserError);
  }
  ::close(s);
  EXPECT_THROW(cg::check_output_path(path("dir")), cg::UserError);
  EXPECT_THROW(cg::check_output_path(path("no/such/x.3d")), cg::UserError);
  EXPECT_NO_THROW(cg::check_output_path(path("fine.3d")));
  EXPECT_FALSE(fs::exists(path("fine.3d"))) << "checking writes nothing";
}

TEST_F(OutputFiles, a_fifo_without_a_reader_is_refused_and_one_with_a_reader_is_written_in_place) {
  ASSERT_EQ(::mkfifo(path("pipe").c_str(), 0600), 0);
  EXPECT_THAT(error_of(path("pipe")), HasSubstr("pipe: is a named pipe (FIFO) that nothing reads"));
  const int reader = ::open(path("pipe").c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  {
    cg::OutputFile out(path("pipe"));
    EXPECT_TRUE(out.in_place());
    out.put("through the pipe");
    out.commit();
  }
  char buf[64] = {};
  EXPECT_EQ(::read(reader, buf, sizeof buf), 16);
  EXPECT_STREQ(buf, "through the pipe");
  ::close(reader);
  struct stat info {};
  ASSERT_EQ(::lstat(path("pipe").c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));
  EXPECT_EQ(listing(), std::vector<std::string>{"pipe"});
}

TEST_F(OutputFiles, character_devices_are_written_in_place_and_their_errors_reported) {
  if (::geteuid() != 0) GTEST_SKIP() << "making device nodes (mknod) needs root";
  ASSERT_EQ(::mknod(path("null").c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
  ASSERT_EQ(::mknod(path("full").c_str(), S_IFCHR | 0666, makedev(1, 7)), 0);
  {
    cg::OutputFile out(path("null"));
    EXPECT_TRUE(out.in_place());
    out.put(std::string(3u << 20, 'x'));
    out.commit();
  }
  EXPECT_THAT(error_of(path("full")), HasSubstr("full: write failed: No space left on device"));
  for (const char* name : {"null", "full"}) {
    struct stat info {};
    ASSERT_EQ(::lstat(path(name).c_str(), &info), 0);
    EXPECT_TRUE(S_ISCHR(info.st_mode)) << name;
  }
  EXPECT_EQ(listing(), (std::vector<std::string>{"full", "null"}));
}

TEST_F(OutputFiles, the_signal_cleanup_removes_open_temporaries_and_their_commit_fails) {
  std::ofstream(path("b.3d")) << "keep me";
  {
    cg::OutputFile a(path("a.3d")), b(path("b.3d"));
    a.put("a");
    b.put("b");
    // Unnamed temporaries are not in the folder at all; named ones are.
    EXPECT_EQ(listing().size(), has_unnamed_files(dir_) ? 1u : 3u);
    cg::remove_output_temporaries();
    EXPECT_EQ(listing(), std::vector<std::string>{"b.3d"});
    EXPECT_THROW(a.commit(), cg::UserError);
  }
  EXPECT_EQ(listing(), std::vector<std::string>{"b.3d"});
  EXPECT_EQ(slurp(path("b.3d")), "keep me");
}

}  // namespace
