#include "view/selection.hpp"

#include <algorithm>

#include "view/scene_outline.hpp"

namespace cg::view {

namespace {

bool valid(const scene::Scene& scene, const Selection& s) {
  if (s.group < 0 || s.group >= static_cast<int>(scene.groups.size())) return false;
  const auto& models = scene.groups[static_cast<std::size_t>(s.group)].models;
  return s.model >= -1 && s.model < static_cast<int>(models.size());
}

bool covers(const scene::Scene& scene, const Selection& s, const anim::DrawItem& item) {
  const int group = static_cast<int>(item.group);
  if (s.model < 0) return group_within(scene, group, s.group);
  if (group != s.group) return false;
  const auto& models = scene.groups[item.group].models;
  return item.model == &models[static_cast<std::size_t>(s.model)];
}

// The children of `group`, in document order (groups are stored in pre-order).
std::vector<int> children_of(const scene::Scene& scene, int group) {
  std::vector<int> out;
  for (std::size_t i = static_cast<std::size_t>(group) + 1; i < scene.groups.size(); ++i)
    if (scene.groups[i].parent == group) out.push_back(static_cast<int>(i));
  return out;
}

}  // namespace

Selection selection_of_item(const scene::Scene& scene, const anim::Frame& frame, std::size_t item) {
  if (item >= frame.items.size()) return {};
  const anim::DrawItem& d = frame.items[item];
  const auto& models = scene.groups[d.group].models;
  const auto index = d.model - models.data();
  if (index < 0 || index >= static_cast<std::ptrdiff_t>(models.size())) return {};
  return {static_cast<int>(d.group), static_cast<int>(index)};
}

bool group_within(const scene::Scene& scene, int group, int ancestor) {
  // Parents come before children, so walking up ends once the index falls below the ancestor.
  while (group > ancestor) group = scene.groups[static_cast<std::size_t>(group)].parent;
  return group == ancestor;
}

std::vector<std::size_t> selected_items(const scene::Scene& scene, const anim::Frame& frame,
                                        const Selection& selection) {
  std::vector<std::size_t> out;
  if (!valid(scene, selection)) return out;
  for (std::size_t i = 0; i < frame.items.size(); ++i)
    if (covers(scene, selection, frame.items[i])) out.push_back(i);
  return out;
}

std::optional<glm::vec3> selection_centre(const scene::Scene& scene, const anim::Frame& frame,
                                          const Selection& selection) {
  Bounds box;
  for (std::size_t i : selected_items(scene, frame, selection)) {
    const anim::DrawItem& item = frame.items[i];
    const Bounds world = transformed(scene.meshes[item.mesh].bounds, item.world);
    if (world.empty) continue;
    box.add(world.min);
    box.add(world.max);
  }
  if (box.empty) return std::nullopt;
  return box.centre();
}

SelectionPath path_of(const scene::Scene& scene, const Selection& selection) {
  SelectionPath path;
  if (!valid(scene, selection)) return path;
  for (int g = selection.group; g > 0;) {
    const int parent = scene.groups[static_cast<std::size_t>(g)].parent;
    const std::vector<int> siblings = children_of(scene, parent);
    path.child_ordinals.push_back(
        static_cast<int>(std::find(siblings.begin(), siblings.end(), g) - siblings.begin()));
    g = parent;
  }
  std::reverse(path.child_ordinals.begin(), path.child_ordinals.end());
  path.model = selection.model;
  if (selection.model >= 0)
    path.model_file = scene.groups[static_cast<std::size_t>(selection.group)]
                          .models[static_cast<std::size_t>(selection.model)].file;
  path.valid = true;
  return path;
}

Selection resolve(const scene::Scene& scene, const SelectionPath& path) {
  if (!path.valid || scene.groups.empty()) return {};
  int group = 0;
  for (int ordinal : path.child_ordinals) {
    const std::vector<int> children = children_of(scene, group);
    if (ordinal < 0 || ordinal >= static_cast<int>(children.size())) return {};
    group = children[static_cast<std::size_t>(ordinal)];
  }
  if (path.model < 0) return {group, -1};
  const auto& models = scene.groups[static_cast<std::size_t>(group)].models;
  if (path.model >= static_cast<int>(models.size()) ||
      models[static_cast<std::size_t>(path.model)].file != path.model_file)
    return {};
  return {group, path.model};
}

std::string describe(const scene::Scene& scene, const Selection& selection) {
  if (!valid(scene, selection)) return "nothing";
  const scene::Group& g = scene.groups[static_cast<std::size_t>(selection.group)];
  const std::string group = "group " + std::to_string(selection.group);
  if (selection.model < 0) {
    const std::string hint = group_hint(scene, selection.group);
    return group + (hint.empty() ? "" : " (" + hint + ")") + " " + g.where.str();
  }
  const scene::Model& m = g.models[static_cast<std::size_t>(selection.model)];
  return "model " + std::to_string(selection.model) + " of " + group + " (" + model_hint(scene, m) + ") " +
         m.where.str();
}

}  // namespace cg::view
