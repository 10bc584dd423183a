// PLY, STL and Wavefront OBJ (with its .mtl materials) through assimp. assimp is handed a file
// only after a check of its own that what the file states matches what it holds (ply_check.cpp,
// the STL size rule, the project's OBJ reader), so a lying count never reaches an allocation.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "cg/error.hpp"
#include "cg/input_file.hpp"
#include "cg/mesh_normals.hpp"
#include "cg/model_io.hpp"
#include "cg/text.hpp"
#include "import_parts.hpp"
#include "ply_check.hpp"

namespace cg::import::detail {

namespace {

namespace fs = std::filesystem;

// The statements of OBJ and MTL files this toolchain reads (geometry, groups, materials; the
// colours, shininess and diffuse texture of a material); every other line is turned into a
// comment before assimp sees the file. assimp 5.2's OBJ parser crashes on some statements it
// does not expect ("map_ns" after an "mtllib": a SEGV found by fuzz_import). Bytes are replaced
// in place ('#' for the statement's first character), so line numbers hold.
constexpr std::string_view kObjStatements[] = {"v", "vt", "vn", "f", "l", "p", "o", "g", "s", "usemtl", "mtllib"};
constexpr std::string_view kMtlStatements[] = {"newmtl", "Ka", "Kd", "Ks", "Ke", "Ns", "map_Kd"};

// Where assimp's parsers end a line (ParsingUtils.h, IsLineEnd): a lone '\r' or a form feed
// starts a statement of its own, as a '\n' does.
bool ends_line(std::uint8_t c) { return c == '\n' || c == '\r' || c == '\f' || c == '\0'; }

// With `opener`, every statement before the first `opener` statement is dropped too: assimp 5.2
// writes an MTL's "map_Kd" before any "newmtl" into a material that does not exist (a SEGV
// found by fuzz_obj_mtl).
template <std::size_t N>
void keep_statements(std::span<std::uint8_t> out, const std::string_view (&kept)[N], std::string_view opener = {}) {
  bool opened = opener.empty();
  std::size_t i = 0;
  while (i < out.size()) {
    std::size_t start = i;
    while (start < out.size() && (out[start] == ' ' || out[start] == '\t')) ++start;
    std::size_t end = start;
    while (end < out.size() && out[end] != ' ' && out[end] != '\t' && !ends_line(out[end])) ++end;
    const std::string_view keyword(reinterpret_cast<const char*>(out.data()) + start, end - start);
    if (keyword == opener) opened = true;
    const bool drop = !keyword.empty() && keyword[0] != '#' &&
                      (!opened || std::find(std::begin(kept), std::end(kept), keyword) == std::end(kept));
    if (drop) out[start] = '#';
    while (end < out.size() && !ends_line(out[end])) ++end;
    i = end + 1;
  }
}

std::vector<std::uint8_t> obj_statements_only(std::span<const std::uint8_t> bytes) {
  std::vector<std::uint8_t> out(bytes.begin(), bytes.end());
  keep_statements(out, kObjStatements);
  return out;
}

constexpr std::uint64_t kMaxSideFileBytes = std::uint64_t{1} << 30;  // a material library, say

// Files the model names (an OBJ's .mtl) are opened relative to the model's folder, read only,
// whole and only when of a sane size, and handed to assimp from memory: a material library is
// text (a NUL byte refuses it), ends with a line break, and keeps only kMtlStatements from its
// first "newmtl" on. A library that cannot be read is recorded (problem()) for the caller to
// report, and one that is not there too (missing()), for a warning; assimp gets an empty
// library for either.
// What `path` is when it exists and is not a regular file ("a character device"); else empty.
std::string kind_if_not_a_file(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return {};
  return non_regular_kind(info.st_mode);
}

class FolderIO : public Assimp::DefaultIOSystem {
 public:
  explicit FolderIO(std::string folder) : folder_(std::move(folder)) {}
  bool Exists(const char* file) const override { return DefaultIOSystem::Exists(place(file).c_str()); }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (std::string_view(mode).find_first_of("wa+") != std::string_view::npos) return nullptr;
    const std::string path = place(file);
    std::error_code error;
    if (!fs::exists(path, error)) {
      // assimp asks more than once for the same library.
      if (std::find(missing_.begin(), missing_.end(), file) == missing_.end()) missing_.push_back(file);
      return empty_library();
    }
    try {
      std::string text = read_file(path, kMaxSideFileBytes, "material library");
      if (const auto nul = text.find('\0'); nul != std::string::npos)
        throw UserError(SourcePos{path, line_of(text, nul)}, "holds a NUL byte; a material library is text");
      if (text.empty() || text.back() != '\n') text += '\n';
      if (text.size() < 16) text += "# (padding: assimp refuses a library under 16 bytes)\n";
      auto* bytes = new std::uint8_t[text.size()];
      std::memcpy(bytes, text.data(), text.size());
      keep_statements(std::span(bytes, text.size()), kMtlStatements, "newmtl");
      return new Assimp::MemoryIOStream(bytes, text.size(), true);  // the stream owns `bytes`
    } catch (const UserError& e) {
      if (!problem_) problem_ = e;
      return empty_library();
    }
  }
  const std::optional<UserError>& problem() const { return problem_; }
  // The names asked for that are not there (an mtllib naming a missing file).
  const std::vector<std::string>& missing() const { return missing_; }

