#include "headless_main.hpp"

#include <cstdio>
#include <memory>

#include "cg/error.hpp"
#include "output/background_sink.hpp"
#include "output/png_sequence.hpp"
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
  for (const std::string& w : renderer.renderer().warnings()) std::fprintf(stderr, "%s\n", w.c_str());
  // Frames are encoded and written on another thread while the next one is drawn.
  output::BackgroundSink sink(std::make_unique<output::PngSequence>(
      [&](int k) { return frame_path(options.output, k, options.frames); }));
  for (int k = 0; k < options.frames; ++k) {
    Image frame = sink.spare();
    renderer.render_into(options.time + k / options.fps, options.render, frame);
    sink.write(k, std::move(frame));
  }
  sink.finish();
  for (int k = 0; k < options.frames; ++k)
    if (options.frames <= 3 || k == 0 || k == options.frames - 1)
      std::printf("wrote %s (%dx%d, t=%g s)\n", frame_path(options.output, k, options.frames).c_str(), width,
                  height, options.time + k / options.fps);
  if (options.frames > 3) std::printf("wrote %d frames\n", options.frames);
  return 0;
}

}  // namespace cg::engine
