// glTF 2.0 (.glb and .gltf) through tinygltf. tinygltf parses the JSON, the GLB container, data
// URIs and external files (through the callbacks below, which cap what they read); every index,
// count, offset and stride it hands over is checked here before any data is read.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <set>

#include <nlohmann/json.hpp>
#define TINYGLTF_NO_INCLUDE_JSON
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "cg/error.hpp"
#include "cg/fixed_material.hpp"
#include "cg/gltf.hpp"
#include "cg/mesh_normals.hpp"
#include "cg/text.hpp"
#include "gltf_json_limits.hpp"
#include "import_parts.hpp"

namespace cg::import::detail {

namespace {

namespace fs = std::filesystem;

// Largest external file (buffer or image) a .gltf may name.
constexpr std::uint64_t kMaxExternalBytes = std::uint64_t{1} << 31;

// Extensions a file may require that this reader honours (or may safely ignore).
const std::set<std::string> kSupportedRequired = {"KHR_materials_unlit", "KHR_mesh_quantization"};

// ---- file access for tinygltf: bounded reads, nothing written ------------------------------------

// Anything that is there "exists", so that read_whole_file says what it is (a folder, a FIFO,
// a device) rather than tinygltf reporting "File not found".
bool file_exists(const std::string& path, void*) {
  std::error_code ec;
  return fs::exists(path, ec);
}
std::string expand_path(const std::string& path, void*) { return path; }
bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
  try {
    // Regular files only, refused from their size past the limit (cg/input_file.hpp).
    const std::string bytes = read_file(path, kMaxExternalBytes, "glTF buffer or image");
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const UserError& e) {
    if (err) *err = e.what();
    return false;
  }
}
bool refuse_write(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

// Images are kept encoded; only those a material uses are decoded, by decode_image.
bool keep_image_bytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  if (size < 0) return false;
  image->image.assign(bytes, bytes + size);
  return true;
}

// ---- accessors --------------------------------------------------------------------------------

int components_of(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;
  }
}

int component_bytes(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

class Reader {
 public:
  Reader(const tinygltf::Model& model, const std::string& name) : m_(model), name_(name) {}

  // The elements of accessor `index` as doubles, `want` components each (the accessor's type
  // must have exactly that many). Normalised integers map to [0, 1] or [-1, 1].
  std::vector<double> read(int index, int want, const char* what) const {
    const tinygltf::Accessor& a = accessor(index, what);
    if (components_of(a.type) != want)
      fail(what, index, "has " + std::to_string(components_of(a.type)) + " components, needs " + std::to_string(want));
    const std::uint8_t* base = nullptr;
    std::size_t stride = 0;
    locate(a, index, what, base, stride);
    const int size = component_bytes(a.componentType);
    std::vector<double> out(a.count * static_cast<std::size_t>(want));
    for (std::size_t i = 0; i < a.count; ++i)
      for (int c = 0; c < want; ++c)
        out[i * static_cast<std::size_t>(want) + static_cast<std::size_t>(c)] =
            component(base + i * stride + static_cast<std::size_t>(c * size), a.componentType, a.normalized);
    return out;
  }

  std::size_t count(int index, const char* what) const { return accessor(index, what).count; }

 private:
  [[noreturn]] void fail(const char* what, int index, const std::string& why) const {
    detail::fail(name_, std::string(what) + " (accessor " + std::to_string(index) + ") " + why);
  }

  const tinygltf::Accessor& accessor(int index, const char* what) const {
    if (index < 0 || static_cast<std::size_t>(index) >= m_.accessors.size())
      detail::fail(name_, std::string(what) + " names accessor " + std::to_string(index) + ", which does not exist");
    const tinygltf::Accessor& a = m_.accessors[static_cast<std::size_t>(index)];
    if (a.sparse.isSparse) fail(what, index, "is sparse, which this reader does not read");
    if (component_bytes(a.componentType) == 0) fail(what, index, "has an unknown component type");
    return a;
  }

  // The first element's bytes and the distance between elements, after checking that every
  // element lies inside its buffer view and the view inside its buffer.
  void locate(const tinygltf::Accessor& a, int index, const char* what, const std::uint8_t*& base,
              std::size_t& stride) const {
    if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= m_.bufferViews.size())
      fail(what, index, "has no buffer view with its data");
    const tinygltf::BufferView& v = m_.bufferViews[static_cast<std::size_t>(a.bufferView)];
    if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= m_.buffers.size())
      fail(what, index, "names a buffer that does not exist");
    const std::vector<unsigned char>& data = m_.buffers[static_cast<std::size_t>(v.buffer)].data;
    const std::uint64_t element =
        static_cast<std::uint64_t>(component_bytes(a.componentType)) * static_cast<std::uint64_t>(components_of(a.type));
    stride = v.byteStride ? v.byteStride : static_cast<std::size_t>(element);
    if (v.byteStride != 0 && (v.byteStride < element || v.byteStride > 252))
      fail(what, index, "has a byte stride of " + std::to_string(v.byteStride) + " for " +
                            std::to_string(element) + "-byte elements");
    // All in 64 bits, each term bounded first, so nothing wraps.
    const std::uint64_t view_end = static_cast<std::uint64_t>(v.byteOffset) + v.byteLength;
    if (v.byteOffset > data.size() || v.byteLength > data.size() || view_end > data.size())
      fail(what, index, "has a buffer view reaching past its buffer (" + std::to_string(data.size()) + " bytes)");
    if (a.count == 0) fail(what, index, "has no elements");
    if (a.count > v.byteLength || a.byteOffset > v.byteLength)
      fail(what, index, "claims more data than its buffer view holds");
    const std::uint64_t last = static_cast<std::uint64_t>(a.byteOffset) +
                               static_cast<std::uint64_t>(a.count - 1) * stride + element;
    if (last > v.byteLength)
      fail(what, index, "claims " + std::to_string(a.count) + " elements, more than its buffer view holds (" +
                            std::to_string(v.byteLength) + " bytes)");
    base = data.data() + v.byteOffset + a.byteOffset;
  }

  static double component(const std::uint8_t* p, int type, bool normalized) {
    switch (type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, p, 4);
        return f;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        std::uint32_t u;
        std::memcpy(&u, p, 4);
        return u;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t u;
        std::memcpy(&u, p, 2);
        return normalized ? u / 65535.0 : u;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t s;
        std::memcpy(&s, p, 2);
        return normalized ? std::max(s / 32767.0, -1.0) : s;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0 : *p;
      default: {
        const auto s = static_cast<std::int8_t>(*p);
        return normalized ? std::max(s / 127.0, -1.0) : s;
      }
    }
  }

  const tinygltf::Model& m_;
  std::string name_;
};

