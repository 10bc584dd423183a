#pragma once
// A bounding-sphere hierarchy over models that never move, so that culling a frame costs about as
// much as what is in view rather than as the whole scene: a subtree wholly outside a plane of the
// frustum is skipped, one wholly inside every plane is kept without testing its models.
//
// Invariant the renderer relies on: visible() marks exactly the entries for which
// frustum.outside(entry.sphere) is false, the same answer as testing each one. A node encloses
// its entries' spheres with room to spare, and is called outside only with more slack than an
// entry's own test allows, so rounding never makes the two disagree; entries are tested one by
// one wherever a node straddles a plane. Entries that are empty or not finite are not held (the
// caller tests those itself).
#include <cstdint>
#include <vector>

#include "cull/frustum.hpp"

namespace cg::cull {

// Sets bit `item` of a list of marks (bit i is marks[i / 64] >> (i % 64)).
inline void set_mark(std::vector<std::uint64_t>& marks, std::uint32_t item) {
  marks[item / 64] |= std::uint64_t{1} << (item % 64);
}

struct TreeEntry {
  std::uint32_t item = 0;  // the caller's index (a frame's draw item)
  Sphere sphere;           // in world space
};

class SphereTree {
 public:
  SphereTree() = default;
  // Holds every entry whose sphere is non-empty and finite; the rest are dropped (see held()).
  explicit SphereTree(std::vector<TreeEntry> entries);

  // Sets the mark of `item` (set_mark) for every held entry not outside `frustum`. `marks` must
  // have room for every held item's bit.
  void visible(const Frustum& frustum, std::vector<std::uint64_t>& marks) const;

  // Whether the tree holds item `item`, for the caller's loop over what it must test itself.
  bool held(std::uint32_t item) const;
  std::size_t size() const { return entries_.size(); }

 private:
  struct Node {
    Sphere bounds;
    std::uint32_t first = 0, count = 0;  // entries_[first, first + count) lie below this node
    std::uint32_t left = 0;              // children left and left + 1; 0 for a leaf
  };
  void build(std::uint32_t node, std::uint32_t first, std::uint32_t count);

  std::vector<TreeEntry> entries_;  // reordered so every node's entries are contiguous
  std::vector<Node> nodes_;         // nodes_[0] is the root when there are entries
  std::vector<std::uint64_t> held_;
};

}  // namespace cg::cull
