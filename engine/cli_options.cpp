#include "cli_options.hpp"

#include <cstdio>

#include "cg/gltf_mesh_file.hpp"
#include "cg/model_io.hpp"
#include "cg/text.hpp"
#include "output/output_names.hpp"
#include "platform/headless_context.hpp"

namespace cg::engine {

namespace {

std::string shown_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

double parse_number(const std::string& flag, const std::string& value, double min, double max) {
  auto v = parse_double(value);
  if (!v || *v < min || *v > max)
    throw ArgumentError(flag + " needs a number in [" + shown_number(min) + ", " + shown_number(max) + "], got " +
                        quoted(value));
  return *v;
}

int parse_count(const std::string& flag, const std::string& value, int min, int max) {
  auto v = parse_int(value);
  if (!v || *v < min || *v > max)
    throw ArgumentError(flag + " needs an integer in [" + std::to_string(min) + ", " +
                        std::to_string(max) + "], got " + quoted(value));
  return static_cast<int>(*v);
}

// false for `first`, true for `second`; anything else is refused naming both.
bool parse_choice(const std::string& flag, const std::string& value, const char* first, const char* second) {
  if (value == first) return false;
  if (value == second) return true;
  throw ArgumentError(flag + " needs " + first + " or " + second + ", got " + quoted(value));
}

}  // namespace

EngineOptions parse_engine_options(const std::vector<std::string>& args) {
  EngineOptions o;
  bool wants_frames = false, wants_fps = false, wants_cycle = false, wants_export_kind = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw ArgumentError(a + " needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") o.help = true;
    else if (a == "--version") o.version = true;
    else if (a == "--headless") o.headless = true;
    else if (a == "--strict") o.load.strict = true;
    else if (a == "--output" || a == "-o") o.output = value();
    else if (a == "--time") o.time = parse_number(a, value(), -1e9, 1e9);
    else if (a == "--frames") o.frames = parse_count(a, value(), 1, 100000), wants_frames = true;
    else if (a == "--fps") o.fps = parse_number(a, value(), 0.001, 10000), wants_fps = true;
    else if (a == "--size") {
      const std::string& v = value();
      const auto x = v.find_first_of("xX");
      if (x == std::string::npos) throw ArgumentError("--size needs WIDTHxHEIGHT, got " + quoted(v));
      const int side = platform::kMaxHeadlessSide;
      o.width = parse_count("--size width", v.substr(0, x), 1, side);
      o.height = parse_count("--size height", v.substr(x + 1), 1, side);
    } else if (a == "--wireframe") o.render.wireframe = true;
    else if (a == "--filled") o.render.wireframe = false;
    else if (a == "--axes") o.render.axes = true;
    else if (a == "--curves") o.render.curves = true;
    else if (a == "--no-lighting") o.render.lighting = false;
    else if (a == "--no-textures") o.render.textures = false;
    else if (a == "--mipmaps") o.render.mipmaps = true;
    else if (a == "--no-cull") o.render.cull_back_faces = false;
    else if (a == "--no-frustum-culling") o.render.frustum_culling = false;
    else if (a == "--script") o.script = value();
    else if (a == "--no-ui") o.ui = false;
    else if (a == "--export") o.export_path = value();
    else if (a == "--model-layout") {
      o.model_layout = value();
      if (const std::optional<std::string> bad = model_layout_error(o.model_layout)) throw ArgumentError("--model-layout: " + *bad);
    } else if (a == "--export-cycle") o.export_cycle = parse_number(a, value(), 0.001, 1e6), wants_cycle = true;
    else if (a == "--export-animation") o.export_loops = parse_choice(a, value(), "cycle", "loops"), wants_export_kind = true;
    else if (a == "--export-interpolation") o.export_cubic = parse_choice(a, value(), "linear", "cubic"), wants_export_kind = true;
    else if (a.size() > 1 && a[0] == '-') throw ArgumentError("unknown option " + shown_name(a));
    else if (o.scene_file.empty()) o.scene_file = a;
    else throw ArgumentError("only one scene file, got " + quoted(o.scene_file) + " and " + quoted(a));
  }
  if (o.help || o.version) return o;
  if (o.scene_file.empty()) throw ArgumentError("missing scene file");
  if (!o.export_path.empty() && !gltf::is_gltf_path(o.export_path))
    throw ArgumentError("--export needs a FILE.glb or FILE.gltf, got " + quoted(o.export_path));
  if (wants_cycle && o.export_path.empty()) throw ArgumentError("--export-cycle is for --export");
  if (wants_export_kind && o.export_path.empty())
    throw ArgumentError("--export-animation and --export-interpolation are for --export");
  if (wants_cycle && o.export_loops)
    throw ArgumentError("--export-cycle is for --export-animation cycle (loops are each one period long)");
  if (o.headless && o.output.empty())
    throw ArgumentError("--headless needs --output FILE.png (or a video: FILE.mp4, FILE.webm, FILE.gif)");
  if (!o.headless && !o.output.empty()) throw ArgumentError("--output is for --headless");
  if (o.headless) {
    const std::string problem = output_name_problem(o.output);
    if (!problem.empty()) throw ArgumentError("--output " + shown_path(o.output) + " " + problem);
  }
  if (!o.headless && (wants_frames || wants_fps))
    throw ArgumentError("--frames and --fps are for --headless");
  return o;
}

