// libFuzzer target: the scene loader, all dialects, lenient and strict, without reading model or
// texture files.
// Contract under test: cg::scene::parse_scene either throws cg::UserError or returns a Scene
// with the invariants of engine/scene/scene.hpp. Anything else escaping is a finding.
// The scene is anchored in CG_FUZZ_ASSET_DIR, where the asset names of the seeds exist.
#include <cstdint>
#include <string>

#include "cg/error.hpp"
#include "fuzz_scene_check.hpp"
#include "scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const bool strict : {false, true}) {  // lenient readings and their refusals
    try {
      cg::fuzz::check_scene(cg::scene::parse_scene(text, CG_FUZZ_ASSET_DIR "/fuzz.xml",
                                                   cg::scene::LoadOptions{.read_assets = false, .strict = strict}));
    } catch (const cg::UserError&) {
    }
  }
  return 0;
}
