#include "output/video_format.hpp"

#include <cstdio>

#include "output/output_names.hpp"

namespace cg::output {

std::optional<VideoKind> video_kind_of(std::string_view path) {
  const engine::OutputFormat* format = engine::output_format_of(path);
  return format ? format->video : std::nullopt;
}

const char* video_description(VideoKind kind) {
  for (const engine::OutputFormat& format : engine::output_formats())
    if (format.video == kind) return format.description.data();
  return "video";
}

namespace {

std::string text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// RGB to BT.709 limited-range 4:2:0, the colour space browsers assume for untagged video too.
constexpr const char* kToYuv = "scale=out_color_matrix=bt709:out_range=tv,format=yuv420p";

}  // namespace

VideoSize encoded_size(VideoKind kind, int width, int height) {
  if (kind != VideoKind::kMp4) return {width, height};
  return {width + width % 2, height + height % 2};
}

std::vector<std::string> ffmpeg_arguments(const VideoRequest& r) {
  std::vector<std::string> a = {"-hide_banner", "-nostdin", "-loglevel", "error",
                                "-f", "rawvideo", "-pix_fmt", "rgba",
                                "-video_size", std::to_string(r.width) + "x" + std::to_string(r.height),
                                "-framerate", text(r.fps), "-i", "pipe:0"};
  const std::vector<std::string> tags = {"-colorspace", "bt709", "-color_primaries", "bt709",
                                         "-color_trc", "bt709", "-color_range", "tv"};
  switch (r.kind) {
    case VideoKind::kMp4: {
      const VideoSize even = encoded_size(r.kind, r.width, r.height);
      const bool odd = even.width != r.width || even.height != r.height;
      a.insert(a.end(), {"-vf", std::string(odd ? "pad=ceil(iw/2)*2:ceil(ih/2)*2," : "") + kToYuv,
                         "-c:v", "libx264", "-preset", "medium", "-crf", "20"});
      a.insert(a.end(), tags.begin(), tags.end());
      // The index in front (faststart) lets a browser start playing before the file is loaded;
      // a pipe or device cannot be rewound to put it there, so it gets fragments instead.
      a.insert(a.end(), {"-movflags", r.seekable ? "+faststart" : "+frag_keyframe+empty_moov", "-f", "mp4"});
      break;
    }
    case VideoKind::kWebm:
      a.insert(a.end(), {"-vf", kToYuv, "-c:v", "libvpx-vp9", "-crf", "32", "-b:v", "0", "-row-mt", "1",
                         "-deadline", "good", "-cpu-used", "4"});
      a.insert(a.end(), tags.begin(), tags.end());
      a.insert(a.end(), {"-f", "webm"});
      break;
    case VideoKind::kGif:
      // One palette for the whole run, from the pixels that change (stats_mode=diff), and only the
      // changed rectangle of each frame re-dithered: small files for mostly still scenes.
      a.insert(a.end(), {"-filter_complex",
                         "[0:v]split[a][b];[a]palettegen=stats_mode=diff[p];"
                         "[b][p]paletteuse=dither=bayer:bayer_scale=4:diff_mode=rectangle",
                         "-loop", "0", "-f", "gif"});
      break;
  }
  a.insert(a.end(), {"-y", r.output});
  return a;
}

}  // namespace cg::output