scene::LoadOptions load_options(const EngineOptions& options) {
  scene::LoadOptions load = options.load;
  load.model_layout = options.model_layout;
  return load;
}

std::string frame_path(const std::string& output, int index, int count) {
  if (count <= 1) return output;
  const auto slash = output.find_last_of('/');
  auto dot = output.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) dot = output.size();
  char number[16];
  std::snprintf(number, sizeof number, "_%04d", index);
  return output.substr(0, dot) + number + output.substr(dot);
}

std::string engine_usage() {
  return "usage: engine SCENE.xml [options]\n"
         "  without --headless: opens a window (press h for the keys)\n"
         "  --headless --output FILE.png   render offscreen to PNG (no display needed)\n"
         "  --headless --output FILE.mp4   ... as one video: .mp4 (H.264), .webm (VP9) or .gif,\n"
         "                    encoded by ffmpeg as the frames are drawn (no PNGs left)\n"
         "  --time T          scene time in seconds of the (first) frame (default 0)\n"
         "  --size WxH        image size (default: the scene's <window>, else 800x800)\n"
         "  --frames N        render N frames, FILE_0000.png ... (default 1)\n"
         "  --fps F           frames per second of scene time for --frames (default 25)\n"
         "  --wireframe       draw polygons as lines\n"
         "  --axes            draw the X (red), Y (green) and Z (blue) axes\n"
         "  --curves          draw every Catmull-Rom path\n"
         "  --no-lighting     ignore the scene's lights\n"
         "  --no-textures     ignore the scene's textures\n"
         "  --mipmaps         smooth distant textures (trilinear mipmaps; default: as the staff)\n"
         "  --no-cull         draw back faces too\n"
         "  --no-frustum-culling  submit every model, even those wholly out of view (same picture)\n"
         "  --script FILE     window: replay the input script FILE (see docs/engine.md)\n"
         "  --no-ui           window: start without the panel (u shows it)\n"
         "  --export FILE.glb|FILE.gltf   write the scene as glTF 2.0 (no window; no display\n"
         "                    needed): nodes, meshes, materials, textures, lights, camera and\n"
         "                    the animation over the scene's common cycle (docs/formats.md)\n"
         "  --export-animation cycle|loops   cycle (default): one animation over the common\n"
         "                    cycle, what Blender and assimp play; loops: one animation a distinct\n"
         "                    period, one period long, each looped by the player (exact at any\n"
         "                    time, far smaller; three.js, Babylon.js, the web viewer)\n"
         "  --export-cycle S  the cycle layout's length in seconds (default: the common cycle)\n"
         "  --export-interpolation linear|cubic   path keys: linear (default; placed adaptively,\n"
         "                    every player reads them) or CUBICSPLINE at the control points (read\n"
         "                    right by three.js and Babylon.js, not by Blender 3.x or assimp 5.x)\n"
         "  --strict          refuse what a course engine would have read by assumption (a number\n"
         "                    read as C's atof reads it, a default for what is missing, a value\n"
         "                    clamped, a tag mended): each such warning becomes an error\n"
         "  --model-layout NAME  read every model file (but ours, with its #cg3d header) in the\n"
         "                    layout NAME instead of telling it by content (docs/formats.md):\n" +
         model_layout_help("                      ") +
         "                    (an indexed layout takes -0based or -1based: nv-nt-1based)\n"
         "  --help, --version\n";
}

}  // namespace cg::engine
