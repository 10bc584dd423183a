// The scene module's stand-in for common/src/import/assimp_import.cpp: the engine reads PLY, STL
// and OBJ models through assimp, which the module does not hold.
//  - OBJ: read by the project's own OBJ reader (the one that checks every OBJ before assimp reads
//    it in the engine): its triangles, texture coordinates and normals, smooth normals where the
//    file has none, as one part without a material. A material library it names is not read: a
//    warning says so, and the model is drawn in the scene's colours.
//  - PLY, STL: an error that says so and what to do, at the <model> that names it.
#include <string_view>

#include "../../common/src/import/import_parts.hpp"
#include "cg/mesh_normals.hpp"
#include "cg/model_io.hpp"

namespace cg::import::detail {

namespace {

// True when a line of `text` starts (after blanks) with the OBJ statement `key`.
bool has_statement(std::string_view text, std::string_view key) {
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find_first_of("\r\n", at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(at, end - at);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    const bool starts = line.size() > key.size() && line.substr(0, key.size()) == key;
    if (starts && (line[key.size()] == ' ' || line[key.size()] == '\t')) return true;
    at = end + 1;
  }
  return false;
}

Model read_obj(std::span<const std::uint8_t> bytes, const std::string& name) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  Mesh mesh = parse_model_as(text, name, "obj").mesh;
  if (!mesh.indexed()) mesh = weld_identical(mesh);
  fill_smooth_normals(mesh);
  Model model;
  model.parts.push_back(Part{std::move(mesh), -1});
  if (has_statement(text, "mtllib") || has_statement(text, "usemtl"))
    model.warnings.push_back(name + ": warning: its materials (mtllib, usemtl) are not read by the web page, which "
                                    "reads OBJ without assimp; drawn in the scene's colours");
  return model;
}

}  // namespace

Model read_with_assimp(std::span<const std::uint8_t> bytes, Format format, const std::string& name) {
  if (format == Format::kObj) return read_obj(bytes, name);
  const char* kind = format == Format::kPly ? "PLY" : "STL";
  fail(name, std::string(kind) +
                 " models are read through assimp, which the web page does not hold; open this scene with the "
                 "engine, or convert the model to .3d or .glb");
}

}  // namespace cg::import::detail
