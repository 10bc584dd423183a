#pragma once
// Video outputs of headless runs (--output NAME.mp4 / .webm / .gif): which format a name asks
// for, and the ffmpeg command that encodes raw frames into it. Pure: no processes, no files.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cg::output {

enum class VideoKind {
  kMp4,   // H.264 in MP4, yuv420p: plays in every browser
  kWebm,  // VP9 in WebM, yuv420p
  kGif,   // an animated GIF with one palette made for the whole run, looping
};

// The kind `path` names by its extension (any case), or nothing: not a video. Read from the table
// of output formats (output_names.hpp).
std::optional<VideoKind> video_kind_of(std::string_view path);
// "H.264 MP4 video", for messages (the table's description).
const char* video_description(VideoKind kind);

struct VideoRequest {
  VideoKind kind = VideoKind::kMp4;
  int width = 0, height = 0;  // of the frames given; H.264 gets an odd side padded to even
  double fps = 25.0;
  std::string output;         // what ffmpeg opens for writing (e.g. /dev/fd/3)
  bool seekable = true;       // false: a FIFO or device, so MP4 is written fragmented
};

// The video's size for frames of width x height: the same, but H.264's 4:2:0 needs even sides,
// so an odd one gets a black row or column.
struct VideoSize {
  int width, height;
};
VideoSize encoded_size(VideoKind kind, int width, int height);

// ffmpeg's arguments (without the program's name): raw RGBA frames, top row first, width x
// height, at `fps`, read from standard input; errors only on standard error; the colours
// converted to BT.709 and tagged so, as browsers assume.
std::vector<std::string> ffmpeg_arguments(const VideoRequest& request);

}  // namespace cg::output
