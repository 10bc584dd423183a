#include "headless_main.hpp"

#include <cstdint>
#include <cstdio>
#include <memory>

#include "cg/error.hpp"
#include "cg/input_file.hpp"
#include "cg/text.hpp"
#include "output/background_sink.hpp"
#include "output/png_sequence.hpp"
#include "output/progress_line.hpp"
#include "output/video_sink.hpp"
#include "platform/headless_renderer.hpp"

namespace cg::engine {

int run_headless(const scene::Scene& scene, const EngineOptions& options) {
  const int width = options.width > 0 ? options.width : scene.window.width;
  const int height = options.height > 0 ? options.height : scene.window.height;
  if (width > platform::kMaxHeadlessSide || height > platform::kMaxHeadlessSide)
    throw UserError(SourcePos{scene.file, 0},
                    "window " + std::to_string(width) + "x" + std::to_string(height) +
                        " is larger than headless rendering allows (" +
                        std::to_string(platform::kMaxHeadlessSide) + " a side); pass --size WxH");
  platform::HeadlessRenderer renderer(scene, width, height);
  for (const std::string& w : renderer.renderer().warnings()) std::fprintf(stderr, "%s\n", message_line(w).c_str());
  // Frames are encoded and written on another thread while the next one is drawn: PNG files, or
  // one video (NAME.mp4/.webm/.gif) encoded by ffmpeg as they come.
  const auto video_kind = output::video_kind_of(options.output);
  std::unique_ptr<output::FrameSink> inner;
  output::VideoSink* video = nullptr;
  if (video_kind == output::VideoKind::kGif) {
    const std::uint64_t bytes = std::uint64_t{4} * width * height * options.frames;  // ffmpeg keeps every frame for the palette
    if (bytes > (std::uint64_t{1} << 30))
      std::fprintf(stderr, "engine: warning: %s: a GIF's palette is made from all its frames, so ffmpeg will hold "
                           "about %s in memory; an .mp4 or .webm does not\n",
                   shown_path(options.output).c_str(), human_bytes(bytes).c_str());
  }
  if (video_kind) {
    auto v = std::make_unique<output::VideoSink>(options.output, *video_kind, width, height, options.fps);
    video = v.get();
    inner = std::move(v);
  } else {
    inner = std::make_unique<output::PngSequence>([&](int k) { return frame_path(options.output, k, options.frames); });
  }
  output::BackgroundSink sink(std::move(inner));
  output::ProgressLine progress(stderr, options.frames);
  for (int k = 0; k < options.frames; ++k) {
    Image frame = sink.spare();
    renderer.render_into(options.time + k / options.fps, options.render, frame);
    sink.write(k, std::move(frame));
    progress.update(k + 1);
  }
  sink.finish();
  progress.clear();
  if (video) {
    const output::VideoSize encoded = output::encoded_size(*video_kind, width, height);
    std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (encoded.width != width || encoded.height != height)
      size += " padded to " + std::to_string(encoded.width) + "x" + std::to_string(encoded.height);
    std::printf("wrote %s (%s, %s, %d frame%s at %g fps, t=%g..%g s, %s)\n", shown_path(options.output).c_str(),
                output::video_description(*video_kind), size.c_str(), options.frames, options.frames == 1 ? "" : "s",
                options.fps, options.time, options.time + (options.frames - 1) / options.fps,
                video->in_place() ? "written in place" : human_bytes(video->bytes()).c_str());
    if (!video->warning().empty())
      std::fprintf(stderr, "engine: %s: warning: ffmpeg said: %s\n", shown_path(options.output).c_str(),
                   video->warning().c_str());
    return 0;
  }
  for (int k = 0; k < options.frames; ++k)
    if (options.frames <= 3 || k == 0 || k == options.frames - 1)
      std::printf("wrote %s (%dx%d, t=%g s)\n", shown_path(frame_path(options.output, k, options.frames)).c_str(), width,
                  height, options.time + k / options.fps);
  if (options.frames > 3) std::printf("wrote %d frames\n", options.frames);
  return 0;
}

}  // namespace cg::engine
