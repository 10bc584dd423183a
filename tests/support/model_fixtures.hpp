#pragma once
// Writes the models the render tests' scenes use into a folder, made in-process by the same
// primitives and patch code the generator runs.
#include <string>
#include <vector>

namespace cg::test {

// Writes plane.3d, box.3d, sphere.3d (indexed: sphere.3d.indexed), cone.3d, cylinder.3d,
// torus.3d, ring.3d, plane_fine.3d, teapot.3d.indexed (examples/teapot.patch at tessellation
// 10) and the texture checker.png.
void write_test_models(const std::string& folder);

// A 128x128 checkerboard (white and blue, the top-left square red so orientation shows).
void write_checker_texture(const std::string& path);

// Copies tests/data/golden_scenes/<name>.xml into `folder` and returns the copy's path.
std::string copy_golden_scene(const std::string& name, const std::string& folder);

// The generator commands that make the models the staff's scenes name (official/README.md's
// table): each the arguments after the executable, the output file last. The teapot is made from
// the staff's own patch file in `official`.
std::vector<std::vector<std::string>> staff_model_commands(const std::string& official);

}  // namespace cg::test
