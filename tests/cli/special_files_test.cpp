// Special files as a careless or hostile user names them, given to the real generator and engine:
// character devices (copies of /dev/null, /dev/full, /dev/zero and /dev/urandom made with mknod
// in a scratch folder; the real ones are never touched), named pipes, links to them, folders and
// sparse files of gigabytes. Outputs are written into devices and pipes in place, never replace
// them; inputs that are not regular files are refused at once, with what they are. Every run has
// a time limit that kills a hang and an address-space cap (support/limits.hpp).
#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cg/model_io.hpp"
#include "support/limits.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;
using cg::test::ProcessResult;

constexpr int kSeconds = 60;

bool is_root() { return ::geteuid() == 0; }

#define SKIP_UNLESS_ROOT() \
  if (!is_root()) GTEST_SKIP() << "making device nodes (mknod) needs root; run the suite as root to cover this"

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

void spill(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

class SpecialFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cg::test::scratch_dir("special_files-" +
                                 std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    for (const char* f : {"tri.3d", "tiny.png", "flat.patch"})
      fs::copy_file(cg::test::source_dir() + "/tests/bad_inputs/shared/" + f, dir_ + "/" + f);
    spill(dir_ + "/scene.xml", scene_with("<model file=\"tri.3d\"/>"));
  }

  static std::string scene_with(const std::string& model) {
    return "<world>\n  <group>\n    <models>\n      " + model + "\n    </models>\n  </group>\n</world>\n";
  }

  ProcessResult run(const std::string& exe, const std::vector<std::string>& args) {
    std::vector<std::string> argv{exe};
    argv.insert(argv.end(), args.begin(), args.end());
    const ProcessResult r = cg::test::run_process(cg::test::with_limits(argv, kSeconds, cg::test::kHostileRunBytes), dir_);
    EXPECT_NE(r.exit_code, 124) << "killed after " << kSeconds << " s (a hang): " << r.err;
    EXPECT_LT(r.exit_code, 128) << "ended by a signal: " << r.err;
    return r;
  }
  ProcessResult generator(const std::vector<std::string>& args) { return run(CG_GENERATOR_EXE, args); }
  ProcessResult engine(std::vector<std::string> args) {
    if (std::string(CG_ENGINE_EXE).empty()) return {0, "", ""};
    return run(CG_ENGINE_EXE, args);
  }

  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  void make_device(const std::string& name, unsigned major, unsigned minor) {
    ASSERT_EQ(::mknod(path(name).c_str(), S_IFCHR | 0666, makedev(major, minor)), 0) << std::strerror(errno);
  }
  void make_fifo(const std::string& name) { ASSERT_EQ(::mkfifo(path(name).c_str(), 0666), 0) << std::strerror(errno); }
  bool is_device(const std::string& name) const {
    struct stat info {};
    return ::lstat(path(name).c_str(), &info) == 0 && S_ISCHR(info.st_mode);
  }
  bool is_fifo(const std::string& name) const {
    struct stat info {};
    return ::lstat(path(name).c_str(), &info) == 0 && S_ISFIFO(info.st_mode);
  }
  bool is_link(const std::string& name) const {
    struct stat info {};
    return ::lstat(path(name).c_str(), &info) == 0 && S_ISLNK(info.st_mode);
  }
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  std::string dir_;
};

// ---- outputs ----------------------------------------------------------------------------------

