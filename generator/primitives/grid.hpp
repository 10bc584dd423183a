#pragma once
// A (cols+1) x (rows+1) vertex grid, the building block of every primitive. Vertex (i, j) comes
// from `make(i, j)`; i runs "right" and j "up" as seen from the front, so the triangles
// (i,j) (i+1,j) (i,j+1) and (i+1,j) (i+1,j+1) (i,j+1) are counter-clockwise from the front.
// Each cell is split along its (i+1,j)-(i,j+1) diagonal (Split::kFalling: from the front it
// falls from top left to bottom right), or along (i,j)-(i+1,j+1) (Split::kRising), whichever the
// course staff's generator uses for that surface, so our wireframes line up with the staff's
// screenshots.
// A collapsed row (a pole or apex, all its vertices at one point) gets one triangle per cell
// instead of two, so no triangle is degenerate.
#include <cstdint>

#include "cg/bulk_memory.hpp"
#include "cg/mesh.hpp"

namespace cg::primitives {

// Reserves room for a whole primitive up front (its counts are known by formula), so building
// never reallocates: peak memory stays the size of the mesh; large meshes get huge pages.
inline void reserve(Mesh& mesh, std::size_t vertices, std::size_t triangles) {
  reserve_bulk(mesh.vertices, vertices);
  reserve_bulk(mesh.indices, 3 * triangles);
}

enum class Collapse { kNone, kBottomRow, kTopRow, kBoth };
enum class Split { kFalling, kRising };

// In a collapsed row each vertex serves one cell only: vertex i of the bottom row is corner of
// cell i-1, vertex i of the top row of cell i (see the triangles in add_grid). Returns that cell's
// middle in cell units (i + 0.5 or i - 0.5), clamped to [0, cols] for the one unused vertex, so
// a pole's texture coordinate and an apex's normal can be the cell's own.
inline double collapsed_cell_middle(int i, int cols, bool top_row) {
  const double middle = top_row ? i + 0.5 : i - 0.5;
  return middle < 0 ? 0 : (middle > cols ? cols : middle);
}

template <typename MakeVertex>
void add_grid(Mesh& mesh, int cols, int rows, Collapse collapse, MakeVertex make, Split split = Split::kFalling) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  const auto stride = static_cast<std::uint32_t>(cols + 1);
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= cols; ++i) mesh.vertices.push_back(make(i, j));
  const bool bottom = collapse == Collapse::kBottomRow || collapse == Collapse::kBoth;
  const bool top = collapse == Collapse::kTopRow || collapse == Collapse::kBoth;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      const std::uint32_t a = base + static_cast<std::uint32_t>(j) * stride + static_cast<std::uint32_t>(i);
      const std::uint32_t b = a + 1, c = a + stride + 1, d = a + stride;
      // push_back, not insert({...}): a third of the time of building a large grid.
      auto triangle = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) {
        mesh.indices.push_back(x), mesh.indices.push_back(y), mesh.indices.push_back(z);
      };
      if (split == Split::kRising && collapse == Collapse::kNone) {
        triangle(a, b, c);
        triangle(a, c, d);
        continue;
      }
      if (!(bottom && j == 0)) triangle(a, b, d);
      if (!(top && j == rows - 1)) triangle(b, c, d);
    }
}

}  // namespace cg::primitives