 private:
  // What assimp gets for a library that is missing or refused (reported by the caller): an empty
  // one. assimp's own path for a library it cannot open crashed on an odd OBJ (fuzz_obj_mtl).
  static Assimp::IOStream* empty_library() {
    // A comment, not nothing: assimp refuses a library under 16 bytes ("File is too small").
    static constexpr std::string_view kEmpty = "# no material library here\n";
    return new Assimp::MemoryIOStream(reinterpret_cast<const std::uint8_t*>(kEmpty.data()), kEmpty.size(), false);
  }
  static int line_of(std::string_view text, std::size_t offset) {
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
  }
  std::string place(const char* file) const {
    const fs::path p(file);
    return p.is_absolute() || folder_.empty() ? p.string() : (fs::path(folder_) / p).string();
  }
  std::string folder_;
  std::optional<UserError> problem_;
  std::vector<std::string> missing_;
};

void check_stl(std::span<const std::uint8_t> bytes, const std::string& name) {
  if (bytes.size() >= 84) {
    const std::uint64_t facets = static_cast<std::uint64_t>(bytes[80]) | (static_cast<std::uint64_t>(bytes[81]) << 8) |
                                 (static_cast<std::uint64_t>(bytes[82]) << 16) |
                                 (static_cast<std::uint64_t>(bytes[83]) << 24);
    if (84 + 50 * facets == bytes.size()) {
      if (facets == 0) fail(name, "the STL file holds no triangles");
      return;  // binary, and its size agrees with its facet count
    }
  }
  std::size_t i = 0;
  while (i < bytes.size() && std::isspace(bytes[i])) ++i;
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()) + i, bytes.size() - i);
  if (text.substr(0, 5) != "solid") {
    if (bytes.size() >= 84)
      fail(name, "not an STL file: a binary STL of " +
                     std::to_string(static_cast<unsigned>(bytes[80]) | (static_cast<unsigned>(bytes[81]) << 8) |
                                    (static_cast<unsigned>(bytes[82]) << 16) |
                                    (static_cast<unsigned>(bytes[83]) << 24)) +
                     " triangles would be 84 + 50 x that many bytes, the file has " +
                     std::to_string(bytes.size()) + " (truncated?), and a text STL starts with \"solid\"");
    fail(name, "not an STL file: too short for a binary STL (84 bytes at least), and a text STL starts with \"solid\"");
  }
  if (bytes.size() > 0 && std::find(bytes.begin(), bytes.end(), 0) != bytes.end())
    fail(name, "a text STL file holds NUL bytes (truncated binary STL?)");
}

glm::dmat4 to_glm(const aiMatrix4x4& a) {
  glm::dmat4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = a[static_cast<unsigned>(r)][static_cast<unsigned>(c)];
  return m;
}

glm::vec3 clamp01(const aiColor4D& c) {
  return glm::clamp(glm::vec3(c.r, c.g, c.b), glm::vec3(0.0f), glm::vec3(1.0f));
}

class Converter {
 public:
  Converter(const aiScene& scene, Format format, const std::string& name)
      : s_(scene), format_(format), name_(name), folder_(fs::path(name).parent_path()) {}

