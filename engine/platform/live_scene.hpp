#pragma once
// The window's scene and everything built from it (its GL buffers and textures, its animator),
// reloaded as a whole when the scene file or a model or texture it names changes on disk.
//
// Contract: construct, update and release_gl() with the window's GL context current. A reload
// builds the new scene, renderer and animator completely before it replaces the old ones, so a
// file that does not load (or that the GL cannot take) leaves the last good scene in use and
// its message in reload().error() until a load succeeds. Nothing here ends the program.
#include <memory>
#include <string>
#include <vector>

#include "anim/evaluate.hpp"
#include "platform/file_watcher.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "view/live_reload.hpp"
#include "view/viewer.hpp"

namespace cg::platform {

class LiveScene {
 public:
  // Takes over `loaded`, a scene already loaded from loaded.file with `options` (a reload uses them too).
  explicit LiveScene(scene::Scene&& loaded, scene::LoadOptions options = {});

  scene::Scene& scene() { return *scene_; }
  const render::Renderer& renderer() const { return *renderer_; }
  render::Renderer& renderer() { return *renderer_; }
  anim::Animator& animator() { return *animator_; }
  // The scene's load warnings and the renderer's, for the panel.
  const std::vector<std::string>& warnings() const { return warnings_; }
  const view::LiveReload& reload() const { return reload_; }

  enum class Outcome { kNothing, kReloaded, kFailed };
  // Looks at the files (cheap: no waiting), reloads when due at `now_seconds`, and carries the
  // viewer over to the new scene: camera, time and switches stay, the selection stays where its
  // place in the tree still exists. Messages go to stdout (reloaded) and stderr (failed, once
  // per distinct error).
  Outcome update(double now_seconds, view::Viewer& viewer);

  // Frees the GL objects while the context still exists; nothing else may be called after.
  void release_gl() { renderer_.reset(); }

 private:
  void watch_files();
  void collect_warnings();

  scene::LoadOptions options_;
  std::unique_ptr<scene::Scene> scene_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<anim::Animator> animator_;
  std::vector<std::string> warnings_;
  FileWatcher watcher_;
  view::LiveReload reload_;
};

}  // namespace cg::platform
