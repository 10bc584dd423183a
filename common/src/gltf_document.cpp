// Building glTF documents: numbers, buffer views, accessors and mesh data (cg/gltf.hpp).
#include <algorithm>
#include <charconv>
#include <cstring>
#include <limits>

#include "cg/float_text.hpp"
#include "cg/gltf.hpp"
#include "cg/mesh_normals.hpp"

namespace cg::gltf {

Json number(float value) {
  if (!std::isfinite(value)) value = 0.0f;
  char text[kMaxFloatChars];
  const char* end = format_float(text, value);
  double d = 0.0;
  std::from_chars(text, end, d);
  return Json(d);
}

Json exact(float value) { return Json(static_cast<double>(std::isfinite(value) ? value : 0.0f)); }

Json vec(const glm::vec2& v) { return Json::array({number(v.x), number(v.y)}); }
Json vec(const glm::vec3& v) { return Json::array({number(v.x), number(v.y), number(v.z)}); }
Json vec(const glm::vec4& v) { return Json::array({number(v.x), number(v.y), number(v.z), number(v.w)}); }

Document::Document(const std::string& generator) {
  json["asset"] = {{"version", "2.0"}, {"generator", generator}};
}

int Document::push(const char* array, Json item) {
  Json& a = json[array];
  if (!a.is_array()) a = Json::array();
  a.push_back(std::move(item));
  return static_cast<int>(a.size() - 1);
}

int Document::add_view(const void* data, std::size_t bytes, int target) {
  const std::size_t offset = bin.size();
  bin.resize(offset + ((bytes + 3) & ~std::size_t{3}), 0);
  if (bytes) std::memcpy(bin.data() + offset, data, bytes);
  Json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
  if (target) view["target"] = target;
  return push("bufferViews", std::move(view));
}

int Document::add_floats(const float* data, std::size_t count, int components, int target, bool bounds) {
  static const char* const kTypes[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
  const int view = add_view(data, count * static_cast<std::size_t>(components) * sizeof(float), target);
  Json accessor = {{"bufferView", view}, {"componentType", kFloat}, {"count", count},
                   {"type", kTypes[components]}};
  if (bounds && count > 0) {
    Json lo = Json::array(), hi = Json::array();
    for (int c = 0; c < components; ++c) {
      float mn = data[c], mx = data[c];
      for (std::size_t i = 1; i < count; ++i) {
        const float v = data[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)];
        mn = std::min(mn, v), mx = std::max(mx, v);
      }
      lo.push_back(exact(mn)), hi.push_back(exact(mx));
    }
    accessor["min"] = std::move(lo);
    accessor["max"] = std::move(hi);
  }
  return push("accessors", std::move(accessor));
}

int Document::add_indices(const std::vector<std::uint32_t>& indices) {
  const std::uint32_t top = indices.empty() ? 0 : *std::max_element(indices.begin(), indices.end());
  // 65535 and 4294967295 are primitive-restart values, which glTF forbids in index data.
  int view = 0, type = kUnsignedInt;
  if (top < 65535u) {
    std::vector<std::uint16_t> narrow(indices.begin(), indices.end());
    view = add_view(narrow.data(), narrow.size() * sizeof(std::uint16_t), kElementArrayBuffer);
    type = kUnsignedShort;
  } else {
    view = add_view(indices.data(), indices.size() * sizeof(std::uint32_t), kElementArrayBuffer);
  }
  return push("accessors", Json{{"bufferView", view}, {"componentType", type}, {"count", indices.size()},
                                {"type", "SCALAR"}});
}

int Document::add_image(EmbeddedImage image, const std::string& name) {
  Json item = {{"mimeType", image.mime}};
  if (!name.empty()) item["name"] = name;
  images.push_back(std::move(image));
  return push("images", std::move(item));
}

void Document::use_extension(const std::string& name, bool required) {
  auto add = [&](const char* key) {
    Json& list = json[key];
    if (!list.is_array()) list = Json::array();
    if (std::find(list.begin(), list.end(), name) == list.end()) list.push_back(name);
  };
  add("extensionsUsed");
  if (required) add("extensionsRequired");
}

MeshAccessors add_mesh(Document& doc, const Mesh& mesh, bool force_texcoord) {
  MeshAccessors out;
  if (mesh.triangle_count() == 0) return out;  // glTF has no empty primitives: callers skip
  Mesh m = mesh.indexed() ? mesh : weld_identical(mesh);
  fill_smooth_normals(m);
  const std::size_t n = m.vertices.size();
  std::vector<float> positions(3 * n), normals(3 * n), uvs;
  const bool texcoord = (m.attributes & kTexCoord) || force_texcoord;
  if (texcoord) uvs.resize(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vertex& v = m.vertices[i];
    std::copy_n(&v.position.x, 3, &positions[3 * i]);
    std::copy_n(&v.normal.x, 3, &normals[3 * i]);
    if (texcoord) {
      const glm::vec2 uv = (m.attributes & kTexCoord) ? v.uv : glm::vec2(0.0f);
      uvs[2 * i] = uv.x;
      uvs[2 * i + 1] = 1.0f - uv.y;
    }
  }
  out.position = doc.add_floats(positions.data(), n, 3, kArrayBuffer, true);
  out.normal = doc.add_floats(normals.data(), n, 3, kArrayBuffer, false);
  if (texcoord) out.texcoord = doc.add_floats(uvs.data(), n, 2, kArrayBuffer, false);
  out.indices = doc.add_indices(m.indices);
  out.vertices = n;
  out.triangles = m.triangle_count();
  return out;
}

}  // namespace cg::gltf
