// Frame sinks: the background sink hands every frame to its inner sink in order, recycles frame
// buffers, and reports the inner sink's failure; the PNG sequence writes one valid file a frame.
#include <chrono>
#include <filesystem>
#include <memory>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cg/error.hpp"
#include "output/background_sink.hpp"
#include "output/png_sequence.hpp"
#include "support/paths.hpp"

namespace {

cg::Image frame_of(int index) {
  cg::Image image;
  image.width = 8, image.height = 4;
  image.pixels.assign(8 * 4 * 4, static_cast<std::uint8_t>(index));
  return image;
}

// Records what it is given; slow on purpose, so frames queue up; fails at frame `fail_at`.
class RecordingSink final : public cg::output::FrameSink {
 public:
  explicit RecordingSink(std::vector<int>& seen, int fail_at = -1) : seen_(seen), fail_at_(fail_at) {}
  void write(int index, cg::Image&& frame) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    if (index == fail_at_) throw cg::UserError(cg::SourcePos{"frame.png", 0}, "disk full");
    EXPECT_EQ(frame.pixels.at(0), static_cast<std::uint8_t>(index));
    seen_.push_back(index);
    last_ = std::move(frame);
  }
  void finish() override { finished_ = true; }
  cg::Image spare() override { return std::move(last_); }
  bool finished_ = false;

 private:
  std::vector<int>& seen_;
  int fail_at_;
  cg::Image last_;
};

TEST(BackgroundSink, writes_every_frame_in_order_and_finishes_the_inner_sink) {
  std::vector<int> seen;
  auto inner = std::make_unique<RecordingSink>(seen);
  RecordingSink* recorder = inner.get();
  cg::output::BackgroundSink sink(std::move(inner));
  for (int k = 0; k < 20; ++k) sink.write(k, frame_of(k));
  sink.finish();
  ASSERT_EQ(seen.size(), 20u);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(seen[static_cast<std::size_t>(k)], k);
  EXPECT_TRUE(recorder->finished_);
}

TEST(BackgroundSink, hands_back_frames_the_inner_sink_is_done_with) {
  std::vector<int> seen;
  cg::output::BackgroundSink sink(std::make_unique<RecordingSink>(seen));
  EXPECT_EQ(sink.spare().width, 0) << "nothing written yet: no spare";
  sink.write(0, frame_of(0));
  sink.finish();
  const cg::Image spare = sink.spare();
  EXPECT_EQ(spare.width, 8);
  EXPECT_GE(spare.pixels.capacity(), 8u * 4 * 4);
}

TEST(BackgroundSink, a_failure_surfaces_and_stops_the_frames_after_it) {
  std::vector<int> seen;
  cg::output::BackgroundSink sink(std::make_unique<RecordingSink>(seen, 3));
  bool thrown = false;
  try {
    for (int k = 0; k < 50; ++k) sink.write(k, frame_of(k));
    sink.finish();
  } catch (const cg::UserError& e) {
    thrown = true;
    EXPECT_NE(std::string(e.what()).find("frame.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("disk full"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(thrown);
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2}));
}

TEST(BackgroundSink, destroyed_without_finish_stops_quietly) {
  std::vector<int> seen;
  {
    cg::output::BackgroundSink sink(std::make_unique<RecordingSink>(seen));
    for (int k = 0; k < 3; ++k) sink.write(k, frame_of(k));
  }
  EXPECT_LE(seen.size(), 3u);
}

TEST(PngSequence, writes_one_png_a_frame_with_the_frames_pixels) {
  const std::string dir = cg::test::scratch_dir("png_sequence");
  cg::output::BackgroundSink sink(std::make_unique<cg::output::PngSequence>(
      [&](int k) { return dir + "/f" + std::to_string(k) + ".png"; }));
  for (int k = 0; k < 4; ++k) {
    cg::Image frame = sink.spare();
    const cg::Image want = frame_of(k * 60);
    frame.width = want.width, frame.height = want.height, frame.pixels = want.pixels;
    for (std::size_t i = 3; i < frame.pixels.size(); i += 4) frame.pixels[i] = 255;
    sink.write(k, std::move(frame));
  }
  sink.finish();
  for (int k = 0; k < 4; ++k) {
    const cg::Image back = cg::read_image(dir + "/f" + std::to_string(k) + ".png");
    ASSERT_EQ(back.width, 8);
    EXPECT_EQ(back.pixels[0], static_cast<std::uint8_t>(k * 60));
    EXPECT_EQ(back.pixels[3], 255);
  }
  std::filesystem::remove_all(dir);
}

TEST(PngSequence, an_unwritable_path_is_a_user_error_naming_it) {
  cg::output::PngSequence sink([](int) { return std::string("/nonexistent-folder/f.png"); });
  try {
    sink.write(0, frame_of(0));
    FAIL() << "no error";
  } catch (const cg::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/f.png"), std::string::npos) << e.what();
  }
}

}  // namespace