// ---- materials --------------------------------------------------------------------------------

double number_at(const tinygltf::Value& v, int i, double fallback) {
  if (!v.IsArray() || static_cast<std::size_t>(i) >= v.ArrayLen()) return fallback;
  const tinygltf::Value& x = v.Get(i);
  return x.IsNumber() && std::isfinite(x.GetNumberAsDouble()) ? x.GetNumberAsDouble() : fallback;
}

glm::vec3 colour(const tinygltf::Value& v, const glm::vec3& fallback) {
  glm::vec3 c;
  for (int i = 0; i < 3; ++i) c[i] = static_cast<float>(std::clamp(number_at(v, i, fallback[i]), 0.0, 1.0));
  return c;
}

glm::vec3 colour(const std::vector<double>& v, const glm::vec3& fallback) {
  glm::vec3 c = fallback;
  for (std::size_t i = 0; i < 3 && i < v.size(); ++i)
    if (std::isfinite(v[i])) c[static_cast<int>(i)] = static_cast<float>(std::clamp(v[i], 0.0, 1.0));
  return c;
}

// The fixed-function material: exact from extras.cg_fixed_function (files this toolchain wrote),
// else from metallic-roughness by the inverse of the export's mapping (docs/formats.md).
FixedMaterial fixed_material(const tinygltf::Material& m) {
  FixedMaterial f;
  if (m.extras.IsObject() && m.extras.Has("cg_fixed_function") && m.extras.Get("cg_fixed_function").IsObject()) {
    const tinygltf::Value& x = m.extras.Get("cg_fixed_function");
    if (x.Has("diffuse")) f.diffuse = colour(x.Get("diffuse"), f.diffuse);
    if (x.Has("ambient")) f.ambient = colour(x.Get("ambient"), f.ambient);
    if (x.Has("specular")) f.specular = colour(x.Get("specular"), f.specular);
    if (x.Has("emissive")) f.emissive = colour(x.Get("emissive"), f.emissive);
    if (x.Has("shininess") && x.Get("shininess").IsNumber())
      f.shininess = static_cast<float>(std::clamp(x.Get("shininess").GetNumberAsDouble(), 0.0, 128.0));
    if (x.Has("colour_given") && x.Get("colour_given").IsBool()) f.colour_given = x.Get("colour_given").Get<bool>();
    return f;
  }
  const auto& pbr = m.pbrMetallicRoughness;
  f.diffuse = colour(pbr.baseColorFactor, glm::vec3(1.0f));
  f.ambient = 0.25f * f.diffuse;  // the staff's default ambient is a quarter of its default diffuse
  f.emissive = colour(m.emissiveFactor, glm::vec3(0.0f));
  const auto metallic = static_cast<float>(std::isfinite(pbr.metallicFactor) ? std::clamp(pbr.metallicFactor, 0.0, 1.0) : 1.0);
  const auto roughness = static_cast<float>(std::isfinite(pbr.roughnessFactor) ? std::clamp(pbr.roughnessFactor, 0.0, 1.0) : 1.0);
  f.shininess = gltf::shininess_for(roughness);
  const glm::vec3 grey(roughness < 1.0f ? 1.0f - roughness : 0.0f);
  f.specular = glm::mix(grey, f.diffuse * grey, metallic);
  return f;
}

