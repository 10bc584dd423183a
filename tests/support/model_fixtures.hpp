#pragma once
// Writes the models the render tests' scenes use into a folder, made in-process by the same
// primitives and patch code the generator runs.
#include <string>

namespace cg::test {

// Writes plane.3d, box.3d, sphere.3d (indexed: sphere.3d.indexed), cone.3d, cylinder.3d,
// torus.3d, ring.3d and teapot.3d.indexed (examples/teapot.patch at tessellation 10).
void write_test_models(const std::string& folder);

// Copies tests/data/golden_scenes/<name>.xml into `folder` and returns the copy's path.
std::string copy_golden_scene(const std::string& name, const std::string& folder);

}  // namespace cg::test
