#include "cull/sphere_tree.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace cg::cull {

namespace {

// Entries a leaf holds at most.
constexpr std::uint32_t kLeafEntries = 8;
// Relative slack of a node's decisions: ten times an entry's own (frustum.cpp's 1e-4), so a node
// is outside only where each of its entries is, and wholly inside only where none can be outside,
// whatever the rounding of the two computations.
constexpr float kNodeSlack = 1e-3f;

bool finite(const Sphere& s) {
  return std::isfinite(s.centre.x) && std::isfinite(s.centre.y) && std::isfinite(s.centre.z) &&
         std::isfinite(s.radius);
}

float l1(const glm::vec3& v) { return std::abs(v.x) + std::abs(v.y) + std::abs(v.z); }

}  // namespace

SphereTree::SphereTree(std::vector<TreeEntry> entries) {
  entries.erase(std::remove_if(entries.begin(), entries.end(),
                               [](const TreeEntry& e) { return e.sphere.empty() || !finite(e.sphere); }),
                entries.end());
  entries_ = std::move(entries);
  if (entries_.empty()) return;
  std::uint32_t largest = 0;
  for (const TreeEntry& e : entries_) largest = std::max(largest, e.item);
  held_.assign(largest / 64 + 1, 0);
  for (const TreeEntry& e : entries_) set_mark(held_, e.item);
  nodes_.reserve(2 * (entries_.size() / kLeafEntries + 1));
  nodes_.emplace_back();
  build(0, 0, static_cast<std::uint32_t>(entries_.size()));
}

// Fills nodes_[node] for entries_[first, first + count) and builds its subtree. An inner node's
// two children are adjacent (left, left + 1); their subtrees follow them.
void SphereTree::build(std::uint32_t node, std::uint32_t first, std::uint32_t count) {
  const auto begin = entries_.begin() + first, end = begin + count;
  glm::vec3 low(INFINITY), high(-INFINITY), centre_low(INFINITY), centre_high(-INFINITY);
  for (auto e = begin; e != end; ++e) {
    low = glm::min(low, e->sphere.centre - e->sphere.radius);
    high = glm::max(high, e->sphere.centre + e->sphere.radius);
    centre_low = glm::min(centre_low, e->sphere.centre);
    centre_high = glm::max(centre_high, e->sphere.centre);
  }
  const glm::vec3 centre = 0.5f * (low + high);
  float radius = 0.0f;
  for (auto e = begin; e != end; ++e)
    radius = std::max(radius, glm::length(e->sphere.centre - centre) + e->sphere.radius);
  nodes_[node].bounds = {centre, radius * (1.0f + kNodeSlack)};
  nodes_[node].first = first, nodes_[node].count = count;
  if (count <= kLeafEntries) return;

  // Split at the median along the axis where the centres spread most.
  const glm::vec3 spread = centre_high - centre_low;
  const int axis = spread.x >= spread.y && spread.x >= spread.z ? 0 : (spread.y >= spread.z ? 1 : 2);
  const std::uint32_t half = count / 2;
  std::nth_element(begin, begin + half, end, [axis](const TreeEntry& a, const TreeEntry& b) {
    return a.sphere.centre[axis] < b.sphere.centre[axis];
  });
  const auto left = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[node].left = left;
  build(left, first, half);
  build(left + 1, first + half, count - half);
}

void SphereTree::visible(const Frustum& frustum, std::vector<std::uint64_t>& marks) const {
  if (nodes_.empty()) return;
  const std::array<glm::vec4, 6>& planes = frustum.planes();
  // Depth first; a median split keeps the depth under 32 for any 32-bit count of entries, and
  // the stack holds at most one node a level beside the one on top.
  std::array<std::uint32_t, 64> stack;
  std::size_t size = 0;
  stack[size++] = 0;
  while (size > 0) {
    const Node& node = nodes_[stack[--size]];
    const glm::vec3& c = node.bounds.centre;
    const float r = node.bounds.radius;
    bool inside = true, outside = false;
    for (const glm::vec4& p : planes) {
      const float d = p.x * c.x + p.y * c.y + p.z * c.z + p.w;
      const float slack = kNodeSlack * (r + l1(c) + std::abs(p.w));
      if (d < -(r + slack)) {
        outside = true;
        break;
      }
      if (!(d >= r + slack)) inside = false;  // NaN: not known to be inside
    }
    if (outside) continue;
    const auto first = entries_.begin() + node.first, end = first + node.count;
    if (inside) {
      for (auto e = first; e != end; ++e) set_mark(marks, e->item);
    } else if (node.left == 0) {
      for (auto e = first; e != end; ++e)
        if (!frustum.outside(e->sphere)) set_mark(marks, e->item);
    } else {
      stack[size++] = node.left + 1;
      stack[size++] = node.left;
    }
  }
}

bool SphereTree::held(std::uint32_t item) const {
  return item / 64 < held_.size() && (held_[item / 64] >> (item % 64) & 1u);
}

}  // namespace cg::cull
