#include "scene/asset_resolver.hpp"

#include <algorithm>
#include <filesystem>

#include "cg/image.hpp"
#include "cg/model_io.hpp"
#include "cg/text.hpp"

namespace cg::scene {

namespace fs = std::filesystem;

AssetResolver::AssetResolver(const std::string& scene_file, const LoadOptions& options, Scene& scene)
    : scene_dir_(fs::path(scene_file).parent_path().string()), options_(options), scene_(scene) {}

std::vector<std::string> AssetResolver::candidates(const std::string& name, bool model) const {
  std::vector<std::string> spellings{name};
  if (name.find('\\') != std::string::npos) {
    std::string slashed = name;
    std::replace(slashed.begin(), slashed.end(), '\\', '/');
    spellings.push_back(slashed);
  }
  std::vector<fs::path> folders;
  if (!fs::path(name).is_absolute()) {
    folders.push_back(scene_dir_.empty() ? fs::path(".") : fs::path(scene_dir_));
    std::error_code ec;
    const fs::path cwd = fs::current_path(ec);
    if (!ec && !fs::equivalent(folders.front(), cwd, ec)) folders.push_back(cwd);
  } else {
    folders.emplace_back();
  }
  std::vector<std::string> out;
  auto add = [&out](const fs::path& p) {
    const std::string s = p.string();
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  };
  for (const fs::path& folder : folders) {
    for (const std::string& spelling : spellings) {
      const fs::path p = folder.empty() ? fs::path(spelling) : folder / spelling;
      add(p);
      if (model && !spelling.ends_with(".indexed")) add(fs::path(p.string() + ".indexed"));
    }
  }
  return out;
}

AssetResolver::Found AssetResolver::find(const std::string& name, bool model, const SourcePos& where) const {
  const std::vector<std::string> places = candidates(name, model);
  for (const std::string& place : places) {
    std::error_code ec;
    if (!fs::is_regular_file(place, ec)) continue;
    fs::path canonical = fs::canonical(place, ec);
    return Found{place, ec ? place : canonical.string()};
  }
  std::string list;
  for (const std::string& place : places) list += (list.empty() ? "" : ", ") + place;
  throw UserError(where, std::string(model ? "model" : "texture") + " file " + cg::quoted(name) +
                             " not found; looked for " + list);
}

std::size_t AssetResolver::mesh(const std::string& name, const SourcePos& where) {
  if (const auto it = mesh_names_.find(name); it != mesh_names_.end()) return it->second;
  const Found found = find(name, true, where);
  if (const auto it = meshes_.find(found.canonical); it != meshes_.end()) {
    mesh_names_.emplace(name, it->second);
    return it->second;
  }
  MeshAsset asset;
  asset.path = found.path;
  if (options_.read_assets) {
    try {
      asset.mesh = read_model_file(found.path);
    } catch (const UserError& e) {
      throw UserError(where, "model " + cg::quoted(name) + ": " + e.what());
    }
    asset.bounds = bounds_of(asset.mesh);
  }
  scene_.meshes.push_back(std::move(asset));
  meshes_.emplace(found.canonical, scene_.meshes.size() - 1);
  mesh_names_.emplace(name, scene_.meshes.size() - 1);
  return scene_.meshes.size() - 1;
}

int AssetResolver::texture(const std::string& name, const SourcePos& where) {
  if (const auto it = texture_names_.find(name); it != texture_names_.end()) return it->second;
  const Found found = find(name, false, where);
  if (const auto it = textures_.find(found.canonical); it != textures_.end()) {
    texture_names_.emplace(name, it->second);
    return it->second;
  }
  TextureAsset asset;
  asset.path = found.path;
  if (options_.read_assets) {
    try {
      asset.image = read_image(found.path);
    } catch (const UserError& e) {
      throw UserError(where, "texture " + cg::quoted(name) + ": " + e.what());
    }
  }
  scene_.textures.push_back(std::move(asset));
  const int index = static_cast<int>(scene_.textures.size() - 1);
  textures_.emplace(found.canonical, index);
  texture_names_.emplace(name, index);
  return index;
}

}  // namespace cg::scene
