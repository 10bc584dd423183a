#pragma once
// One mesh as a glTF 2.0 file (the generator's `.glb` / `.gltf` output).
#include <cstdint>
#include <string>

#include "cg/mesh.hpp"

namespace cg::gltf {

// Writes `mesh` as one node with one indexed mesh and the staff's default material, to `path`
// (".glb": one binary file; ".gltf": JSON with `<stem>.bin` beside it). Returns the bytes written
// in all files. Throws UserError naming the path on failure; nothing is left half-written.
std::uint64_t write_mesh_file(const std::string& path, const Mesh& mesh);

// True when `path` ends in .glb or .gltf (any case).
bool is_gltf_path(const std::string& path);

}  // namespace cg::gltf
