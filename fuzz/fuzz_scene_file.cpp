// libFuzzer target: scene files through cg::scene::load_scene, the way the engine reads them: the
// bounded file read, the repair and attribute passes, tinyxml2, and every model and texture it
// names read from disk (CG_FUZZ_FILE_ASSET_DIR holds a real small model or image under each name
// the seeds use), then the engine's input guard over the result.
// Contract under test: load_scene throws cg::UserError or returns a Scene with the invariants of
// engine/scene/scene.hpp, every mesh keeping those of cg/mesh.hpp and every texture within
// cg/image.hpp's limits; warnings stay capped (kMaxWarnings, one a kind of assumption, and one
// count line) and each is one line.
#include <unistd.h>

#include <cstdint>
#include <string>

#include "cg/error.hpp"
#include "fuzz_check.hpp"
#include "fuzz_files.hpp"
#include "fuzz_scene_check.hpp"
#include "output/output_names.hpp"
#include "scene/load_context.hpp"
#include "scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Beside the assets (relative names resolve against the scene's folder), one name per process.
  static const std::string name = "fuzz-" + std::to_string(::getpid()) + ".xml";
  const std::string path = cg::fuzz::write_input(data, size, name, CG_FUZZ_FILE_ASSET_DIR);
  cg::scene::Scene scene;
  try {
    scene = cg::scene::load_scene(path);
  } catch (const cg::UserError& e) {
    CG_FUZZ_CHECK(std::string(e.what()).find('\n') == std::string::npos);
    return 0;
  }
  cg::fuzz::check_scene(scene);
  for (const cg::scene::MeshAsset& m : scene.meshes) cg::fuzz::check_mesh(m.mesh);
  for (const cg::scene::TextureAsset& t : scene.textures)
    CG_FUZZ_CHECK(t.image.pixels.size() == static_cast<std::size_t>(t.image.width) * t.image.height * 4);
  CG_FUZZ_CHECK(scene.warnings.size() <= cg::scene::kMaxWarnings + cg::scene::kAssumptionKinds + 1);
  for (const std::string& w : scene.warnings) CG_FUZZ_CHECK(w.find('\n') == std::string::npos);
  const cg::engine::RunInputs inputs(scene, "");
  CG_FUZZ_CHECK(inputs.input_named(path) == "the scene file");
  return 0;
}
