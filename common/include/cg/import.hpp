#pragma once
// Model files made by other tools: glTF 2.0 (.glb, .gltf), PLY, STL and Wavefront OBJ with its
// materials (docs/formats.md, "Imported models"). glTF is read with tinygltf, the others with
// assimp; every count and size a file states is checked against the bytes it holds before any
// library sees them or anything is allocated for them.
//
// What comes out: the file's triangles (polygons, strips and fans triangulated; points and lines
// dropped with a warning) with the transforms of its node tree applied, normals where the file
// has none (glTF: flat, as its specification asks; the others: smooth), texture coordinates in
// the engine's convention (v = 0 at the image's bottom row), grouped into one part per material.
// A file of several meshes is one model.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cg/fixed_material.hpp"
#include "cg/image.hpp"
#include "cg/mesh.hpp"

namespace cg::import {

enum class Format { kGlb, kGltf, kPly, kStl, kObj };

struct Texture {
  std::string name;  // for messages: "model.glb image 2", or the file's path
  std::string file;  // non-empty: an image file to read (a path usable as it is); else `image`
  Image image;
};

struct Material {
  FixedMaterial colour;
  int texture = -1;  // index into Model::textures, or -1
};

struct Part {
  Mesh mesh;          // indexed, with normals (kNormal always set)
  int material = -1;  // index into Model::materials; -1: the file gives none
};

struct Model {
  std::vector<Part> parts;  // at least one, each with at least one triangle
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<std::string> warnings;  // "name: warning: ..."
};

// Most triangles one imported file may expand to (its meshes times the nodes that draw them).
inline constexpr std::uint64_t kMaxTriangles = 50'000'000;

// The format a file name asks for (by extension, any case); nullopt for the project's own
// formats (.3d, .indexed and the rest, read by cg::read_model_file).
std::optional<Format> format_for_path(const std::string& path);

// Reads `path` in `format`. Throws UserError naming the path and the reason on anything malformed.
Model read_model(const std::string& path, Format format);
// The same from bytes in memory: `name` is used in messages, and its folder anchors the files the
// model names (a .gltf's buffers and images, an OBJ's material library and textures).
Model parse_model(std::span<const std::uint8_t> bytes, Format format, const std::string& name);

}  // namespace cg::import
