// libFuzzer target: the model reader (.3d, .3d.indexed, legacy, OBJ; told apart by content).
// Contract under test: cg::parse_model either throws cg::UserError or returns a Mesh that keeps
// the invariants of cg/mesh.hpp, with finite numbers (the reader refuses NaN and inf).
#include <cstdint>
#include <string_view>

#include "cg/error.hpp"
#include "cg/model_io.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    cg::fuzz::check_mesh(cg::parse_model(text, "fuzz.3d"));
  } catch (const cg::UserError&) {
  }
  return 0;
}