  Model run() {
    if (!s_.mRootNode) fail(name_, "the importer found no node tree");
    struct Visit {
      const aiNode* node;
      glm::dmat4 parent;
      int depth;
    };
    std::vector<Visit> stack{{s_.mRootNode, glm::dmat4(1.0), 0}};
    while (!stack.empty()) {
      const Visit v = stack.back();
      stack.pop_back();
      if (v.depth > 1000) fail(name_, "the node tree is more than 1000 levels deep");
      const glm::dmat4 world = v.parent * to_glm(v.node->mTransformation);
      for (unsigned i = 0; i < v.node->mNumMeshes; ++i) add_mesh(v.node->mMeshes[i], world);
      for (unsigned i = v.node->mNumChildren; i-- > 0;) stack.push_back({v.node->mChildren[i], world, v.depth + 1});
    }
    out_.parts = parts_.finish();
    return std::move(out_);
  }

 private:
  void add_mesh(unsigned index, const glm::dmat4& world) {
    if (index >= s_.mNumMeshes) fail(name_, "a node names a mesh that does not exist");
    const aiMesh& am = *s_.mMeshes[index];
    if (!(am.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) return;
    Mesh mesh;
    mesh.attributes = kPosition | (am.mNormals ? kNormal : 0u) | (am.mTextureCoords[0] ? kTexCoord : 0u);
    mesh.vertices.resize(am.mNumVertices);
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(world)));
    for (unsigned i = 0; i < am.mNumVertices; ++i) {
      Vertex& v = mesh.vertices[i];
      const aiVector3D& p = am.mVertices[i];
      v.position = glm::vec3(world * glm::dvec4(p.x, p.y, p.z, 1.0));
      if (am.mNormals) {
        const aiVector3D& n = am.mNormals[i];
        const glm::dvec3 nn = normal_matrix * glm::dvec3(n.x, n.y, n.z);
        const double len = glm::length(nn);
        v.normal = len > 0 && std::isfinite(len) ? glm::vec3(nn / len) : glm::vec3(0.0f);
      }
      if (am.mTextureCoords[0]) v.uv = glm::vec2(am.mTextureCoords[0][i].x, am.mTextureCoords[0][i].y);
    }
    const bool mirrored = glm::determinant(glm::dmat3(world)) < 0;
    for (unsigned f = 0; f < am.mNumFaces; ++f) {
      const aiFace& face = am.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines (triangulation made the rest triangles)
      for (unsigned c = 0; c < 3; ++c)
        if (face.mIndices[c] >= am.mNumVertices) fail(name_, "a face names a vertex that does not exist");
      mesh.indices.insert(mesh.indices.end(), {face.mIndices[0], face.mIndices[mirrored ? 2 : 1],
                                               face.mIndices[mirrored ? 1 : 2]});
    }
    if (mesh.indices.empty()) return;
    fill_smooth_normals(mesh);  // where the file (and assimp) left a normal out or zero
    parts_.add(material_for(am.mMaterialIndex), mesh);
  }

  int material_for(unsigned index) {
    // PLY and STL carry no materials (assimp invents a default one for them).
    if (format_ != Format::kObj || index >= s_.mNumMaterials) return -1;
    if (const auto it = materials_.find(index); it != materials_.end()) return it->second;
    const aiMaterial& am = *s_.mMaterials[index];
    aiString name;
    int mine = -1;
    if (am.Get(AI_MATKEY_NAME, name) != AI_SUCCESS || std::string_view(name.C_Str()) != AI_DEFAULT_MATERIAL_NAME) {
      Material m;
      aiColor4D c;
      if (aiGetMaterialColor(&am, AI_MATKEY_COLOR_DIFFUSE, &c) == AI_SUCCESS) m.colour.diffuse = clamp01(c);
      if (aiGetMaterialColor(&am, AI_MATKEY_COLOR_AMBIENT, &c) == AI_SUCCESS) m.colour.ambient = clamp01(c);
      if (aiGetMaterialColor(&am, AI_MATKEY_COLOR_SPECULAR, &c) == AI_SUCCESS) m.colour.specular = clamp01(c);
      if (aiGetMaterialColor(&am, AI_MATKEY_COLOR_EMISSIVE, &c) == AI_SUCCESS) m.colour.emissive = clamp01(c);
      float shininess = 0.0f;
      if (aiGetMaterialFloat(&am, AI_MATKEY_SHININESS, &shininess) == AI_SUCCESS && std::isfinite(shininess))
        m.colour.shininess = std::clamp(shininess, 0.0f, 128.0f);
      aiString texture;
      if (am.GetTexture(aiTextureType_DIFFUSE, 0, &texture) == AI_SUCCESS && texture.length > 0) {
        std::string file = texture.C_Str();
        std::replace(file.begin(), file.end(), '\\', '/');
        const fs::path p(file);
        Texture t;
        t.file = (p.is_absolute() ? p : folder_ / p).lexically_normal().string();
        t.name = t.file;
        // Something there that is not a file (/dev/zero, a FIFO, a folder) is named for what it
        // is, and left out as a missing texture is (the scene loader reports a missing one).
        if (const std::string kind = kind_if_not_a_file(t.file); !kind.empty()) {
          out_.warnings.push_back(name_ + ": warning: its material library names the texture " + cg::quoted(file) +
                                  ", which is " + kind + ", not an image file; drawn without it");
        } else {
          out_.textures.push_back(std::move(t));
          m.texture = static_cast<int>(out_.textures.size() - 1);
        }
      }
      out_.materials.push_back(m);
      mine = static_cast<int>(out_.materials.size() - 1);
    }
    materials_.emplace(index, mine);
    return mine;
  }

  const aiScene& s_;
  Format format_;
  std::string name_;
  fs::path folder_;
  Model out_;
  PartBuilder parts_{name_};
  std::map<unsigned, int> materials_;
};