// ---- the node tree ----------------------------------------------------------------------------

glm::dmat4 local_matrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[static_cast<std::size_t>(4 * c + r)];
    return m;
  }
  glm::dmat4 m(1.0);
  if (n.translation.size() == 3) m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4) {
    const glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    const double len = glm::length(q);
    if (len > 0 && std::isfinite(len)) m = m * glm::mat4_cast(q / len);
  }
  if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
  return m;
}

class Importer {
 public:
  Importer(const tinygltf::Model& model, const std::string& name) : m_(model), name_(name), reader_(model, name) {}

  Model run() {
    check_extensions();
    const std::vector<Instance> instances = node_tree();
    check_triangle_count(instances);
    for (const Instance& i : instances) add_mesh(i.mesh, i.world);
    if (skinned_) out_.warnings.push_back(name_ + ": warning: skins and morph targets are drawn in their rest pose");
    out_.parts = parts_.finish();
    return std::move(out_);
  }

 private:
  struct Instance {
    int mesh;
    glm::dmat4 world;
  };

  // The meshes the default scene draws, each with its node's world matrix, in the tree's
  // pre-order. Walked with a stack of its own (no recursion, so any depth is safe); a node
  // reached twice (a cycle, or a node with two parents) is refused.
  std::vector<Instance> node_tree() const {
    std::vector<int> roots = scene_roots();
    std::vector<bool> seen(m_.nodes.size(), false);
    struct Visit {
      int node;
      glm::dmat4 parent;
    };
    std::vector<Visit> stack;
    std::vector<Instance> instances;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::dmat4(1.0)});
    while (!stack.empty()) {
      const Visit v = stack.back();
      stack.pop_back();
      if (v.node < 0 || static_cast<std::size_t>(v.node) >= m_.nodes.size())
        fail(name_, "names node " + std::to_string(v.node) + ", which does not exist");
      if (seen[static_cast<std::size_t>(v.node)])
        fail(name_, "node " + std::to_string(v.node) + " appears twice in the node tree (glTF's nodes form a tree)");
      seen[static_cast<std::size_t>(v.node)] = true;
      const tinygltf::Node& n = m_.nodes[static_cast<std::size_t>(v.node)];
      const glm::dmat4 world = v.parent * local_matrix(n);
      if (n.mesh >= 0) instances.push_back({n.mesh, world});
      for (auto c = n.children.rbegin(); c != n.children.rend(); ++c) stack.push_back({*c, world});
    }
    return instances;
  }

  // kMaxTriangles, checked from the accessors' counts before any vertex is read or copied: a
  // mesh drawn by many nodes is copied once per node, so the product is what counts.
  void check_triangle_count(const std::vector<Instance>& instances) const {
    std::vector<std::uint64_t> per_mesh(m_.meshes.size(), 0);
    for (std::size_t k = 0; k < m_.meshes.size(); ++k)
      for (const tinygltf::Primitive& p : m_.meshes[k].primitives) per_mesh[k] += triangles_in(p);
    std::uint64_t total = 0;
    for (const Instance& i : instances)
      if (static_cast<std::size_t>(i.mesh) < per_mesh.size()) {
        total += per_mesh[static_cast<std::size_t>(i.mesh)];
        if (total > kMaxTriangles)
          fail(name_, "the model expands to more than " + std::to_string(kMaxTriangles) +
                          " triangles (its meshes times the nodes that draw them)");
      }
  }

  // The triangles a primitive's counts make (0 for points, lines, and indices that do not exist).
  std::uint64_t triangles_in(const tinygltf::Primitive& p) const {
    std::uint64_t corners = 0;
    const auto position = p.attributes.find("POSITION");
    const int source = p.indices >= 0 ? p.indices : position != p.attributes.end() ? position->second : -1;
    if (source >= 0 && static_cast<std::size_t>(source) < m_.accessors.size())
      corners = m_.accessors[static_cast<std::size_t>(source)].count;
    switch (p.mode) {
      case TINYGLTF_MODE_TRIANGLE_STRIP:
      case TINYGLTF_MODE_TRIANGLE_FAN: return corners > 2 ? corners - 2 : 0;
      case TINYGLTF_MODE_TRIANGLES:
      case -1: return corners / 3;
      default: return 0;
    }
  }

  void check_extensions() const {
    for (const std::string& e : m_.extensionsRequired)
      if (!kSupportedRequired.count(e)) fail(name_, "needs the glTF extension " + e + ", which this reader does not support");
  }

  std::vector<int> scene_roots() const {
    if (!m_.scenes.empty()) {
      const int s = m_.defaultScene >= 0 ? m_.defaultScene : 0;
      if (static_cast<std::size_t>(s) >= m_.scenes.size()) fail(name_, "its default scene does not exist");
      return m_.scenes[static_cast<std::size_t>(s)].nodes;
    }
    // No scene: every node that is nobody's child.
    std::vector<bool> child(m_.nodes.size(), false);
    for (const tinygltf::Node& n : m_.nodes)
      for (int c : n.children)
        if (c >= 0 && static_cast<std::size_t>(c) < child.size()) child[static_cast<std::size_t>(c)] = true;
    std::vector<int> roots;
    for (std::size_t i = 0; i < child.size(); ++i)
      if (!child[i]) roots.push_back(static_cast<int>(i));
    return roots;
  }

  void add_mesh(int index, const glm::dmat4& world) {
    if (static_cast<std::size_t>(index) >= m_.meshes.size())
      fail(name_, "names mesh " + std::to_string(index) + ", which does not exist");
    for (const tinygltf::Primitive& p : m_.meshes[static_cast<std::size_t>(index)].primitives) add_primitive(p, world);
  }

  void add_primitive(const tinygltf::Primitive& p, const glm::dmat4& world) {
    if (!p.targets.empty()) skinned_ = true;
    if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        p.mode != TINYGLTF_MODE_TRIANGLE_FAN && p.mode != -1) {
      if (!warned_lines_) out_.warnings.push_back(name_ + ": warning: points and lines are not drawn; left out");
      warned_lines_ = true;
      return;
    }
    const auto position = p.attributes.find("POSITION");
    if (position == p.attributes.end()) fail(name_, "a mesh primitive has no POSITION");
    const int material = material_for(p.material);
    const int set = material >= 0 ? texcoord_set_[static_cast<std::size_t>(material)] : 0;
    const std::vector<double> pos = reader_.read(position->second, 3, "POSITION");
    const std::size_t n = pos.size() / 3;
    std::vector<double> normals, uvs;
    if (const auto it = p.attributes.find("NORMAL"); it != p.attributes.end()) {
      normals = reader_.read(it->second, 3, "NORMAL");
      if (normals.size() != pos.size()) fail(name_, "NORMAL and POSITION have different counts");
    }
    if (const auto it = p.attributes.find("TEXCOORD_" + std::to_string(set)); it != p.attributes.end()) {
      uvs = reader_.read(it->second, 2, "TEXCOORD");
      if (uvs.size() / 2 != n) fail(name_, "TEXCOORD and POSITION have different counts");
    }
    std::vector<std::uint32_t> corners;
    if (p.indices >= 0) {
      for (double i : reader_.read(p.indices, 1, "indices")) {
        if (!(i >= 0 && i < static_cast<double>(n)))
          fail(name_, "index " + std::to_string(static_cast<long long>(i)) + " is out of range (" +
                          std::to_string(n) + " vertices)");
        corners.push_back(static_cast<std::uint32_t>(i));
      }
    } else {
      if (n > 0xffffffffull) fail(name_, "a primitive has more vertices than can be indexed");
      corners.resize(n);
      for (std::size_t i = 0; i < n; ++i) corners[i] = static_cast<std::uint32_t>(i);
    }
    Mesh mesh;
    mesh.attributes = kPosition | (normals.empty() ? 0u : kNormal) | (uvs.empty() ? 0u : kTexCoord);
    mesh.vertices.resize(n);
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(world)));
    for (std::size_t i = 0; i < n; ++i) {
      Vertex& v = mesh.vertices[i];
      v.position = glm::vec3(world * glm::dvec4(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], 1.0));
      if (!normals.empty()) {
        const glm::dvec3 nn = normal_matrix * glm::dvec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
        const double len = glm::length(nn);
        v.normal = len > 0 && std::isfinite(len) ? glm::vec3(nn / len) : glm::vec3(0.0f, 1.0f, 0.0f);
      }
      // glTF puts v = 0 at the image's top row; the engine (GL) at its bottom.
      if (!uvs.empty()) v.uv = glm::vec2(static_cast<float>(uvs[2 * i]), static_cast<float>(1.0 - uvs[2 * i + 1]));
    }
    mesh.indices = triangles(corners, p.mode);
    if (glm::determinant(glm::dmat3(world)) < 0)  // a mirroring transform turns faces inside out
      for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
    if (mesh.indices.empty()) return;
    if (normals.empty()) {
      mesh = with_flat_normals(mesh);  // glTF's rule for primitives without normals
      mesh.indices.resize(mesh.vertices.size());
      for (std::size_t i = 0; i < mesh.indices.size(); ++i) mesh.indices[i] = static_cast<std::uint32_t>(i);
    }
    parts_.add(material, mesh);
  }

  static std::vector<std::uint32_t> triangles(const std::vector<std::uint32_t>& c, int mode) {
    std::vector<std::uint32_t> out;
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (std::size_t i = 0; i + 2 < c.size(); ++i) {
        if (i % 2 == 0) out.insert(out.end(), {c[i], c[i + 1], c[i + 2]});
        else out.insert(out.end(), {c[i + 1], c[i], c[i + 2]});
      }
    } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
      for (std::size_t i = 1; i + 1 < c.size(); ++i) out.insert(out.end(), {c[0], c[i], c[i + 1]});
    } else {
      out.assign(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(c.size() - c.size() % 3));
    }
    return out;
  }

  // The imported material for glTF material `index` (-1: none), made on first use.
  int material_for(int index) {
    if (index < 0) return -1;
    if (static_cast<std::size_t>(index) >= m_.materials.size())
      fail(name_, "names material " + std::to_string(index) + ", which does not exist");
    if (const auto it = materials_.find(index); it != materials_.end()) return it->second;
    const tinygltf::Material& gm = m_.materials[static_cast<std::size_t>(index)];
    Material m;
    m.colour = fixed_material(gm);
    const tinygltf::TextureInfo& base = gm.pbrMetallicRoughness.baseColorTexture;
    m.texture = texture_for(base.index);
    out_.materials.push_back(m);
    texcoord_set_.push_back(base.texCoord >= 0 && base.texCoord < 16 ? base.texCoord : 0);
    const int mine = static_cast<int>(out_.materials.size() - 1);
    materials_.emplace(index, mine);
    return mine;
  }

  int texture_for(int index) {
    if (index < 0) return -1;
    if (static_cast<std::size_t>(index) >= m_.textures.size())
      fail(name_, "names texture " + std::to_string(index) + ", which does not exist");
    const int source = m_.textures[static_cast<std::size_t>(index)].source;
    if (source < 0 || static_cast<std::size_t>(source) >= m_.images.size()) {
      out_.warnings.push_back(name_ + ": warning: texture " + std::to_string(index) +
                              " has no image this reader can use; drawn without it");
      return -1;
    }
    if (const auto it = images_.find(source); it != images_.end()) return it->second;
    const tinygltf::Image& image = m_.images[static_cast<std::size_t>(source)];
    Texture t;
    t.name = name_ + " image " + std::to_string(source);
    t.image = cg::decode_image(image.image, t.name);
    out_.textures.push_back(std::move(t));
    const int mine = static_cast<int>(out_.textures.size() - 1);
    images_.emplace(source, mine);
    return mine;
  }

  const tinygltf::Model& m_;
  std::string name_;
  Reader reader_;
  Model out_;
  PartBuilder parts_{name_};
  std::map<int, int> materials_, images_;
  std::vector<int> texcoord_set_;  // per imported material: the TEXCOORD set of its texture
  bool skinned_ = false, warned_lines_ = false;
};

}  // namespace

