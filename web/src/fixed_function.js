// The staff's default material, the engine's too (cg::SurfaceMaterial,
// common/include/cg/fixed_material.hpp): what the engine look draws where a file's
// extras.cg_fixed_function leaves a colour out. tests/unit/fixed_material_test.cpp reads these two
// lines and checks they equal the engine's.
export const kDefaultDiffuse = 200 / 255;
export const kDefaultAmbient = 50 / 255;
