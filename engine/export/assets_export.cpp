#include "export/assets_export.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "cg/error.hpp"
#include "cg/fixed_material.hpp"
#include "cg/input_file.hpp"
#include "cg/png_write.hpp"
#include "cg/text.hpp"

namespace cg::gltf_export {

namespace {

using gltf::Json;

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// The texture as glTF can hold it: the file itself when it is a PNG or a JPEG (the two image
// formats of core glTF), else the decoded pixels encoded as PNG.

gltf::EmbeddedImage embeddable(const scene::TextureAsset& texture) {
  gltf::EmbeddedImage out;
  try {
    const std::string bytes = read_file(texture.path);
    const bool png = bytes.size() > 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0;
    const bool jpeg = bytes.size() > 3 && std::memcmp(bytes.data(), "\xFF\xD8\xFF", 3) == 0;
    if (png || jpeg) {
      out.bytes.assign(bytes.begin(), bytes.end());
      out.mime = png ? "image/png" : "image/jpeg";
      return out;
    }
  } catch (const UserError&) {
    // Unreadable now: the pixels read at load time are encoded below.
  }
  const Image& image = texture.image;
  if (image.width <= 0 || image.height <= 0) return out;
  encode_png(image, out.bytes);
  out.mime = "image/png";
  return out;
}

}  // namespace

AssetExporter::AssetExporter(gltf::Document& doc, const scene::Scene& scene, bool unlit)
    : doc_(doc), scene_(scene), unlit_(unlit), textured_(scene.meshes.size(), false) {
  for (const scene::Group& g : scene.groups)
    for (const scene::Model& m : g.models)
      if (m.texture >= 0 && m.mesh < textured_.size()) textured_[m.mesh] = true;
}

const gltf::MeshAccessors& AssetExporter::accessors_for(std::size_t mesh) {
  auto it = accessors_.find(mesh);
  if (it == accessors_.end())
    it = accessors_.emplace(mesh, gltf::add_mesh(doc_, scene_.meshes[mesh].mesh, textured_[mesh])).first;
  return it->second;
}

int AssetExporter::texture_for(int scene_texture) {
  if (scene_texture < 0) return -1;
  if (const auto it = textures_.find(scene_texture); it != textures_.end()) return it->second;
  const scene::TextureAsset& asset = scene_.textures[static_cast<std::size_t>(scene_texture)];
  gltf::EmbeddedImage image = embeddable(asset);
  int index = -1;
  if (image.bytes.empty()) {
    warnings_.push_back(asset.path + ": warning: texture has no pixels to embed; left out");
  } else {
    if (sampler_ < 0)
      sampler_ = doc_.push("samplers", {{"magFilter", kMagFilter}, {"minFilter", kMinFilter},
                                        {"wrapS", kWrap}, {"wrapT", kWrap}});
    const int source = doc_.add_image(std::move(image), file_name(asset.path));
    index = doc_.push("textures", {{"sampler", sampler_}, {"source", source}, {"name", file_name(asset.path)}});
  }
  textures_.emplace(scene_texture, index);
  return index;
}

int AssetExporter::material_for(const scene::Model& model) {
  const auto key = std::make_tuple(model.material, model.has_color, model.texture);
  const auto found = std::find(materials_.begin(), materials_.end(), key);
  if (found != materials_.end()) return static_cast<int>(found - materials_.begin());
  const scene::Material& m = model.material;
  const FixedMaterial fixed{m, model.has_color};
  const int texture = texture_for(model.texture);
  std::string name = model.has_color ? "colour" : "default";
  if (texture >= 0) name += " + " + file_name(scene_.textures[static_cast<std::size_t>(model.texture)].path);
  doc_.push("materials", gltf::material_json(doc_, fixed, texture, unlit_, unlit_colour(m, model.has_color, model.texture >= 0), name));
  materials_.push_back(key);
  return static_cast<int>(materials_.size() - 1);
}

int AssetExporter::mesh_for(const scene::Model& model) {
  const gltf::MeshAccessors& a = accessors_for(model.mesh);
  if (a.position < 0) {
    warnings_.push_back(model.where.str() + ": warning: " + cg::quoted(model.file) +
                        " has no triangles; glTF has no empty meshes, so it is left out");
    return -1;
  }
  const int material = material_for(model);
  const auto key = std::make_pair(model.mesh, material);
  if (const auto it = meshes_.find(key); it != meshes_.end()) return it->second;
  Json attributes = {{"POSITION", a.position}, {"NORMAL", a.normal}};
  if (a.texcoord >= 0) attributes["TEXCOORD_0"] = a.texcoord;
  const int index = doc_.push(
      "meshes", {{"name", file_name(scene_.meshes[model.mesh].path)},
                 {"primitives", Json::array({{{"attributes", attributes},
                                              {"indices", a.indices},
                                              {"material", material},
                                              {"mode", gltf::kTriangles}}})}});
  meshes_.emplace(key, index);
  return index;
}

}  // namespace cg::gltf_export
