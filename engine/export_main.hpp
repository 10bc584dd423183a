#pragma once
#include "cli_options.hpp"
#include "scene/scene.hpp"

namespace cg::engine {
// Writes the glTF file `options.export_path` asks for and says what it wrote; returns the exit
// status. Throws UserError when the scene cannot be exported or the file cannot be written.
int run_export(const scene::Scene& scene, const EngineOptions& options);
}  // namespace cg::engine
