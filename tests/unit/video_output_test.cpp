// Videos and the progress line of headless runs, the pure parts: which names are videos, the
// ffmpeg command each gets, and what the progress line shows (and when it stays silent).
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "output/progress_line.hpp"
#include "output/video_format.hpp"

namespace {

using cg::output::VideoKind;

bool has(const std::vector<std::string>& args, const std::string& a, const std::string& b) {
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == a && args[i + 1] == b) return true;
  return false;
}

TEST(VideoFormat, the_extension_chooses_the_format_in_any_case) {
  EXPECT_EQ(cg::output::video_kind_of("out.mp4"), VideoKind::kMp4);
  EXPECT_EQ(cg::output::video_kind_of("dir.x/OUT.MP4"), VideoKind::kMp4);
  EXPECT_EQ(cg::output::video_kind_of("a.webm"), VideoKind::kWebm);
  EXPECT_EQ(cg::output::video_kind_of("a.Gif"), VideoKind::kGif);
  EXPECT_FALSE(cg::output::video_kind_of("a.png"));
  EXPECT_FALSE(cg::output::video_kind_of("mp4"));
  EXPECT_FALSE(cg::output::video_kind_of("videos.mp4/frame"));
  EXPECT_FALSE(cg::output::video_kind_of("a.mp4.png"));
}

TEST(VideoFormat, mp4_is_h264_yuv420p_with_its_index_in_front) {
  cg::output::VideoRequest r;
  r.width = 400, r.height = 300, r.fps = 25, r.output = "/dev/fd/3";
  const auto a = cg::output::ffmpeg_arguments(r);
  EXPECT_TRUE(has(a, "-c:v", "libx264"));
  EXPECT_TRUE(has(a, "-video_size", "400x300"));
  EXPECT_TRUE(has(a, "-framerate", "25"));
  EXPECT_TRUE(has(a, "-pix_fmt", "rgba"));  // what is read: raw RGBA frames
  EXPECT_TRUE(has(a, "-i", "pipe:0"));
  EXPECT_TRUE(has(a, "-vf", "scale=out_color_matrix=bt709:out_range=tv,format=yuv420p"));
  EXPECT_TRUE(has(a, "-movflags", "+faststart"));
  EXPECT_TRUE(has(a, "-f", "mp4"));
  EXPECT_EQ(a.back(), "/dev/fd/3");
  r.seekable = false;  // a FIFO: fragments instead of an index that needs rewinding
  EXPECT_TRUE(has(cg::output::ffmpeg_arguments(r), "-movflags", "+frag_keyframe+empty_moov"));
}

TEST(VideoFormat, odd_sides_are_padded_for_h264_only) {
  cg::output::VideoRequest r;
  r.width = 401, r.height = 300, r.output = "x";
  EXPECT_TRUE(has(cg::output::ffmpeg_arguments(r), "-vf",
                  "pad=ceil(iw/2)*2:ceil(ih/2)*2,scale=out_color_matrix=bt709:out_range=tv,format=yuv420p"));
  r.kind = VideoKind::kWebm;
  EXPECT_TRUE(has(cg::output::ffmpeg_arguments(r), "-vf", "scale=out_color_matrix=bt709:out_range=tv,format=yuv420p"));
}

TEST(VideoFormat, webm_is_vp9_and_gif_loops_with_one_palette) {
  cg::output::VideoRequest r;
  r.kind = VideoKind::kWebm, r.width = 64, r.height = 48, r.fps = 12.5, r.output = "o";
  auto a = cg::output::ffmpeg_arguments(r);
  EXPECT_TRUE(has(a, "-c:v", "libvpx-vp9"));
  EXPECT_TRUE(has(a, "-f", "webm"));
  EXPECT_TRUE(has(a, "-framerate", "12.5"));
  r.kind = VideoKind::kGif;
  a = cg::output::ffmpeg_arguments(r);
  EXPECT_TRUE(has(a, "-f", "gif"));
  EXPECT_TRUE(has(a, "-loop", "0"));
  bool palette = false;
  for (const auto& s : a) palette = palette || s.find("palettegen") != std::string::npos;
  EXPECT_TRUE(palette);
}

TEST(ProgressText, frames_rate_and_time_left) {
  EXPECT_EQ(cg::output::progress_text(120, 500, 5.0), "frame 120/500 (24 %), 24.0 frames/s, 16 s left");
  EXPECT_EQ(cg::output::progress_text(0, 500, 0.0), "frame 0/500");
  EXPECT_EQ(cg::output::progress_text(10, 100000, 1.0), "frame 10/100000 (0 %), 10.0 frames/s, 2 h 46 min left");
  EXPECT_EQ(cg::output::progress_text(100, 1000, 10.0), "frame 100/1000 (10 %), 10.0 frames/s, 1 min 30 s left");
  EXPECT_EQ(cg::output::progress_text(500, 500, 20.0), "frame 500/500 (100 %), 25.0 frames/s, 0 s left");
}

// A progress line written to a temporary file standing in for a terminal, with a clock the test
// moves.
class Progress : public ::testing::Test {
 protected:
  void SetUp() override { file_ = std::tmpfile(); }
  void TearDown() override { std::fclose(file_); }
  std::string written() {
    std::fflush(file_);
    std::string text;
    std::rewind(file_);
    for (int c; (c = std::fgetc(file_)) != EOF;) text += static_cast<char>(c);
    return text;
  }
  std::FILE* file_ = nullptr;
  double now_ = 100.0;
};

TEST_F(Progress, a_terminal_sees_the_line_after_the_first_second_rewritten_in_place_then_wiped) {
  {
    cg::output::ProgressLine line(file_, 50, true, [&] { return now_; });
    line.update(5);
    now_ += 0.5;
    line.update(10);
    EXPECT_EQ(written(), "") << "a run shorter than a second prints nothing";
    now_ += 0.5;
    line.update(20);
    EXPECT_EQ(written(), "\rframe 20/50 (40 %), 20.0 frames/s, 2 s left\033[K");
    now_ += 0.1;
    line.update(22);  // within the interval: not rewritten
    EXPECT_EQ(written().size(), std::string("\rframe 20/50 (40 %), 20.0 frames/s, 2 s left\033[K").size());
    now_ += 0.2;
    line.update(26);
    EXPECT_NE(written().find("\rframe 26/50"), std::string::npos);
    EXPECT_TRUE(line.shown());
  }
  const std::string all = written();
  EXPECT_EQ(all.substr(all.size() - 4), "\r\033[K") << "the line is wiped when the run ends";
}

TEST_F(Progress, nothing_when_the_stream_is_not_a_terminal) {
  {
    cg::output::ProgressLine line(file_, 50, false, [&] { return now_; });
    for (int k = 1; k <= 50; ++k) now_ += 1.0, line.update(k);
    EXPECT_FALSE(line.shown());
  }
  EXPECT_EQ(written(), "");
}

TEST_F(Progress, a_single_frame_shows_nothing) {
  cg::output::ProgressLine line(file_, 1, true, [&] { return now_; });
  now_ += 10;
  line.update(1);
  EXPECT_EQ(written(), "");
}

TEST_F(Progress, the_constructor_asks_the_stream_itself) {
  cg::output::ProgressLine line(file_, 50);  // a regular file is not a terminal
  EXPECT_FALSE(line.shown());
}

}  // namespace
