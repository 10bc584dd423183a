// libFuzzer target: the .patch reader and the tessellation of whatever it accepts.
// Contract under test: cg::parse_patch either throws cg::UserError or returns a PatchSet whose
// every index is < points.size(); tessellating an accepted set gives finite positions, normals
// and texture coordinates (the generator writes them, and its own reader refuses non-finite ones).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "cg/error.hpp"
#include "cg/patch.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  cg::PatchSet set;
  try {
    set = cg::parse_patch(text, "fuzz.patch");
  } catch (const cg::UserError&) {
    return 0;
  }
  for (const auto& patch : set.patches)
    for (std::uint32_t index : patch) CG_FUZZ_CHECK(index < set.points.size());
  // A small level keeps each run fast; the maths is the same at every level.
  const cg::Mesh mesh = cg::tessellate(set, 2);
  CG_FUZZ_CHECK(mesh.triangle_count() == set.patches.size() * 2 * 2 * 2);
  cg::fuzz::check_mesh(mesh);
  return 0;
}
