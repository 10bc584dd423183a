#pragma once
// Finds and loads the model and texture files a scene names.
//
// A relative name is looked for in the scene file's folder, then in the working directory; in
// each, a model `x.3d` also matches `x.3d.indexed` when only that exists, and a name written with
// Windows backslashes is also tried with slashes. An absolute name is looked for only where it
// says. Each distinct file (by canonical path) is read once and gets one entry in
// Scene::meshes / Scene::textures, however many models name it, under whatever spelling.
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "cg/error.hpp"
#include "scene/load_context.hpp"
#include "scene/scene.hpp"

namespace cg::scene {

class AssetResolver {
 public:
  // `scene` and `ctx` must outlive the resolver; the scene's meshes and textures are appended to,
  // and what the files' readers warn of goes through ctx (under its cap on warnings).
  AssetResolver(const std::string& scene_file, const LoadOptions& options, Scene& scene, const LoadContext& ctx);

  // Index into Scene::meshes of the model file named `name` at `where`, reading it the first
  // time. Throws UserError at `where` when no candidate exists (listing every place looked in)
  // or when the file is malformed (its reader's message, prefixed with the model's name).
  // `layout` names the file's layout (cg/model_io.hpp; empty: LoadOptions::model_layout, else told
  // by content); how a file in another group's layout was read becomes a warning at `where`.
  std::size_t mesh(const std::string& name, const SourcePos& where, const std::string& layout = {});
  // The same for textures (read with cg::read_image).
  int texture(const std::string& name, const SourcePos& where);

  // What one model file draws: for the project's formats, its one mesh (as mesh() gives it);
  // for the files cg/import.hpp reads (by extension: .glb .gltf .ply .stl .obj), one part per
  // material of the file, each with its own entry in Scene::meshes and the file's material and
  // texture (embedded images become Scene::textures of their own; image files are read as
  // texture() reads them, and one that is missing is a warning). Read once per file.
  struct ModelPart {
    std::size_t mesh = 0;
    int texture = -1;
    std::optional<Material> material;  // none: the file gives none
    bool colour_given = true;
  };
  std::vector<ModelPart> model_parts(const std::string& name, const SourcePos& where, const std::string& layout = {});

 private:
  struct Found {
    std::string path;       // as it will be opened
    std::string canonical;  // the dedupe key
  };
  // Indices of assets already resolved: by canonical path, and by name as written (a name
  // resolves the same way throughout one load, so it is looked up on disk once: a scene of
  // 10 000 models naming one file stats it once).
  struct Cache {
    std::unordered_map<std::string, std::size_t> by_canonical;
    std::unordered_map<std::string, std::size_t> by_name;
  };
  Found find(const std::string& name, bool model, const SourcePos& where) const;
  std::vector<std::string> candidates(const std::string& name, bool model) const;
  // The index in `assets` of `name`, appending it (filled by `read`) the first time.
  template <typename Asset, typename Read>
  std::size_t resolve(const std::string& name, const SourcePos& where, bool model, Cache& cache,
                      std::vector<Asset>& assets, Read read);

  std::string scene_dir_;
  LoadOptions options_;
  Scene& scene_;
  const LoadContext& ctx_;
  Cache meshes_;
  Cache textures_;
  std::vector<std::vector<ModelPart>> imported_;  // indexed like the Cache entries below
  Cache imports_;
};

}  // namespace cg::scene