TEST_F(SpecialFiles, generator_writes_into_a_null_device_in_place) {
  SKIP_UNLESS_ROOT();
  make_device("null", 1, 3);
  const auto before = listing();
  const ProcessResult r = generator({"sphere", "1", "50", "50", "null"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_device("null")) << "the device was replaced by a regular file";
  EXPECT_EQ(listing(), before) << "a temporary was left";
}

TEST_F(SpecialFiles, generator_reports_a_full_device_and_leaves_it_a_device) {
  SKIP_UNLESS_ROOT();
  make_device("full", 1, 7);
  const auto before = listing();
  const ProcessResult r = generator({"sphere", "1", "50", "50", "full"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "generator: full: write failed: No space left on device\n");
  EXPECT_TRUE(is_device("full"));
  EXPECT_EQ(listing(), before);
}

TEST_F(SpecialFiles, a_link_to_a_device_is_written_through_and_stays_a_link) {
  SKIP_UNLESS_ROOT();
  make_device("full", 1, 7);
  fs::create_symlink("full", path("link"));
  const ProcessResult r = generator({"box", "1", "20", "link"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("link: write failed: No space left on device"), std::string::npos) << r.err;
  EXPECT_TRUE(is_link("link"));
  EXPECT_TRUE(is_device("full"));
}

TEST_F(SpecialFiles, engine_writes_a_frame_into_a_device_whatever_its_name) {
  SKIP_UNLESS_ROOT();
  make_device("null", 1, 3);
  make_device("full", 1, 7);
  const ProcessResult ok = engine({"scene.xml", "--headless", "--output", "null", "--size", "32x32"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  const ProcessResult full = engine({"scene.xml", "--headless", "--output", "full", "--size", "32x32"});
  EXPECT_EQ(full.exit_code, 1);
  EXPECT_NE(full.err.find("full: write failed: No space left on device"), std::string::npos) << full.err;
  EXPECT_TRUE(is_device("null"));
  EXPECT_TRUE(is_device("full"));
}

TEST_F(SpecialFiles, a_fifo_nothing_reads_is_refused_at_once_not_waited_on) {
  make_fifo("pipe");
  const ProcessResult g = generator({"sphere", "1", "8", "8", "pipe"});
  EXPECT_EQ(g.exit_code, 1);
  EXPECT_EQ(g.err, "generator: pipe: is a named pipe (FIFO) that nothing reads; start its reader first\n");
  const ProcessResult e = engine({"scene.xml", "--headless", "--output", "pipe", "--size", "16x16"});
  EXPECT_EQ(e.exit_code, 1);
  EXPECT_NE(e.err.find("pipe: is a named pipe (FIFO) that nothing reads"), std::string::npos) << e.err;
  EXPECT_TRUE(is_fifo("pipe"));
}

TEST_F(SpecialFiles, a_fifo_with_a_reader_receives_the_whole_model) {
  make_fifo("pipe");
  // The reader opens without blocking (so it is there before the generator opens its end) and
  // reads until the generator closes it.
  const int fd = ::open(path("pipe").c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(fd, 0) << std::strerror(errno);
  std::string received;
  std::thread reader([&] {
    char buf[65536];
    for (;;) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, kSeconds * 1000) <= 0) break;
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n > 0) received.append(buf, static_cast<std::size_t>(n));
      else if (n == 0 || errno != EAGAIN) break;
    }
  });
  const ProcessResult r = generator({"sphere", "1", "40", "30", "pipe"});
  reader.join();
  ::close(fd);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(generator({"sphere", "1", "40", "30", "regular.3d"}).exit_code, 0);
  EXPECT_EQ(received, slurp(path("regular.3d"))) << "the pipe got other bytes than a regular file";
  EXPECT_EQ(cg::parse_model(received, "pipe").triangle_count(), 2u * 40 * 29);
  EXPECT_TRUE(is_fifo("pipe"));
}

TEST_F(SpecialFiles, a_block_device_is_refused_as_an_output) {
  SKIP_UNLESS_ROOT();
  // Device numbers of the first loop device; the node is only looked at, never opened.
  ASSERT_EQ(::mknod(path("disk").c_str(), S_IFBLK | 0600, makedev(7, 0)), 0) << std::strerror(errno);
  const ProcessResult r = generator({"plane", "1", "1", "disk"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "generator: disk: is a block device; the toolchain does not write over disks\n");
}

// ---- inputs -----------------------------------------------------------------------------------

struct SpecialInput {
  const char* name;
  const char* kind;  // as the message words it
  bool needs_root;
};

void PrintTo(const SpecialInput& in, std::ostream* os) { *os << in.name; }

const SpecialInput kInputs[] = {
    {"pipe", "a named pipe (FIFO)", false},
    {"zero", "a character device", true},
    {"urandom", "a character device", true},
    {"folder", "a folder", false},
};

class SpecialInputs : public SpecialFiles, public ::testing::WithParamInterface<SpecialInput> {
 protected:
  void make_input() {
    const SpecialInput& in = GetParam();
    if (std::string(in.name) == "pipe") make_fifo(in.name);
    else if (std::string(in.name) == "zero") make_device(in.name, 1, 5);
    else if (std::string(in.name) == "urandom") make_device(in.name, 1, 9);
    else fs::create_directory(path(in.name));
  }
  std::string as_file() const {
    return std::string(GetParam().name) + ": is " + GetParam().kind +
           (std::string(GetParam().name) == "folder" ? ", not a file" : ", not a regular file");
  }
};

TEST_P(SpecialInputs, are_refused_at_once_as_scene_patch_model_and_texture) {
  if (GetParam().needs_root) SKIP_UNLESS_ROOT();
  make_input();
  const std::string name = GetParam().name;
  const ProcessResult scene = engine({name, "--headless", "--output", "out.png"});
  EXPECT_EQ(scene.exit_code, 1);
  EXPECT_EQ(scene.err, "engine: " + as_file() + "\n");

  const ProcessResult patch = generator({"patch", name, "3", "out.3d"});
  EXPECT_EQ(patch.exit_code, 1);
  EXPECT_EQ(patch.err, "generator: " + as_file() + "\n");

  spill(path("model.xml"), scene_with("<model file=\"" + name + "\"/>"));
  const ProcessResult model = engine({"model.xml", "--headless", "--output", "out.png", "--size", "16x16"});
  EXPECT_EQ(model.exit_code, 1);
  EXPECT_EQ(model.err, "engine: model.xml:4: model file \"" + name + "\": ./" + name + " is " + GetParam().kind +
                           ", not a file\n");

  spill(path("texture.xml"), scene_with("<model file=\"tri.3d\" texture=\"" + name + "\"/>"));
  const ProcessResult texture = engine({"texture.xml", "--headless", "--output", "out.png", "--size", "16x16"});
  EXPECT_EQ(texture.exit_code, 1);
  EXPECT_NE(texture.err.find("texture file \"" + name + "\": ./" + name + " is " + GetParam().kind),
            std::string::npos)
      << texture.err;
  EXPECT_FALSE(fs::exists(path("out.png")));
  EXPECT_FALSE(fs::exists(path("out.3d.indexed")));
}

TEST_P(SpecialInputs, are_named_as_a_gltf_buffer_and_as_an_obj_texture) {
  if (GetParam().needs_root) SKIP_UNLESS_ROOT();
  make_input();
  const std::string name = GetParam().name;
  // A triangle whose buffer is the special file (it was "File not found").
  spill(path("m.gltf"), "{\"asset\":{\"version\":\"2.0\"},\"nodes\":[{\"mesh\":0}],\"meshes\":[{\"primitives\":"
                        "[{\"attributes\":{\"POSITION\":0}}]}],\"buffers\":[{\"byteLength\":36,\"uri\":\"" + name +
                        "\"}],\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}],\"accessors\":[{\"bufferView\":0,"
                        "\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}]}");
  spill(path("gltf.xml"), scene_with("<model file=\"m.gltf\"/>"));
  const ProcessResult buffer = engine({"gltf.xml", "--headless", "--output", "out.png", "--size", "16x16"});
  EXPECT_EQ(buffer.exit_code, 1);
  EXPECT_NE(buffer.err.find(name + ": is " + GetParam().kind), std::string::npos) << buffer.err;
  // An OBJ's material naming it as its texture (it was "does not exist"): drawn without it.
  spill(path("m.obj"), "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n");
  spill(path("m.mtl"), "newmtl a\nKd 1 0 0\nmap_Kd " + name + "\n");
  spill(path("obj.xml"), scene_with("<model file=\"m.obj\"/>"));
  const ProcessResult texture = engine({"obj.xml", "--headless", "--output", "out.png", "--size", "16x16"});
  EXPECT_EQ(texture.exit_code, 0) << texture.err;
  EXPECT_NE(texture.err.find("names the texture \"" + name + "\", which is " + GetParam().kind), std::string::npos)
      << texture.err;
}

INSTANTIATE_TEST_SUITE_P(Kinds, SpecialInputs, ::testing::ValuesIn(kInputs),
                         [](const auto& info) { return std::string(info.param.name); });

TEST_F(SpecialFiles, a_sparse_two_gigabyte_scene_is_refused_from_its_size) {
  std::filesystem::resize_file(path("scene.xml"), std::uintmax_t{2} << 30);  // a hole: no disk used
  const ProcessResult r = engine({"scene.xml", "--headless", "--output", "out.png"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "engine: scene.xml: the scene file is 2.0 GiB; the limit is 64.0 MiB\n");
}

TEST_F(SpecialFiles, a_sparse_two_gigabyte_patch_is_refused_from_its_size) {
  std::filesystem::resize_file(path("flat.patch"), std::uintmax_t{2} << 30);
  const ProcessResult r = generator({"patch", "flat.patch", "3", "out.3d"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "generator: flat.patch: the patch file is 2.0 GiB; the limit is 64.0 MiB\n");
}

TEST_F(SpecialFiles, a_sparse_two_gigabyte_gltf_is_refused_from_its_first_bytes) {
  // Read whole, it took 10 s and 2 GB before its first four bytes were looked at.
  for (const char* name : {"m.glb", "m.gltf"}) {
    spill(path(name), "");
    std::filesystem::resize_file(path(name), (std::uintmax_t{2} << 30) - 1);
    spill(path("model.xml"), scene_with("<model file=\"" + std::string(name) + "\"/>"));
    const ProcessResult r = engine({"model.xml", "--headless", "--output", "out.png", "--size", "16x16"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find(std::string(name) == "m.glb" ? "a .glb starts with \"glTF\"" : "a .gltf is JSON"),
              std::string::npos)
        << r.err;
  }
}

// Opens `name` (a FIFO) for reading before the writer starts, reads until some bytes came, then
// quits: what a `| head -c 1` does to a program.
class QuittingReader {
 public:
  explicit QuittingReader(const std::string& fifo) : fd_(::open(fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)) {
    thread_ = std::thread([this] {
      char buf[16];
      for (;;) {
        pollfd p{fd_, POLLIN, 0};
        if (::poll(&p, 1, kSeconds * 1000) <= 0) break;
        if (::read(fd_, buf, sizeof buf) > 0) break;
      }
      ::close(fd_);
    });
  }
  ~QuittingReader() { thread_.join(); }

 private:
  int fd_;
  std::thread thread_;
};

TEST_F(SpecialFiles, a_fifo_whose_reader_quits_gets_one_broken_pipe_message_from_every_writer) {
  // They ended silently with status 141 (SIGPIPE); the video path alone said "Broken pipe".
  make_fifo("pipe");
  const std::string said = "pipe: write failed: Broken pipe (the program reading it quit)";
  {
    QuittingReader reader(path("pipe"));
    const ProcessResult g = generator({"sphere", "1", "300", "300", "pipe"});
    EXPECT_EQ(g.exit_code, 1);
    EXPECT_EQ(g.err, "generator: " + said + "\n");
  }
  {
    // 4096x4096: a PNG of about 260 KB, more than the pipe's buffer holds (a small one would be
    // written whole before the reader quits).
    QuittingReader reader(path("pipe"));
    const ProcessResult frame = engine({"scene.xml", "--headless", "--output", "pipe", "--size", "4096x4096"});
    EXPECT_EQ(frame.exit_code, 1);
    EXPECT_NE(frame.err.find(said), std::string::npos) << frame.err;
  }
  fs::rename(path("pipe"), path("pipe.glb"));
  spill(path("big.xml"), scene_with("<model file=\"big.3d\"/>"));
  ASSERT_EQ(generator({"sphere", "1", "200", "200", "big.3d"}).exit_code, 0);
  {
    QuittingReader reader(path("pipe.glb"));
    const ProcessResult e = engine({"big.xml", "--export", "pipe.glb"});
    EXPECT_EQ(e.exit_code, 1);
    EXPECT_NE(e.err.find("pipe.glb: write failed: Broken pipe (the program reading it quit)"), std::string::npos)
        << e.err;
  }
  EXPECT_TRUE(is_fifo("pipe.glb"));
}

TEST_F(SpecialFiles, a_model_header_over_a_sparse_hole_fails_without_taking_its_promised_memory) {
  // The header promises 300 million vertices (9.6 GB as meshes), which a 2 GiB file could hold;
  // the bytes after it are a hole of zeros.
  spill(path("m.3d"), "#cg3d version=1 layout=triangles vertices=300000000 triangles=100000000\n");
  std::filesystem::resize_file(path("m.3d"), std::uintmax_t{2} << 30);
  spill(path("model.xml"), scene_with("<model file=\"m.3d\"/>"));
  const ProcessResult r = engine({"model.xml", "--headless", "--output", "out.png", "--size", "16x16"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("m.3d: not a text model file (contains NUL bytes)"), std::string::npos) << r.err;
}

}  // namespace
