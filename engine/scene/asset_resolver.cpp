#include "scene/asset_resolver.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <climits>
#include <filesystem>

#include "cg/image.hpp"
#include "cg/import.hpp"
#include "cg/input_file.hpp"
#include "cg/model_io.hpp"
#include "cg/text.hpp"

namespace cg::scene {

namespace fs = std::filesystem;

AssetResolver::AssetResolver(const std::string& scene_file, const LoadOptions& options, Scene& scene,
                             const LoadContext& ctx)
    : scene_dir_(fs::path(scene_file).parent_path().string()), options_(options), scene_(scene), ctx_(ctx) {}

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
  const char* kind = model ? "model" : "texture";
  // Longer than any path the system opens: say so, rather than list places that cannot exist.
  if (name.size() > PATH_MAX)
    throw UserError(where, std::string(kind) + " file name " + cg::quoted(name) + " is " + grouped(name.size()) +
                               " bytes long; a path holds at most " + std::to_string(PATH_MAX));
  const std::vector<std::string> places = candidates(name, model);
  std::string not_regular;  // the first place that exists but is not a regular file, in words
  for (const std::string& place : places) {
    struct stat info {};
    if (::stat(place.c_str(), &info) != 0) continue;
    if (!S_ISREG(info.st_mode)) {
      if (not_regular.empty()) not_regular = cg::shown_path(place) + " is " + non_regular_kind(info.st_mode);
      continue;
    }
    std::error_code ec;
    fs::path canonical = fs::canonical(place, ec);
    return Found{place, ec ? place : canonical.string()};
  }
  if (!not_regular.empty())
    throw UserError(where, std::string(kind) + " file " + cg::quoted(name) + ": " + not_regular + ", not a file");
  std::string list;
  for (const std::string& place : places) list += (list.empty() ? "" : ", ") + cg::shown_path(place);
  throw UserError(where, std::string(kind) + " file " + cg::quoted(name) + " not found; looked for " + list);
}

template <typename Asset, typename Read>
std::size_t AssetResolver::resolve(const std::string& name, const SourcePos& where, bool model, Cache& cache,
                                   std::vector<Asset>& assets, Read read) {
  if (const auto it = cache.by_name.find(name); it != cache.by_name.end()) return it->second;
  const Found found = find(name, model, where);
  if (const auto it = cache.by_canonical.find(found.canonical); it != cache.by_canonical.end()) {
    cache.by_name.emplace(name, it->second);
    return it->second;
  }
  Asset asset;
  asset.path = found.path;
  if (options_.read_assets) {
    try {
      read(asset);
    } catch (const UserError& e) {
      throw UserError(where, std::string(model ? "model " : "texture ") + cg::quoted(name) + ": " + e.what());
    }
  }
  assets.push_back(std::move(asset));
  const std::size_t index = assets.size() - 1;
  cache.by_canonical.emplace(found.canonical, index);
  cache.by_name.emplace(name, index);
  return index;
}

std::size_t AssetResolver::mesh(const std::string& name, const SourcePos& where, const std::string& layout) {
  return resolve(name, where, true, meshes_, scene_.meshes, [&](MeshAsset& asset) {
    ModelReading read = read_model_file_as(asset.path, layout.empty() ? options_.model_layout : layout);
    asset.mesh = std::move(read.mesh);
    asset.bounds = bounds_of(asset.mesh);
    if (!read.note.empty()) ctx_.add_warning(where.str() + ": warning: " + read.note);
  });
}

int AssetResolver::texture(const std::string& name, const SourcePos& where) {
  return static_cast<int>(resolve(name, where, false, textures_, scene_.textures,
                                  [](TextureAsset& asset) { asset.image = read_image(asset.path); }));
}

std::vector<AssetResolver::ModelPart> AssetResolver::model_parts(const std::string& name, const SourcePos& where,
                                                                 const std::string& layout) {
  if (const auto it = imports_.by_name.find(name); it != imports_.by_name.end()) return imported_[it->second];
  const Found found = find(name, true, where);
  const std::optional<import::Format> format = import::format_for_path(found.path);
  if (!format) {
    ModelPart only;
    only.mesh = mesh(name, where, layout);
    return {only};
  }
  if (const auto it = imports_.by_canonical.find(found.canonical); it != imports_.by_canonical.end()) {
    imports_.by_name.emplace(name, it->second);
    return imported_[it->second];
  }
  std::vector<ModelPart> parts;
  if (!options_.read_assets) {
    scene_.meshes.push_back(MeshAsset{found.path, {}, {}});
    parts.emplace_back().mesh = scene_.meshes.size() - 1;
  } else {
    import::Model model;
    try {
      model = import::read_model(found.path, *format);
    } catch (const UserError& e) {
      throw UserError(where, "model " + cg::quoted(name) + ": " + e.what());
    }
    for (const std::string& w : model.warnings) ctx_.add_warning(where.str() + ": " + w);
    std::vector<int> textures;  // per imported texture: its index in Scene::textures, or -1
    for (import::Texture& t : model.textures) {
      if (t.file.empty()) {
        scene_.textures.push_back(TextureAsset{t.name, std::move(t.image)});
        textures.push_back(static_cast<int>(scene_.textures.size() - 1));
        continue;
      }
      std::error_code ec;
      if (!fs::is_regular_file(t.file, ec)) {
        ctx_.add_warning(where.str() + ": warning: model " + cg::quoted(name) + " names the texture " +
                                  cg::quoted(t.file) + ", which does not exist; drawn without it");
        textures.push_back(-1);
        continue;
      }
      textures.push_back(texture(fs::absolute(t.file, ec).string(), where));
    }
    for (std::size_t k = 0; k < model.parts.size(); ++k) {
      import::Part& part = model.parts[k];
      MeshAsset asset;
      asset.path = model.parts.size() > 1 ? found.path + "#" + std::to_string(k) : found.path;
      asset.bounds = bounds_of(part.mesh);
      asset.mesh = std::move(part.mesh);
      scene_.meshes.push_back(std::move(asset));
      ModelPart p;
      p.mesh = scene_.meshes.size() - 1;
      if (part.material >= 0) {
        const import::Material& m = model.materials[static_cast<std::size_t>(part.material)];
        p.material = Material{m.colour.diffuse, m.colour.ambient, m.colour.specular, m.colour.emissive,
                              m.colour.shininess};
        p.colour_given = m.colour.colour_given;
        if (m.texture >= 0) p.texture = textures[static_cast<std::size_t>(m.texture)];
      }
      parts.push_back(p);
    }
  }
  imported_.push_back(parts);
  imports_.by_canonical.emplace(found.canonical, imported_.size() - 1);
  imports_.by_name.emplace(name, imported_.size() - 1);
  return parts;
}

}  // namespace cg::scene
