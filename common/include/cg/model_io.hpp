#pragma once
// Model files: the project's `.3d` (triangle list) and `.3d.indexed` (shared vertices + indices),
// the plain legacy `.3d` that many course projects write, and Wavefront OBJ. docs/formats.md is the
// specification. Readers tell the form by content, never by file name.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "cg/mesh.hpp"

namespace cg {

enum class ModelFormat {
  kTriangles,  // "#cg3d ... layout=triangles"
  kIndexed,    // "#cg3d ... layout=indexed"
  kObj,        // Wavefront OBJ with v / vt / vn / f
  kGltf,       // glTF 2.0: .glb (one binary file) or .gltf (JSON + .bin beside it); cg/gltf.hpp
};

// The format a path asks for: ".obj" => OBJ, ".glb" or ".gltf" => glTF, else triangles (indexed
// when `indexed` is set or the name ends in ".indexed").
ModelFormat format_for_path(std::string_view path, bool indexed);

// Writes `mesh` atomically (temporary + rename). A triangle-list mesh written as kIndexed is
// welded first; an indexed mesh written as kTriangles is expanded. Returns the bytes written.
// Throws UserError naming the path on I/O failure.
std::uint64_t write_model_file(const std::string& path, const Mesh& mesh, ModelFormat format);

// Parses a model of any supported form. `name` is used in messages (`name:line: ...`).
// Throws UserError on malformed, truncated or inconsistent content.
Mesh parse_model(std::string_view text, const std::string& name);
// The same from a file: a regular file only (see input_file.hpp), read in blocks of
// `block_bytes`, so memory follows the mesh, not the file (tests pass small blocks to cross block
// boundaries). A header's counts are checked against the file's size before anything is
// allocated, and memory for them is taken only as the lines arrive.
inline constexpr std::size_t kModelReadBlock = std::size_t{1} << 20;
Mesh read_model_file(const std::string& path, std::size_t block_bytes = kModelReadBlock);

// ---- The layouts other groups' generators write (docs/formats.md, "Other groups' layouts") ----
// Besides ours and OBJ, a text model may be in any of the course's common layouts: vertex lines
// with or without a count, blocks, indexed with counts, i<K> lines, nine numbers a line. The
// layout is told from the whole file (its lines checked against every count it states); a file
// that fits two layouts, or none, is refused naming them.
struct ModelReading {
  Mesh mesh;
  // For a file in another group's layout, one line saying how it was read:
  // `read planet.3d as "count, then x y z lines" (240 vertices)`, plus a warning when most of its
  // triangles wind against its own normals. Empty for ours and OBJ.
  std::string note;
};
// As parse_model / read_model_file, with `layout` naming the layout (empty: told by content). A
// file starting with our #cg3d header is read as ours whatever `layout` says.
ModelReading parse_model_as(std::string_view text, const std::string& name, std::string_view layout);
ModelReading read_model_file_as(const std::string& path, std::string_view layout,
                                std::size_t block_bytes = kModelReadBlock);
// Why `layout` is not a layout name (the message lists them); empty when it is one.
std::optional<std::string> model_layout_error(std::string_view layout);
// One line per layout name, `indent` NAME, what it reads, for --help.
std::string model_layout_help(std::string_view indent = "  ");

}  // namespace cg