namespace {

std::uint32_t u32_at(std::span<const std::uint8_t> b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;  // little-endian, as glTF's container is (and every machine this builds on)
}
void put_u32(std::string& out, std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); }

// A .glb's JSON chunk, after the checks tinygltf makes of the container (which its own messages
// would report less clearly), so that the pre-pass sees exactly the JSON tinygltf would.
std::string_view glb_json(std::span<const std::uint8_t> bytes, const std::string& name) {
  const auto refuse = [&](const std::string& why) { fail(name, "not a valid glTF binary: " + why); };
  if (bytes.size() < 20) refuse("too short for its header (" + std::to_string(bytes.size()) + " bytes)");
  const std::uint32_t length = u32_at(bytes, 8), json_length = u32_at(bytes, 12);
  if (length > bytes.size())
    refuse("its header gives " + std::to_string(length) + " bytes, the file holds " + std::to_string(bytes.size()) +
           " (truncated?)");
  if (u32_at(bytes, 16) != 0x4E4F534Au) refuse("its first chunk is not JSON");
  if (json_length == 0 || 20ull + json_length > length) refuse("its JSON chunk reaches past the file");
  return {reinterpret_cast<const char*>(bytes.data()) + 20, json_length};
}

// The same container with `json` (the pre-pass's output) as its JSON chunk and everything after
// the old one as it was.
std::string rebuilt_glb(std::span<const std::uint8_t> bytes, std::string json) {
  const std::uint32_t old_json = u32_at(bytes, 12), length = u32_at(bytes, 8);
  json.resize((json.size() + 3) & ~std::size_t{3}, ' ');
  const std::size_t rest = length - 20 - old_json;
  std::string out;
  out.reserve(20 + json.size() + rest);
  out.append(reinterpret_cast<const char*>(bytes.data()), 8);
  put_u32(out, static_cast<std::uint32_t>(20 + json.size() + rest));
  put_u32(out, static_cast<std::uint32_t>(json.size()));
  put_u32(out, 0x4E4F534Au);
  out += json;
  out.append(reinterpret_cast<const char*>(bytes.data()) + 20 + old_json, rest);
  return out;
}

}  // namespace

