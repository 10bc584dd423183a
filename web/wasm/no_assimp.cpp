// The scene module's stand-in for common/src/import/assimp_import.cpp: the engine reads PLY, STL
// and OBJ models through assimp, which the module does not hold. Such a model is an error that
// says so and what to do, at the <model> that names it.
#include "../../common/src/import/import_parts.hpp"

namespace cg::import::detail {

Model read_with_assimp(std::span<const std::uint8_t>, Format format, const std::string& name) {
  const char* kind = format == Format::kPly ? "PLY" : format == Format::kStl ? "STL" : "OBJ";
  fail(name, std::string(kind) +
                 " models are read through assimp, which the web page does not hold; open this scene with the "
                 "engine, or convert the model to .3d or .glb");
}

}  // namespace cg::import::detail
