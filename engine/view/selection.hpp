#pragma once
// What the user has selected in the scene (a group, with everything under it, or one model) and
// what follows from it for a frame: which drawn items to highlight, where the selection's centre
// is. Plain data and pure functions, no GL.
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "anim/evaluate.hpp"
#include "scene/scene.hpp"

namespace cg::view {

// Invariant: group == -1 means nothing is selected (and model is -1); otherwise group indexes
// Scene::groups, and model is -1 (the whole group and its subgroups) or indexes its models.
struct Selection {
  int group = -1;
  int model = -1;

  bool empty() const { return group < 0; }
  bool operator==(const Selection&) const = default;
};

// The selection of drawn item `item` of `frame` (the model it draws).
Selection selection_of_item(const scene::Scene& scene, const anim::Frame& frame, std::size_t item);

// True when `group` is `ancestor` or lies below it.
bool group_within(const scene::Scene& scene, int group, int ancestor);

// Indices into frame.items of the items the selection covers (in order).
std::vector<std::size_t> selected_items(const scene::Scene& scene, const anim::Frame& frame,
                                        const Selection& selection);

// The centre of the world-space box around every model the selection covers, in this frame;
// nullopt when it covers nothing drawn.
std::optional<glm::vec3> selection_centre(const scene::Scene& scene, const anim::Frame& frame,
                                          const Selection& selection);

// Where a selection sits in the tree, independent of group numbering: the child ordinals from
// the root down, and the model's index and file. Used to carry a selection across a reload.
struct SelectionPath {
  std::vector<int> child_ordinals;  // empty with valid == true: the root group
  int model = -1;
  std::string model_file;
  bool valid = false;
};
SelectionPath path_of(const scene::Scene& scene, const Selection& selection);
// The selection at `path` in `scene`, or an empty one where that place (or, for a model, a model
// of that file at that index) no longer exists.
Selection resolve(const scene::Scene& scene, const SelectionPath& path);

// For the terminal and the panel, by what tells it apart (its texture, else its model file, as
// group_hint and model_hint give them) and its place: "group 4 (venus.png) solar.xml:71",
// "model 0 of group 4 (venus.png) solar.xml:73", or "nothing".
std::string describe(const scene::Scene& scene, const Selection& selection);

}  // namespace cg::view
