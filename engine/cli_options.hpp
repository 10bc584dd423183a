#pragma once
// The engine's command line. These flag names are a contract other tools use: keep them.
//   engine SCENE.xml                                  the interactive window
//   engine SCENE.xml --headless --output out.png      one frame offscreen
//     [--time T] [--size WxH] [--frames N --fps F] [--wireframe] [--axes] [--curves]
//     [--no-lighting] [--no-textures] [--no-cull] [--no-frustum-culling] [--mipmaps]
//   engine SCENE.xml [--no-ui] [--script FILE]        the window without its panel / scripted
//   engine SCENE.xml --export out.glb [--export-animation cycle|loops] [--export-cycle S]
//     [--export-interpolation linear|cubic]                 the scene as glTF 2.0
//   any of these with --strict: the scene file read strictly (no assumptions)
#include <stdexcept>
#include <string>
#include <vector>

#include "render/options.hpp"
#include "scene/scene.hpp"

namespace cg::engine {

struct EngineOptions {
  std::string scene_file;
  // --strict: every assumption made to read the file as course engines read it is an error.
  scene::LoadOptions load;
  bool help = false;
  bool version = false;

  bool headless = false;
  std::string output;  // PNG path; with --frames N > 1, frame k goes to <stem>_<kkkk><ext>;
                       // a .mp4, .webm or .gif name: all frames as one video (output/video_sink.hpp)
  double time = 0.0;   // seconds; the first frame's time
  int width = 0;       // 0: the scene's <window> size
  int height = 0;
  int frames = 1;
  double fps = 25.0;
  render::RenderOptions render;

  // Window only: replay this input script (docs/engine.md) instead of waiting for a person.
  std::string script;
  // Window only: start with the ImGui panel shown (--no-ui: hidden; 'u' flips it). Headless
  // frames never show it.
  bool ui = true;

  // --export FILE.glb|FILE.gltf: write the scene as glTF 2.0 (no window; with --headless, the
  // frames too). --export-cycle S: the animation's length (0: the scene's common cycle).
  // --export-animation cycle|loops: one animation over the common cycle, or one a period
  // (export/scene_export.hpp). --export-interpolation cubic: CUBICSPLINE path keys.
  std::string export_path;
  double export_cycle = 0.0;
  bool export_loops = false;
  bool export_cubic = false;

  // --model-layout NAME: the layout of every model file in another group's layout (skips telling
  // it by content; a file with our #cg3d header is still ours). Empty: told by content.
  std::string model_layout;
};

// What loading the scene takes from the command line.
scene::LoadOptions load_options(const EngineOptions& options);

class ArgumentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws ArgumentError naming the flag and the bad value.
EngineOptions parse_engine_options(const std::vector<std::string>& args);

// The path of frame `index` of `count` for `output` (unchanged when count == 1).
std::string frame_path(const std::string& output, int index, int count);

std::string engine_usage();

}  // namespace cg::engine
