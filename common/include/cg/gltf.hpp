#pragma once
// Building and writing glTF 2.0 files (docs/formats.md, "glTF"): a Document is the JSON being built
// plus one binary buffer and the images; write_gltf() stores it as .glb (everything in one file)
// or .gltf (JSON, with its .bin and images beside it), chosen by the path's extension.
//
// Invariants of a Document:
//  - every bufferView starts at a multiple of 4 bytes in `bin`, and bin.size() % 4 == 0;
//  - json["images"][i] matches images[i] (its bufferView or uri is filled in by write_gltf);
//  - indices into the JSON arrays are what the add_* functions returned.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "cg/fixed_material.hpp"
#include "cg/mesh.hpp"

namespace cg::gltf {

using Json = nlohmann::ordered_json;

// The GL enums glTF uses.
inline constexpr int kUnsignedByte = 5121;
inline constexpr int kUnsignedShort = 5123;
inline constexpr int kUnsignedInt = 5125;
inline constexpr int kFloat = 5126;
inline constexpr int kArrayBuffer = 34962;
inline constexpr int kElementArrayBuffer = 34963;
inline constexpr int kTriangles = 4;

// A float as the shortest decimal that reads back to it (0.3f is written 0.3, not
// 0.30000001192092896). For values a reader compares exactly with float data (accessor min and
// max), use exact() instead.
Json number(float value);
Json exact(float value);
Json vec(const glm::vec2& v);
Json vec(const glm::vec3& v);
Json vec(const glm::vec4& v);

struct EmbeddedImage {
  std::vector<std::uint8_t> bytes;  // a whole PNG or JPEG file
  std::string mime;                 // "image/png" or "image/jpeg"
};

class Document {
 public:
  // `generator` goes into asset.generator.
  explicit Document(const std::string& generator);

  Json json;
  std::vector<std::uint8_t> bin;
  std::vector<EmbeddedImage> images;

  // Appends `item` to the top-level array `array` (created when missing); returns its index.
  int push(const char* array, Json item);
  // Copies `bytes` into bin as a new bufferView (target 0: none); returns its index.
  int add_view(const void* data, std::size_t bytes, int target);
  // Tightly packed floats, `components` per element (type "SCALAR", "VEC2", "VEC3", "VEC4"),
  // as a new view and accessor; min/max written when `bounds` is set. Returns the accessor.
  int add_floats(const float* data, std::size_t count, int components, int target, bool bounds);
  // Triangle indices as UNSIGNED_SHORT when every index fits, else UNSIGNED_INT.
  int add_indices(const std::vector<std::uint32_t>& indices);
  // An image stored in the file (bufferView in .glb, a file beside the .gltf); returns its index.
  int add_image(EmbeddedImage image, const std::string& name);
  // Records that the file uses (and, when `required`, needs) a glTF extension.
  void use_extension(const std::string& name, bool required = false);
};

// The accessors of one mesh's vertex data and indices.
struct MeshAccessors {
  int position = -1;
  int normal = -1;
  int texcoord = -1;  // -1 when the mesh has no texture coordinates
  int indices = -1;
  std::size_t vertices = 0;
  std::size_t triangles = 0;
};

// Adds `mesh` as indexed vertex data: a triangle list is welded first; normals are normalised
// (missing or degenerate ones computed from the faces, see cg/mesh_normals.hpp); texture
// coordinates are flipped to glTF's convention (v = 0 at the image's top row: v_gltf = 1 - v).
// `force_texcoord` writes texture coordinates even for a mesh without them (all (0, 0), as GL's
// default drew it), for meshes a textured material uses.
MeshAccessors add_mesh(Document& doc, const Mesh& mesh, bool force_texcoord = false);

// The metallic-roughness material for `m` (docs/formats.md states the mapping): base colour =
// diffuse, emissive = emissive, metallic 0, roughness from specular and shininess; the exact
// fixed-function values are kept in extras.cg_fixed_function for this toolchain's importer.
// `texture` >= 0 names the base colour texture; `unlit` adds KHR_materials_unlit (the engine
// draws scenes without lights unlit) with `unlit_colour` as the base colour.
Json material_json(Document& doc, const FixedMaterial& m, int texture, bool unlit,
                   const glm::vec3& unlit_colour, const std::string& name);
// Roughness for a fixed-function specular colour and shininess (1 when there is no highlight).
float roughness_for(const glm::vec3& specular, float shininess);
// The inverse, for files without extras.cg_fixed_function: a shininess and a grey specular.
float shininess_for(float roughness);

// Writes `doc` to `path`: ".glb" (case-insensitive) as one binary file, anything else as .gltf
// JSON with `<stem>.bin` and `<stem>_<n>.<png|jpg>` beside it. Each file appears whole or not
// at all (temporary + rename). Returns the paths written, the main file first. Throws UserError
// naming the path on failure. `vet`, when given, is called with every path to be written before
// any of them is opened; what it throws stops the write with nothing written.
using PathVet = std::function<void(const std::string&)>;
std::vector<std::string> write_gltf(const Document& doc, const std::string& path, const PathVet& vet = {});

}  // namespace cg::gltf
