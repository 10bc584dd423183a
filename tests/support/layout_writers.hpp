#pragma once
// Writes a mesh in every layout of other groups' generators that the model reader knows
// (docs/formats.md, "Other groups' layouts"), as those generators write them: the tests read each
// back, draw staff scenes with their models rewritten so, and seed the model fuzz target.
#include <string>
#include <vector>

#include "cg/mesh.hpp"

namespace cg::test {

struct LayoutSample {
  std::string name;      // what the sample shows, e.g. "nv-nt-1based-with-blocks"
  std::string text;      // the file
  unsigned attributes;   // what the layout carries (kPosition, kNormal, kTexCoord)
  std::string layout;    // the layout's name for layout="..." (cg/model_io.hpp)
};

// `mesh` (indexed or not) in every layout, one sample or more each (separators, widths, 0- and
// 1-based indices, blocks with and without blank lines). Indexed layouts get the mesh welded;
// every vertex of it must be used and it must hold at least one triangle, so that the indices'
// range shows their base.
std::vector<LayoutSample> write_in_every_layout(const Mesh& mesh);

// `mesh`'s triangles as headerless binary files (little-endian floats, three vertices a
// triangle): "binary-xyz" (12-byte vertices) and "binary-xyz-normal-uv" (32-byte). Never told by
// content; read only with the layout named.
std::vector<LayoutSample> write_in_binary_layouts(const Mesh& mesh);

// A random mesh of `triangles` triangles over `vertices` shared vertices (every one used), with
// unit normals and texture coordinates whose values all read back exactly from text.
Mesh random_indexed_mesh(unsigned seed, int vertices, int triangles);

}  // namespace cg::test
