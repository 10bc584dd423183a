#pragma once
// The meshes, materials and textures of an export, each made once and shared.
#include <map>
#include <tuple>
#include <vector>

#include "cg/gltf.hpp"
#include "scene/scene.hpp"

namespace cg::gltf_export {

// The sampler the engine's textures are drawn with (render/gpu_texture.cpp; a render test checks
// that they agree): repeat both ways, bilinear magnification and minification from the full image
// (the engine's default, as the staff's engine samples; --mipmaps is a viewing choice, not exported).
inline constexpr int kWrap = 10497;       // GL_REPEAT
inline constexpr int kMagFilter = 9729;   // GL_LINEAR
inline constexpr int kMinFilter = 9729;   // GL_LINEAR

class AssetExporter {
 public:
  // `unlit`: the scene has no lights, so the engine draws it unlit (materials get
  // KHR_materials_unlit with the colour the engine draws).
  AssetExporter(gltf::Document& doc, const scene::Scene& scene, bool unlit);

  // The glTF mesh that draws `model` (its file's vertex data with its material), made on first
  // use; -1 when the model's file has no triangles (glTF has no empty meshes).
  int mesh_for(const scene::Model& model);

  std::size_t meshes() const { return meshes_.size(); }
  std::size_t materials() const { return materials_.size(); }
  std::size_t textures() const { return textures_.size(); }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  int material_for(const scene::Model& model);
  int texture_for(int scene_texture);
  const gltf::MeshAccessors& accessors_for(std::size_t mesh);

  gltf::Document& doc_;
  const scene::Scene& scene_;
  bool unlit_;
  std::vector<bool> textured_;  // per scene mesh: drawn with a texture somewhere
  std::map<std::size_t, gltf::MeshAccessors> accessors_;
  std::map<std::pair<std::size_t, int>, int> meshes_;  // (scene mesh, material) -> glTF mesh
  std::vector<std::tuple<scene::Material, bool, int>> materials_;  // index = glTF material
  std::map<int, int> textures_;  // scene texture -> glTF texture
  int sampler_ = -1;
  std::vector<std::string> warnings_;
};

}  // namespace cg::gltf_export
