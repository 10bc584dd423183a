#include "platform/live_scene.hpp"

#include <cstdio>
#include <new>
#include <stdexcept>

#include "cg/error.hpp"
#include "cg/text.hpp"
#include "view/selection.hpp"

namespace cg::platform {

LiveScene::LiveScene(scene::Scene&& loaded, scene::LoadOptions options)
    : options_(std::move(options)),
      scene_(std::make_unique<scene::Scene>(std::move(loaded))),
      renderer_(std::make_unique<render::Renderer>(*scene_)),
      animator_(std::make_unique<anim::Animator>(*scene_)) {
  collect_warnings();
  watch_files();
}

void LiveScene::watch_files() {
  std::vector<std::string> files = {scene_->file};
  for (const scene::MeshAsset& m : scene_->meshes) files.push_back(m.path);
  for (const scene::TextureAsset& t : scene_->textures) files.push_back(t.path);
  watcher_.watch(files);
}

void LiveScene::collect_warnings() {
  warnings_ = scene_->warnings;
  warnings_.insert(warnings_.end(), renderer_->warnings().begin(), renderer_->warnings().end());
}

LiveScene::Outcome LiveScene::update(double now_seconds, view::Viewer& viewer) {
  const FileWatcher::Changes changes = watcher_.poll();
  // While the files are broken, any change beside them may be the fix (a model file created).
  if (changes.watched || (reload_.broken() && changes.folder)) reload_.file_changed(now_seconds);
  if (!reload_.due(now_seconds)) return Outcome::kNothing;

  std::string error;
  try {
    auto fresh = std::make_unique<scene::Scene>(scene::load_scene(scene_->file, options_));
    auto renderer = std::make_unique<render::Renderer>(*fresh);
    auto animator = std::make_unique<anim::Animator>(*fresh);
    const view::SelectionPath selected = view::path_of(*scene_, viewer.selection());
    // Old objects go before the scene they point into.
    renderer_ = std::move(renderer);
    animator_ = std::move(animator);
    scene_ = std::move(fresh);
    viewer.keep_selection(view::resolve(*scene_, selected));
    viewer.scene_reloaded(scene_->camera);
  } catch (const UserError& e) {
    error = e.what();
  } catch (const std::bad_alloc&) {
    error = scene_->file + ": out of memory while reloading";
  } catch (const std::exception& e) {
    error = scene_->file + ": " + e.what();
  }
  if (!error.empty()) {
    if (error != reload_.error())
      std::fprintf(stderr, "engine: reload failed, still showing the last good scene: %s\n", message_line(error).c_str());
    reload_.failed(error);
    return Outcome::kFailed;
  }
  reload_.succeeded();
  collect_warnings();
  watch_files();
  for (const std::string& w : warnings_) std::fprintf(stderr, "%s\n", message_line(w).c_str());
  std::printf("reloaded %s\n", shown_path(scene_->file).c_str());
  return Outcome::kReloaded;
}

}  // namespace cg::platform
