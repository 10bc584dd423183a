#include "export_main.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "cg/input_file.hpp"
#include "cg/output_file.hpp"
#include "cg/text.hpp"
#include "export/scene_export.hpp"
#include "output/inputs_guard.hpp"

namespace cg::engine {

namespace {

std::string count(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string shown_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

int run_export(const scene::Scene& scene, const EngineOptions& options) {
  gltf_export::ExportOptions export_options;
  export_options.cycle = options.export_cycle;
  export_options.layout = options.export_loops ? gltf_export::AnimationLayout::kLoops : gltf_export::AnimationLayout::kCycle;
  export_options.cubic_translations = options.export_cubic;
  // Every file the export writes (the .gltf's .bin and images beside it too) is checked before
  // any is: never one of the run's inputs, always a name that can be written.
  const RunInputs inputs(scene, options.script);
  export_options.vet_output = [&](const std::string& path) {
    const std::string refusal = overwrite_refusal(inputs, path);
    if (!refusal.empty()) throw ArgumentError("--export would write " + shown_path(path) + ", which is " + refusal);
    check_output_path(path);
  };
  const gltf_export::ExportSummary s = gltf_export::write_scene(scene, options.export_path, export_options);
  for (const std::string& w : s.warnings) std::fprintf(stderr, "%s\n", message_line(w).c_str());
  std::uint64_t bytes = 0;
  std::string beside;
  for (std::size_t i = 0; i < s.files.size(); ++i) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(s.files[i], ec);
    if (!ec) bytes += size;
    if (i > 0) beside += (i > 1 ? ", " : " with ") + shown_path(s.files[i]);
  }
  std::printf("wrote %s%s (%s): %s, %s, %s, %s, %s, %s\n", shown_path(s.files[0]).c_str(), beside.c_str(),
              human_bytes(bytes).c_str(), count(s.nodes, "node", "nodes").c_str(),
              count(s.meshes, "mesh", "meshes").c_str(), count(s.materials, "material", "materials").c_str(),
              count(s.textures, "texture", "textures").c_str(), count(s.lights, "light", "lights").c_str(),
              count(s.cameras, "camera", "cameras").c_str());
  if (s.channels > 0) {
    char position[128] = "";
    if (s.translation_channels > 0)
      std::snprintf(position, sizeof position, "%.3g units (%.2g of the path's size), ", s.worst_position_error,
                    s.worst_relative_position_error);
    std::string layout;
    if (options.export_loops) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "%s, one a period (%g s to %g s), each looped by the player%s",
                    count(s.animations, "loop", "loops").c_str(), s.shortest_period, s.longest_period,
                    s.seamless ? "" : " (no common cycle within the limit; each loop stays exact on its own)");
      layout = buf;
      if (s.seamless) layout += ", together repeating every " + shown_number(s.cycle) + " s";
      layout += "; drift from the engine at most " + shown_number(s.loop_drift_laps) + " laps an hour";
    } else {
      layout = "1 animation repeating every " + shown_number(s.cycle) + " s" +
               (s.seamless ? " (the common cycle: seamless)" : "");
    }
    std::printf("animation: %s; %s, %zu keys; largest deviation from the engine between keys: %s%.3g degrees\n",
                layout.c_str(), count(s.channels, "channel", "channels").c_str(), s.keys, position,
                s.worst_angle_error_degrees);
    if (!s.seamless && !options.export_loops)
      std::printf("animation: %s (--export-animation loops: one animation a period, which a player loops on its "
                  "own, never jumping)\n",
                  s.cycle_note.c_str());
  }
  return 0;
}

}  // namespace cg::engine
