#pragma once
// The scene as the panel lists it: one line of text per transform, model and light, the group
// tree's child lists, and the length of the scene's cycle for the time scrubber. Pure functions
// of a Scene, no GL and no ImGui, so they are unit-tested.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace cg::view {

// children[g]: the groups whose parent is g, in document order.
std::vector<std::vector<int>> group_children(const scene::Scene& scene);

// "group 3: 2 models, 1 group (earth.png)": what it holds directly, and the texture (else the
// file) of the first model in its subtree.
std::string group_text(const scene::Scene& scene, int group);
// What tells a model apart at a glance: its texture's file name when it has one, else its model
// file's ("venus.png", "planet.3d"), without folders.
std::string model_hint(const scene::Scene& scene, const scene::Model& model);
// The model_hint of the first model in `group`'s subtree (document order); empty when it has none.
std::string group_hint(const scene::Scene& scene, int group);
// "translate 1 2 3", "rotate 30° about 0 1 0", "scale 2 2 2",
// "rotate 360° every 10 s about 0 1 0", "translate along 8 points, a lap every 10 s, aligned".
std::string transform_text(const scene::Transform& transform);
std::string point_text(const glm::vec3& p);
// "planet.3d: 760 triangles" and its details: the file read, material, texture.
std::string model_text(const scene::Scene& scene, const scene::Model& model);
std::vector<std::string> model_details(const scene::Scene& scene, const scene::Model& model);
// "point at 0 10 0", "directional towards 1 1 0", "spot at 0 5 0 towards 0 -1 0, cutoff 30°".
std::string light_text(const scene::Light& light);
const char* light_type_name(scene::LightType type);

// The scene's cycle in seconds: the least common multiple of its timed transforms' periods when
// they are whole milliseconds and it is at most an hour, else the longest period; 0 when nothing
// in the scene moves.
double scene_cycle(const scene::Scene& scene);

}  // namespace cg::view