// Sets each mesh's mPrimitiveTypes to the kinds of face it holds (1 index: point, 2: line, 3:
// triangle, more: polygon), as assimp's post-processing steps assume it says; a face of no
// vertices, which a loader may leave behind and those steps abort on, is refused. The scene is the
// importer's, which those steps change in place anyway.
void restate_primitive_types(const aiScene& scene, const std::string& name) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    aiMesh& mesh = *scene.mMeshes[m];
    unsigned types = 0;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const unsigned n = mesh.mFaces[f].mNumIndices;
      if (n == 0) fail(name, "a face has no vertices");
      types |= n == 1 ? aiPrimitiveType_POINT : n == 2 ? aiPrimitiveType_LINE : n == 3 ? aiPrimitiveType_TRIANGLE : aiPrimitiveType_POLYGON;
    }
    mesh.mPrimitiveTypes = types;
  }
}

}  // namespace

Model read_with_assimp(std::span<const std::uint8_t> bytes, Format format, const std::string& name) {
  const char* hint = format == Format::kPly ? "ply" : format == Format::kStl ? "stl" : "obj";
  if (bytes.empty()) fail(name, "the file is empty");
  switch (format) {
    case Format::kPly:
      check_ply(bytes, name);
      break;
    case Format::kStl:
      check_stl(bytes, name);
      break;
    default:
      // The project's own OBJ reader checks the geometry first (with line numbers in its messages).
      cg::parse_model(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), name);
      break;
  }
  std::vector<std::uint8_t> obj_text;
  if (format == Format::kObj) {
    obj_text = obj_statements_only(bytes);
    bytes = obj_text;
  }
  Assimp::Importer importer;
  auto* io = new FolderIO(fs::path(name).parent_path().string());
  importer.SetIOHandler(io);  // the importer owns it
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // Read and validated first; the post-processing runs once each mesh's primitive types say what
  // its faces are (assimp's triangulation aborts the process where a loader claimed polygons it
  // does not have).
  const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), aiProcess_ValidateDataStructure, hint);
  if (io->problem()) throw *io->problem();
  if (scene) {
    restate_primitive_types(*scene, name);
    scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                                         aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  }
  if (!scene) {
    std::string reason = importer.GetErrorString();
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    fail(name, "cannot read it (" + std::string(reason.empty() ? "assimp gave no reason" : reason) + ")");
  }
  Model model = Converter(*scene, format, name).run();
  for (const std::string& file : io->missing())
    model.warnings.push_back(name + ": warning: material library " + cg::quoted(file) +
                             " not found; drawn without its materials");
  return model;
}

}  // namespace cg::import::detail