Model read_gltf(std::span<const std::uint8_t> bytes, bool binary, const std::string& name) {
  if (bytes.size() > 0x7fffffffu) fail(name, "larger than 2 GiB, the most this reader takes");
  // Depth and memory bounded before tinygltf sees the JSON (gltf_json_limits.hpp).
  const std::string_view json =
      binary ? glb_json(bytes, name) : std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  TrimmedJson trimmed = trim_gltf_json(json, name);
  std::string rebuilt;
  if (binary) {
    if (trimmed.dropped) {
      rebuilt = rebuilt_glb(bytes, std::move(trimmed.text));
      bytes = std::span(reinterpret_cast<const std::uint8_t*>(rebuilt.data()), rebuilt.size());
    }
    std::string().swap(trimmed.text);
  }
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keep_image_bytes, nullptr);
  loader.SetFsCallbacks({file_exists, expand_path, read_whole_file, refuse_write, nullptr});
  tinygltf::Model model;
  std::string err, warn;
  const std::string base = fs::path(name).parent_path().string();
  bool ok = false;
  try {
    ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()), base)
                : loader.LoadASCIIFromString(&model, &err, &warn, trimmed.text.data(),
                                             static_cast<unsigned>(trimmed.text.size()), base);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    err = e.what();
  }
  if (!ok) {
    std::string reason(trim(err.empty() ? warn : err));
    std::replace(reason.begin(), reason.end(), '\n', ';');
    fail(name, std::string("not a valid glTF ") + (binary ? "binary" : "file") + ": " +
                   (reason.empty() ? "tinygltf gave no reason" : reason));
  }
  std::string().swap(rebuilt);
  std::string().swap(trimmed.text);
  return Importer(model, name).run();
}

}  // namespace cg::import::detail
