#pragma once
// Draws evaluated frames of one Scene with OpenGL's fixed-function pipeline fed from VBOs: the
// only code that calls GL (with gpu_mesh / gpu_texture). The window and the headless path use it
// unchanged, so a frame at time t looks the same in both.
//
// Contract: construct and use only with a current GL context (2.1 compatibility or later); the
// Scene must outlive the Renderer. Each distinct mesh and texture is uploaded once, however many
// models use it. Every frame drawn is an evaluation of that Scene (anim::Animator or evaluate):
// the world matrix of a model that does not move is taken to be the same in all of them.
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "anim/evaluate.hpp"
#include "cull/frustum.hpp"
#include "cull/sphere_tree.hpp"
#include "render/gpu_mesh.hpp"
#include "render/frame_stats.hpp"
#include "render/gpu_texture.hpp"
#include "render/options.hpp"
#include "render/view_setup.hpp"
#include "scene/scene.hpp"

namespace cg::render {

class Renderer {
 public:
  explicit Renderer(const scene::Scene& scene);

  // Clears the viewport and draws `frame` (the scene evaluated at some t); says what it drew.
  FrameStats draw(const anim::Frame& frame, const ViewSetup& view, const RenderOptions& options);

  // Things the renderer had to drop (e.g. lights beyond what GL offers), once each.
  const std::vector<std::string>& warnings() const { return warnings_; }
  std::size_t uploaded_mesh_count() const { return meshes_.size(); }
  std::size_t uploaded_texture_count() const { return textures_.size(); }
  // The uploaded mesh of Scene::meshes[index] (for passes that draw models their own way:
  // picking, highlight).
  const GpuMesh& mesh(std::size_t index) const { return meshes_[index]; }

 private:
  void set_up_lights(bool lit, std::uint32_t lights_off);
  void draw_axes() const;
  void draw_paths(const anim::Frame& frame, const glm::mat4& view);
  FrameStats draw_models(const anim::Frame& frame, const ViewSetup& view,
                         const RenderOptions& options, bool lit);
  // Sets bit i of visible_ for every frame.items[i] not outside `frustum`: the models that never
  // move through tree_ (built from the first frame that has them), the others one by one.
  void mark_visible(const anim::Frame& frame, const cull::Frustum& frustum);
  // drawn_: the models in view, in the frame's order: the same models, in the same order, as
  // testing each against the frustum, so culling never changes the picture.
  void collect_visible(const anim::Frame& frame, const cull::Frustum& frustum);

  const scene::Scene& scene_;
  std::vector<GpuMesh> meshes_;
  std::vector<cull::Sphere> mesh_spheres_;  // per mesh, in the mesh's own space
  std::unique_ptr<cull::SphereTree> tree_;  // world spheres of the models that never move
  std::size_t tree_items_ = 0;              // the frames' item count tree_ was built for
  std::vector<std::uint32_t> tested_alone_;  // items tree_ does not hold (they move, or are odd)
  std::vector<std::uint64_t> visible_;       // bit i: frame.items[i] is drawn
  std::vector<std::uint32_t> drawn_;         // the set bits of visible_, in order
  std::vector<GpuTexture> textures_;
  std::unordered_map<const scene::TimedTranslate*, std::vector<glm::vec3>> path_lines_;
  std::vector<std::string> warnings_;
  int max_lights_ = 8;
};

}  // namespace cg::render
