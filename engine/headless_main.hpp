#pragma once
#include "cli_options.hpp"
#include "scene/scene.hpp"

namespace cg::engine {
// Renders the frames `options` asks for and writes them as PNGs; returns the exit status.
int run_headless(const scene::Scene& scene, const EngineOptions& options);
// Opens the GLUT window and runs until the user quits; returns the exit status.
int run_window(scene::Scene& scene, const EngineOptions& options, int argc, char** argv);
}  // namespace cg::engine
