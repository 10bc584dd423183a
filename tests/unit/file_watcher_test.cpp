// The live-reload watcher on real files, with inotify and with stat() polling: in-place writes,
// editors that write a new file and rename it over the old one, deletion, and files beside.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "platform/file_watcher.hpp"
#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;
using cg::platform::FileWatcher;

void write(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr) << path;
  std::fputs(text.c_str(), f);
  std::fclose(f);
}

class Watcher : public ::testing::TestWithParam<FileWatcher::Mode> {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = cg::test::scratch_dir(std::string("watch-") + info->name());
    write(dir_ + "/scene.xml", "<world/>");
    write(dir_ + "/m.3d", "3\n0 0 0\n1 0 0\n0 1 0\n");
    watcher_ = std::make_unique<FileWatcher>(GetParam(), 0.0);
    watcher_->watch({dir_ + "/scene.xml", dir_ + "/m.3d"});
    if (GetParam() == FileWatcher::Mode::kAuto) ASSERT_TRUE(watcher_->uses_inotify());
    else ASSERT_FALSE(watcher_->uses_inotify());
  }
  void TearDown() override { fs::remove_all(dir_); }
  // File times tick with the kernel's coarse clock: let one tick pass so a stat() sees a change.
  static void tick() { usleep(20000); }

  std::string dir_;
  std::unique_ptr<FileWatcher> watcher_;
};

TEST_P(Watcher, sees_nothing_when_nothing_changes) {
  tick();
  const auto c = watcher_->poll();
  EXPECT_FALSE(c.watched);
  EXPECT_FALSE(c.folder);
}

TEST_P(Watcher, sees_a_file_written_in_place) {
  tick();
  write(dir_ + "/scene.xml", "<world><group/></world>");
  EXPECT_TRUE(watcher_->poll().watched);
  EXPECT_FALSE(watcher_->poll().watched) << "each change is told once";
}

TEST_P(Watcher, sees_a_new_file_renamed_over_a_watched_one) {
  tick();
  write(dir_ + "/.m.3d.swp", "3\n0 0 0\n2 0 0\n0 2 0\n");
  fs::rename(dir_ + "/.m.3d.swp", dir_ + "/m.3d");
  EXPECT_TRUE(watcher_->poll().watched);
  // The watch holds on to the name, not the replaced inode: the next save is seen too.
  tick();
  write(dir_ + "/.m.3d.swp", "3\n0 0 0\n3 0 0\n0 3 0\n");
  fs::rename(dir_ + "/.m.3d.swp", dir_ + "/m.3d");
  EXPECT_TRUE(watcher_->poll().watched);
}

TEST_P(Watcher, sees_a_watched_file_deleted) {
  tick();
  fs::remove(dir_ + "/m.3d");
  EXPECT_TRUE(watcher_->poll().watched);
}

TEST_P(Watcher, tells_other_files_in_the_folder_apart) {
  tick();
  write(dir_ + "/new_model.3d", "3\n0 0 0\n1 0 0\n0 1 0\n");
  const auto c = watcher_->poll();
  EXPECT_FALSE(c.watched);
  EXPECT_TRUE(c.folder);
}

TEST_P(Watcher, follows_a_new_list_of_files) {
  watcher_->watch({dir_ + "/m.3d"});
  tick();
  write(dir_ + "/scene.xml", "<world><group/></world>");
  EXPECT_FALSE(watcher_->poll().watched) << "scene.xml is no longer watched";
  write(dir_ + "/m.3d", "3\n0 0 0\n1 0 0\n0 0 1\n");
  EXPECT_TRUE(watcher_->poll().watched);
}

INSTANTIATE_TEST_SUITE_P(Modes, Watcher, ::testing::Values(FileWatcher::Mode::kAuto, FileWatcher::Mode::kPolling),
                         [](const auto& info) {
                           return info.param == FileWatcher::Mode::kAuto ? "inotify" : "polling";
                         });

}  // namespace
