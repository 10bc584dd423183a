// libFuzzer target: the importers of other tools' model files (cg::import::parse_model): glTF
// binary and JSON, PLY, STL and OBJ. The format is told by content (glTF's "glTF" magic or a
// leading '{', PLY's "ply"); anything else is tried as STL and as OBJ.
// Contract under test: parse_model either throws cg::UserError or returns a model that passes
// check_imported (fuzz_import_check.hpp). An OBJ's material library is fuzz_obj_mtl's.
#include <cstdint>
#include <cstring>
#include <span>

#include "cg/error.hpp"
#include "cg/import.hpp"
#include "fuzz_import_check.hpp"

namespace {

void run(std::span<const std::uint8_t> bytes, cg::import::Format format, const char* name) {
  try {
    cg::fuzz::check_imported(cg::import::parse_model(bytes, format, name));
  } catch (const cg::UserError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  using cg::import::Format;
  std::size_t i = 0;
  while (i < size && (data[i] == ' ' || data[i] == '\n' || data[i] == '\r' || data[i] == '\t')) ++i;
  if (size >= 4 && std::memcmp(data, "glTF", 4) == 0) run(bytes, Format::kGlb, "fuzz.glb");
  else if (i < size && data[i] == '{') run(bytes, Format::kGltf, "fuzz.gltf");
  else if (size >= 3 && std::memcmp(data, "ply", 3) == 0) run(bytes, Format::kPly, "fuzz.ply");
  else {
    run(bytes, Format::kStl, "fuzz.stl");
    run(bytes, Format::kObj, "fuzz.obj");
  }
  return 0;
}
