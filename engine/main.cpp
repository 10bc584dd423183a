// engine: draws a scene file in a window, or headless to PNG.
// Exit status: 0 success, 1 the scene or a file it names is wrong, or rendering failed,
// 2 bad command line.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cg/error.hpp"
#include "cg/input_file.hpp"
#include "cg/output_file.hpp"
#include "cg/text.hpp"
#include "cg/version.hpp"
#include "cli_options.hpp"
#include "export_main.hpp"
#include "headless_main.hpp"
#include "output/inputs_guard.hpp"
#include "output/video_format.hpp"
#include "platform/display_check.hpp"
#include "scene/scene.hpp"

namespace {

using cg::engine::ArgumentError;
using cg::engine::EngineOptions;

void print_error(const std::string& message) { std::fprintf(stderr, "engine: %s\n", cg::message_line(message).c_str()); }

// Before any frame is drawn: no frame may overwrite a file this run reads (ArgumentError), and
// each must be writable (UserError). (The --export files are checked the same way by run_export.)
void check_frame_outputs(const cg::scene::Scene& scene, const EngineOptions& options) {
  if (!options.headless) return;
  const cg::engine::RunInputs inputs(scene, options.script);
  // A video is one file, whatever the number of frames.
  const int files = cg::output::video_kind_of(options.output) ? 1 : options.frames;
  for (int k = 0; k < files; ++k) {
    const std::string path = cg::engine::frame_path(options.output, k, files);
    const std::string refusal = cg::engine::overwrite_refusal(inputs, path);
    if (!refusal.empty()) throw ArgumentError("--output " + cg::shown_path(path) + " is " + refusal);
    cg::check_output_path(path);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cg::engine;
  // For scripts: exit 0 when a window can be opened here, 1 when not.
  if (argc == 2 && std::string(argv[1]) == "--check-display")
    return cg::platform::display_available() ? 0 : 1;
  EngineOptions options;
  try {
    options = parse_engine_options(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const ArgumentError& e) {
    print_error(e.what());
    std::fputs(engine_usage().c_str(), stderr);
    return 2;
  }
  if (options.help) {
    std::fputs(engine_usage().c_str(), stdout);
    return 0;
  }
  if (options.version) {
    std::printf("engine %s\n", cg::kVersion);
    return 0;
  }
  try {
    // Every file read from here on is an input no output may overwrite (output/inputs_guard.hpp).
    cg::record_inputs_read();
    cg::scene::Scene scene = cg::scene::load_scene(options.scene_file, load_options(options));
    for (const std::string& w : scene.warnings) std::fprintf(stderr, "%s\n", cg::message_line(w).c_str());
    check_frame_outputs(scene, options);
    if (!options.export_path.empty()) {
      const int status = run_export(scene, options);
      if (status != 0 || !options.headless) return status;
    }
    if (!options.headless && !cg::platform::display_available()) {
      std::fprintf(stderr,
                   "engine: no display to open a window on (DISPLAY=%s); use --headless --output "
                   "FILE.png, or run under xvfb-run\n",
                   std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "unset");
      return 1;
    }
    return options.headless ? run_headless(scene, options) : run_window(scene, options, argc, argv);
  } catch (const ArgumentError& e) {
    print_error(e.what());
    std::fputs(engine_usage().c_str(), stderr);
    return 2;
  } catch (const cg::UserError& e) {
    print_error(e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    print_error("out of memory");
    return 1;
  } catch (const std::exception& e) {
    print_error(e.what());
    return 1;
  }
}
