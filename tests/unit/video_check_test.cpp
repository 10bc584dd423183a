// What ffmpeg left, checked before a video replaces anything (output/video_check.hpp): each
// container read back by its own structure, and ffmpeg's reason picked from what it printed.
#include <fcntl.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "output/video_check.hpp"
#include "support/paths.hpp"

namespace {

using cg::output::VideoKind;
using ::testing::HasSubstr;

std::string box(const std::string& type, std::size_t body) {
  const auto size = static_cast<std::uint32_t>(8 + body);
  std::string b;
  for (int shift = 24; shift >= 0; shift -= 8) b += static_cast<char>((size >> shift) & 0xFF);
  return b + type + std::string(body, '\0');
}

// incomplete_video() of a file holding `bytes`.
std::string problem(const std::string& bytes, VideoKind kind) {
  const std::string path = cg::test::scratch_dir("video_check") + "/v";
  std::ofstream(path, std::ios::binary) << bytes;
  const int fd = ::open(path.c_str(), O_RDONLY);
  const std::string p = cg::output::incomplete_video(fd, kind);
  ::close(fd);
  return p;
}

TEST(VideoCheck, an_mp4_is_whole_when_its_boxes_tile_the_file_and_one_is_moov) {
  const std::string ftyp = box("ftyp", 8), mdat = box("mdat", 100), moov = box("moov", 20);
  EXPECT_EQ(problem(ftyp + moov + mdat, VideoKind::kMp4), "");
  EXPECT_EQ(problem(ftyp + mdat + moov, VideoKind::kMp4), "");
  EXPECT_THAT(problem(ftyp + mdat, VideoKind::kMp4), HasSubstr("no moov box"));
  EXPECT_THAT(problem(ftyp + moov + mdat.substr(0, 50), VideoKind::kMp4), HasSubstr("reaches past its end"));
  EXPECT_THAT(problem(ftyp + moov + "abc", VideoKind::kMp4), HasSubstr("cut short"));
  EXPECT_THAT(problem(mdat + moov, VideoKind::kMp4), HasSubstr("not an MP4"));
}

TEST(VideoCheck, a_webm_is_whole_when_its_segment_ends_at_the_files_end) {
  const std::string ebml = std::string("\x1A\x45\xDF\xA3\x84", 5) + "abcd";
  const std::string segment_id("\x18\x53\x80\x67", 4);
  EXPECT_EQ(problem(ebml + segment_id + "\x85" + "12345", VideoKind::kWebm), "");
  EXPECT_THAT(problem(ebml + segment_id + "\x85" + "123", VideoKind::kWebm), HasSubstr("does not end at the file's end"));
  EXPECT_THAT(problem(ebml + segment_id + std::string("\x01\xFF\xFF\xFF\xFF\xFF\xFF\xFF", 8) + "12345", VideoKind::kWebm),
              HasSubstr("never closed"));
  EXPECT_THAT(problem(ebml, VideoKind::kWebm), HasSubstr("truncated"));
  EXPECT_THAT(problem("RIFF1234", VideoKind::kWebm), HasSubstr("not a WebM"));
}

TEST(VideoCheck, a_gif_is_whole_when_it_ends_with_its_trailer) {
  EXPECT_EQ(problem("GIF89a....\x3B", VideoKind::kGif), "");
  EXPECT_THAT(problem("GIF89a....", VideoKind::kGif), HasSubstr("without its trailer"));
  EXPECT_THAT(problem("", VideoKind::kGif), HasSubstr("empty"));
}

TEST(VideoCheck, ffmpegs_reason_is_the_system_error_not_its_last_line) {
  EXPECT_EQ(cg::output::ffmpeg_reason("[mp4 @ 0x55] Error writing trailer: No space left on device\n"
                                      "Error closing file out.mp4: No space left on device\nConversion failed!\n"),
            "Error closing file out.mp4: No space left on device");
  EXPECT_EQ(cg::output::ffmpeg_reason("something odd\nConversion failed!\n\n"), "Conversion failed!");
  EXPECT_EQ(cg::output::ffmpeg_reason(""), "");
}

}  // namespace
