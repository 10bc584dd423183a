// The scene module's one entry point, called from the page (web/src/scene-reader.js): reads a
// scene file from the module's in-memory file system with the engine's own loader, exports it as
// the engine's --export does, and reports what happened as JSON.
//
// Contract: the page writes the scene and the files it names into the file system (emscripten's
// MEMFS) and makes the scene's folder the working directory, as a person runs `engine NAME.xml`
// beside their files; messages then read as the engine's do (`NAME.xml:12: ...`).
#include <emscripten/emscripten.h>

#include <exception>
#include <new>
#include <string>

#include <nlohmann/json.hpp>

#include "cg/error.hpp"
#include "cg/text.hpp"
#include "export/scene_export.hpp"
#include "scene/scene.hpp"

namespace {

// The text of the last call's report: the pointer returned stays valid until the next call.
std::string g_report;

nlohmann::json read_and_export(const std::string& scene_file, bool strict, const std::string& glb_path) {
  nlohmann::json report = {{"warnings", nlohmann::json::array()}, {"error", nullptr}, {"glb", nullptr}};
  try {
    cg::scene::LoadOptions options;
    options.strict = strict;
    const cg::scene::Scene scene = cg::scene::load_scene(scene_file, options);
    for (const std::string& w : scene.warnings) report["warnings"].push_back(cg::message_line(w));
    // One animation a period, each looped by the page on its own: exact at any time and small
    // (the demo's common-cycle layout is over 100 MiB), as scripts/serve-web.sh exports.
    cg::gltf_export::ExportOptions export_options;
    export_options.layout = cg::gltf_export::AnimationLayout::kLoops;
    const cg::gltf_export::ExportSummary summary = cg::gltf_export::write_scene(scene, glb_path, export_options);
    for (const std::string& w : summary.warnings) report["warnings"].push_back(cg::message_line(w));
    report["glb"] = glb_path;
  } catch (const cg::UserError& e) {
    report["error"] = cg::message_line(e.what());
  } catch (const std::bad_alloc&) {
    report["error"] = "out of memory";
  } catch (const std::exception& e) {
    report["error"] = cg::message_line(e.what());
  }
  return report;
}

}  // namespace

extern "C" {

// Reads `scene_file` (relative to the working directory, as the engine's command line names it),
// with the engine's --strict when `strict` is non-zero, and writes its export to `glb_path`.
// Returns {"warnings": [lines], "error": line or null, "glb": glb_path or null}: the warnings and
// the error exactly as the engine prints them (the error without the engine's "engine: " prefix).
EMSCRIPTEN_KEEPALIVE const char* cg_read_scene(const char* scene_file, int strict, const char* glb_path) {
  g_report = read_and_export(scene_file, strict != 0, glb_path).dump();
  return g_report.c_str();
}

}  // extern "C"
