#pragma once
// The course's Bezier patch file (".patch"):
//   <patch count>
//   <16 comma-separated control-point indices>      one line per patch
//   <control-point count>
//   <x>, <y>, <z>                                    one line per control point
// Invariant of a parsed PatchSet: every index is < points.size().
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "cg/mesh.hpp"

namespace cg {

struct PatchSet {
  // Row-major: patch[4 * row + column]; row follows u, column follows v.
  std::vector<std::array<std::uint32_t, 16>> patches;
  std::vector<glm::vec3> points;
};

// Throws UserError `name:line: ...` on an empty file, a non-number, a wrong count, too few
// indices or points, or an index out of range.
PatchSet parse_patch(std::string_view text, const std::string& name);
// The same from a regular file of at most kMaxPatchFileBytes (the teapot takes 5 KiB).
inline constexpr std::uint64_t kMaxPatchFileBytes = std::uint64_t{64} << 20;
PatchSet read_patch_file(const std::string& path);

// Tessellates every patch into a (level+1) x (level+1) grid of vertices (shared within the
// patch) and 2 * level^2 triangles. Normals come from the partial derivatives; where those
// vanish (collapsed patch edges, such as the teapot's lid and bottom poles) the normal is taken a
// hair inside the patch, which is its limit there. Texture coordinates are (u, v).
// Requires level >= 1.
Mesh tessellate(const PatchSet& patches, int level);

// The surface point and its partial derivatives of one patch at (u, v).
struct PatchSample {
  glm::vec3 position;
  glm::vec3 du;
  glm::vec3 dv;
};
PatchSample evaluate_patch(const PatchSet& set, std::size_t patch, float u, float v);

}  // namespace cg
