// Bounded reading of user files (cg/input_file.hpp) and the model reader on top of it: only
// regular files, never past a reader's limit, never blocking on a FIFO, memory that follows the
// data rather than a header's promise, and the same mesh whatever the block size.
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cg/error.hpp"
#include "cg/input_file.hpp"
#include "cg/model_io.hpp"
#include "cg/patch.hpp"
#include "primitives/primitives.hpp"
#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class InputFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cg::test::scratch_dir("input_file-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name), std::ios::binary) << text; }
  template <typename F>
  std::string error_of(F f) const {
    try {
      f();
    } catch (const cg::UserError& e) {
      return e.what();
    }
    return "";
  }
  std::string dir_;
};

TEST_F(InputFiles, a_regular_file_reads_whole) {
  write("a.txt", "hello\nworld\n");
  EXPECT_EQ(cg::read_file(path("a.txt")), "hello\nworld\n");
  EXPECT_EQ(cg::read_file(path("a.txt"), 12), "hello\nworld\n") << "exactly the limit is fine";
}

TEST_F(InputFiles, a_file_past_its_limit_is_refused_from_its_size) {
  write("a.txt", std::string(100, 'x'));
  EXPECT_EQ(error_of([&] { cg::read_file(path("a.txt"), 99, "scene file"); }),
            path("a.txt") + ": the scene file is 100 bytes; the limit is 99 bytes");
  fs::resize_file(path("a.txt"), std::uintmax_t{8} << 30);  // sparse: no disk, no time
  EXPECT_THAT(error_of([&] { cg::read_file(path("a.txt")); }), HasSubstr("the file is 8.0 GiB; the limit is 64.0 MiB"));
}

TEST_F(InputFiles, what_is_not_a_regular_file_is_named_and_never_waited_on) {
  fs::create_directory(path("dir"));
  ASSERT_EQ(::mkfifo(path("pipe").c_str(), 0600), 0);
  EXPECT_EQ(error_of([&] { cg::read_file(path("dir")); }), path("dir") + ": is a folder, not a file");
  // A FIFO nobody writes to: opening it for reading would wait forever.
  EXPECT_EQ(error_of([&] { cg::read_file(path("pipe")); }), path("pipe") + ": is a named pipe (FIFO), not a regular file");
  EXPECT_THAT(error_of([&] { cg::read_file(path("missing")); }), HasSubstr("cannot open: No such file or directory"));
  if (::geteuid() == 0) {
    ASSERT_EQ(::mknod(path("zero").c_str(), S_IFCHR | 0666, makedev(1, 5)), 0);
    EXPECT_EQ(error_of([&] { cg::read_file(path("zero")); }), path("zero") + ": is a character device, not a regular file");
    EXPECT_THAT(error_of([&] { cg::read_model_file(path("zero")); }), HasSubstr("is a character device"));
    EXPECT_THAT(error_of([&] { cg::read_patch_file(path("zero")); }), HasSubstr("is a character device"));
  }
  EXPECT_THAT(error_of([&] { cg::read_model_file(path("pipe")); }), HasSubstr("is a named pipe (FIFO)"));
  EXPECT_THAT(error_of([&] { cg::read_patch_file(path("dir")); }), HasSubstr("is a folder"));
}

TEST_F(InputFiles, reading_the_same_file_again_and_again_keeps_nothing) {
  write("a.txt", "x");
  for (int i = 0; i < 2000; ++i) ASSERT_EQ(cg::read_file(path("a.txt")), "x");  // no descriptor leaks
}

TEST_F(InputFiles, any_block_size_reads_the_same_mesh) {
  const cg::Mesh sphere = cg::primitives::sphere(1, 12, 9);
  cg::write_model_file(path("s.3d.indexed"), sphere, cg::ModelFormat::kIndexed);
  cg::write_model_file(path("s.3d"), sphere, cg::ModelFormat::kTriangles);
  cg::write_model_file(path("s.obj"), sphere, cg::ModelFormat::kObj);
  for (const char* name : {"s.3d.indexed", "s.3d", "s.obj"}) {
    const cg::Mesh whole = cg::read_model_file(path(name));
    for (std::size_t block : {1u, 2u, 7u, 64u, 4093u}) {
      const cg::Mesh m = cg::read_model_file(path(name), block);
      EXPECT_EQ(m.vertices, whole.vertices) << name << " in blocks of " << block;
      EXPECT_EQ(m.indices, whole.indices) << name << " in blocks of " << block;
    }
  }
}

TEST_F(InputFiles, lf_crlf_and_lone_cr_line_endings_read_the_same_mesh_in_any_block_size) {
  const cg::Mesh sphere = cg::primitives::sphere(1, 6, 5);
  for (const char* name : {"s.3d.indexed", "s.obj"}) {
    cg::write_model_file(path(name), sphere, std::string(name) == "s.obj" ? cg::ModelFormat::kObj : cg::ModelFormat::kIndexed);
    const std::string lf = cg::read_file(path(name));
    std::string crlf, cr = lf;
    for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    std::replace(cr.begin(), cr.end(), '\n', '\r');
    const cg::Mesh whole = cg::read_model_file(path(name));
    for (const std::string& text : {crlf, cr}) {
      write(name, text);
      // Blocks of 1 and 2 bytes split every "\r\n" across a block boundary somewhere.
      for (std::size_t block : {1u, 2u, 7u, 4093u}) {
        const cg::Mesh m = cg::read_model_file(path(name), block);
        EXPECT_EQ(m.vertices, whole.vertices) << name << " in blocks of " << block;
        EXPECT_EQ(m.indices, whole.indices) << name << " in blocks of " << block;
      }
    }
  }
}

TEST_F(InputFiles, a_header_promising_more_than_its_lines_can_hold_is_refused_before_reading_them) {
  // 30 vertices of 8 numbers take at least 16 bytes each: 480 bytes; the file has fewer.
  write("m.3d", "#cg3d version=1 layout=triangles vertices=30 triangles=10 attributes=position,normal,texcoord\n" +
                    std::string(100, '\n'));
  EXPECT_THAT(error_of([&] { cg::read_model_file(path("m.3d")); }),
              HasSubstr("m.3d:1: header promises more data than the file holds"));
  // Indexed: vertices and index lines count together.
  write("i.3d", "#cg3d version=1 layout=indexed vertices=10 triangles=10\n" + std::string(40, ' ') + "\n");
  EXPECT_THAT(error_of([&] { cg::read_model_file(path("i.3d")); }), HasSubstr("i.3d:1: header promises more data"));
}

TEST_F(InputFiles, a_line_longer_than_16_mebibytes_is_not_a_model_and_is_not_held) {
  write("m.3d", "#cg3d version=1 layout=triangles vertices=3 triangles=1\n" + std::string(17u << 20, '1'));
  EXPECT_EQ(error_of([&] { cg::read_model_file(path("m.3d"), 1u << 20); }),
            path("m.3d") + ":2: a line longer than 16.0 MiB: not a model file");
}

TEST_F(InputFiles, zeros_after_a_header_are_refused_at_the_first_block) {
  write("m.3d", "#cg3d version=1 layout=triangles vertices=300000000 triangles=100000000\n");
  fs::resize_file(path("m.3d"), std::uintmax_t{2} << 30);
  EXPECT_THAT(error_of([&] { cg::read_model_file(path("m.3d")); }), HasSubstr("contains NUL bytes"));
}

}  // namespace
