#pragma once
// The node tree of an export: one chain of nodes per group, in the groups' document order.
#include <functional>
#include <vector>

#include "cg/gltf.hpp"
#include "scene/scene.hpp"

namespace cg::gltf_export {

struct AnimatedNode {
  int node = -1;
  const scene::Transform* transform = nullptr;  // a TimedRotate or TimedTranslate
};

struct NodeTree {
  std::vector<int> roots;             // the scene's top-level nodes
  std::vector<AnimatedNode> animated;  // in document order
  std::size_t nodes = 0;
};

// Adds the groups' nodes to `doc`. A group's transforms become a chain, each node the child of
// the one before: static transforms merged into one node's TRS while that keeps their order
// (T R S then a translate or a scale is still T R S; a rotation after a non-uniform scale is
// not, and starts a new node), and one node per timed transform, holding its value at t = 0.
// Models hang on the chain's last node (its mesh when the group draws one model, child nodes
// when it draws several), as do the child groups. The chain's last node carries the group's
// index as extras.cg_group. `mesh_for` gives a model's glTF mesh, or -1
// for a model that is left out.
NodeTree add_group_nodes(gltf::Document& doc, const scene::Scene& scene,
                         const std::function<int(const scene::Model&)>& mesh_for);

}  // namespace cg::gltf_export
