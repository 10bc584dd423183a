#pragma once
// The generator's primitives. Each is a pure function of its arguments returning an indexed mesh
// with unit outward normals, counter-clockwise front faces and texture coordinates in [0, 1].
// docs/formats.md documents each texture mapping. Callers validate arguments (see limits.hpp);
// these functions assume sizes > 0 and counts at or above the minimums listed there.
#include "cg/mesh.hpp"

namespace cg::primitives {

// Square of side `length` in the XZ plane (y = 0) centred at the origin, facing +Y,
// divisions x divisions cells. Texture: u along +X, v along -Z (an image seen from above, upright).
Mesh plane(float length, int divisions);

// Cube of edge `length` centred at the origin; each face a divisions x divisions grid with its own
// vertices (hard edges). Texture: the whole image on every face, upright seen from outside (the
// top face's "up" is -Z, the bottom's +Z).
Mesh box(float length, int divisions);

// Sphere centred at the origin. Slices split the longitude, stacks the latitude. Texture: an
// equirectangular map, u = longitude / 360° measured from +Z towards +X, v = 0 at the south pole,
// 1 at the north: an Earth image comes out right side up, east to the right.
Mesh sphere(float radius, int slices, int stacks);

// Cone with its base disc (radius) on y = 0 facing -Y and its apex at y = height.
// Texture: the side takes u = angle / 360° (as the sphere), v = 0 at the base rim, 1 at the apex;
// the base disc maps onto the circle inscribed in the image (centre (0.5, 0.5), radius 0.5).
Mesh cone(float radius, float height, int slices, int stacks);

// Cylinder centred at the origin along Y (y from -height/2 to height/2), with both caps.
// Texture: side as the cone's (v = 0 at the bottom rim, 1 at the top); caps as the cone's base.
Mesh cylinder(float radius, float height, int slices, int stacks);

// Torus around the Y axis: `radius` from the centre to the tube's centre, `tube_radius` the tube's.
// Slices go around Y, stacks around the tube. Texture: u around Y (as the sphere), v around the
// tube starting at its outer equator, going up.
Mesh torus(float radius, float tube_radius, int slices, int stacks);

// Flat annulus in the XZ plane (y = 0), both faces (+Y and -Y, separate vertices), for planet
// rings. Texture: u runs from the inner (0) to the outer edge (1), v around the ring — a radial
// strip image gives concentric bands. Seen from below the bands run mirrored (as on a real ring).
// inner_radius 0 makes a disc: its collapsed centre row has one triangle per cell (2 x slices
// triangles instead of 4 x slices).
Mesh ring(float inner_radius, float outer_radius, int slices);

}  // namespace cg::primitives
