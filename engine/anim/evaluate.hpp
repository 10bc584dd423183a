#pragma once
// The scene at time t: a pure function. The same (scene, t) always gives the same frame, whatever
// was evaluated before, so the window, the headless renderer and the tests agree.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "anim/path_frames.hpp"
#include "cg/bulk_memory.hpp"
#include "scene/scene.hpp"

namespace cg::anim {

struct DrawItem {
  glm::mat4 world{1.0f};
  std::size_t mesh = 0;
  int texture = -1;
  const scene::Material* material = nullptr;  // points into the Scene; valid while it lives
  const scene::Model* model = nullptr;        // likewise
  std::size_t group = 0;
  // False only where an Animator found no timed transform on the group's path from the root:
  // `world` is then the same at every t (the renderer keeps such models in a culling tree).
  bool moves = true;
};

// A Catmull-Rom path to draw: its points are in the space of `world` (the group's frame just
// before the timed translate applies).
struct PathInstance {
  glm::mat4 world{1.0f};
  const scene::TimedTranslate* path = nullptr;
};

// Lists of one frame, rewritten every frame: kept out of the brk heap (cg::MappedAllocator).
struct Frame {
  MappedVector<DrawItem> items;
  MappedVector<PathInstance> paths;
};

// The matrix of one transform at time t (seconds). Timed parts reduce t modulo their period in
// double precision first, so t = 1e6 s is as exact as t = 0. An aligned path's frames
// (PathFrames) are integrated afresh on each call: for many times, use an Animator, which
// integrates each path once.
glm::mat4 transform_matrix(const scene::Transform& transform, double t);

// transform_matrix(transform, t) for many times t: an aligned path's frames are integrated once,
// when it is built. The same t gives the same matrix as transform_matrix, bit for bit. The
// Transform must outlive it.
class TransformAt {
 public:
  explicit TransformAt(const scene::Transform& transform);
  glm::mat4 operator()(double t) const;

 private:
  const scene::Transform& transform_;
  std::vector<PathFrames> frames_;  // one for an aligned path, none otherwise
};

// Evaluates one Scene at any time, quickly: built once, it has every run of consecutive static
// transforms of a group multiplied into one matrix, so a frame costs one product per run and per
// timed transform. The Scene must outlive it and not change while it lives.
class Animator {
 public:
  explicit Animator(const scene::Scene& scene);
  // Fills `out` (reusing its storage) with every model's world matrix at time t.
  void evaluate(double t, Frame& out);
  // After evaluate(t, ...): the world matrix of every group at that t, indexed as scene.groups
  // (a group's models are drawn with it; its children start from it).
  const MappedVector<glm::mat4>& group_world() const { return group_world_; }

 private:
  struct Step {
    glm::mat4 fixed{1.0f};                     // a run of static transforms, or unused
    const scene::Transform* timed = nullptr;   // a timed rotate or translate, or null
    glm::vec3 axis{0.0f, 1.0f, 0.0f};          // a timed rotate's axis, made unit once
    int frames = -1;                           // an aligned path's index into path_frames_
  };
  const scene::Scene& scene_;
  MappedVector<Step> steps_;             // every group's, in group order
  std::vector<std::uint32_t> first_step_;  // group g's steps are [first_step_[g], first_step_[g + 1])
  std::vector<PathFrames> path_frames_;  // one per aligned path, integrated once
  MappedVector<glm::mat4> group_world_;
  std::vector<bool> group_moves_;        // a timed transform on the path from the root
  std::size_t model_count_ = 0;  // what one frame holds: evaluate() reserves it
  std::size_t path_count_ = 0;
};

// The same as Animator(scene).evaluate(t, out), for one-off evaluations.
void evaluate(const scene::Scene& scene, double t, Frame& out);
Frame evaluate(const scene::Scene& scene, double t);

// Samples a path's closed loop into `samples` points (in the path's own space).
std::vector<glm::vec3> path_polyline(const scene::TimedTranslate& path, int samples = 200);

// The world-space bounds of everything drawn at time t (empty if nothing is).
Bounds world_bounds(const scene::Scene& scene, double t);

}  // namespace cg::anim
