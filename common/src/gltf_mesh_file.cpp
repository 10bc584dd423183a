#include "cg/gltf_mesh_file.hpp"

#include <filesystem>

#include "cg/error.hpp"
#include "cg/gltf.hpp"
#include "cg/input_file.hpp"
#include "cg/version.hpp"

namespace cg::gltf {

std::uint64_t write_mesh_file(const std::string& path, const Mesh& mesh) {
  if (mesh.triangle_count() == 0)
    throw UserError(SourcePos{path, 0}, "a glTF mesh needs at least one triangle");
  Document doc(std::string("cg-toolchain generator ") + kVersion);
  const std::string name = std::filesystem::path(path).stem().string();
  const MeshAccessors a = add_mesh(doc, mesh);
  const int material = doc.push("materials", material_json(doc, FixedMaterial{}, -1, false, glm::vec3(1.0f),
                                                           "the course's default material"));
  Json attributes = {{"POSITION", a.position}, {"NORMAL", a.normal}};
  if (a.texcoord >= 0) attributes["TEXCOORD_0"] = a.texcoord;
  const int gl_mesh = doc.push(
      "meshes", {{"name", name},
                 {"primitives", Json::array({{{"attributes", attributes},
                                              {"indices", a.indices},
                                              {"material", material},
                                              {"mode", kTriangles}}})}});
  const int node = doc.push("nodes", {{"name", name}, {"mesh", gl_mesh}});
  doc.json["scene"] = doc.push("scenes", {{"nodes", Json::array({node})}});
  std::uint64_t bytes = 0;
  // The .bin beside a .gltf is never a file the run read (the generator's patch file, say).
  const auto never_an_input = [](const std::string& file) {
    if (const std::string read = input_read_as(file); !read.empty())
      throw UserError(SourcePos{file, 0}, "is " + read + " of this run; an output never overwrites an input");
  };
  for (const std::string& file : write_gltf(doc, path, never_an_input)) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(file, ec);
    if (!ec) bytes += size;
  }
  return bytes;
}

}  // namespace cg::gltf
