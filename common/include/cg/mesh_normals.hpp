#pragma once
// Normals for meshes whose files have none (or have zero-length ones).
#include "cg/mesh.hpp"

namespace cg {

// Gives every vertex of `mesh` a unit normal: normals the mesh has (kNormal set, length > 0,
// finite) are normalised; the others become the area-weighted mean of the faces that share the
// vertex (+Y where those faces have no area). Sets kNormal. Triangles and vertices are unchanged.
void fill_smooth_normals(Mesh& mesh);

// A triangle list whose every corner carries its face's normal (glTF's rule for primitives
// without normals: flat shading); faces without area get +Y.
Mesh with_flat_normals(const Mesh& mesh);

}  // namespace cg
