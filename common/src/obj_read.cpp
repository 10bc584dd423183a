// Reading Wavefront OBJ models (the subset docs/formats.md describes).
#include <array>
#include <map>
#include <vector>

#include "model_text.hpp"

namespace cg::model_text {

// Wavefront OBJ: v, vt, vn, f (polygons are fanned into triangles; negative indices count back).
Mesh parse_obj(LineReader& r, std::string_view first) {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::map<std::array<long long, 3>, std::uint32_t> corner_ids;
  Mesh mesh;
  mesh.attributes = kPosition;
  bool any_uv = false, any_normal = false;
  std::string_view line = first;
  std::vector<std::uint32_t> face;
  auto resolve = [&](std::string_view s, std::size_t count, const char* what) -> long long {
    auto v = parse_int(s);
    if (!v || *v == 0) r.fail(std::string("bad ") + what + " index " + quoted(s));
    long long i = *v > 0 ? *v - 1 : static_cast<long long>(count) + *v;
    if (i < 0 || i >= static_cast<long long>(count))
      r.fail(std::string(what) + " index " + std::to_string(*v) + " out of range (" +
             std::to_string(count) + " defined)");
    return i;
  };
  do {
    std::string_view t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::string_view f[9];
    auto sp = t.find_first_of(" \t");
    std::string_view key = t.substr(0, sp);
    std::string_view rest = sp == std::string_view::npos ? std::string_view{} : t.substr(sp + 1);
    if (key == "v" || key == "vn" || key == "vt") {
      const int n = split_fields(rest, f, 4);
      const int need = key == "vt" ? 2 : 3;
      if (n < need) r.fail(std::string(key) + " needs " + std::to_string(need) + " numbers");
      if (key == "v") positions.push_back({field_float(r, f[0]), field_float(r, f[1]), field_float(r, f[2])});
      else if (key == "vn") normals.push_back({field_float(r, f[0]), field_float(r, f[1]), field_float(r, f[2])});
      else uvs.push_back({field_float(r, f[0]), field_float(r, f[1])});
    } else if (key == "f") {
      face.clear();
      std::size_t i = 0;
      while (i < rest.size()) {
        while (i < rest.size() && (rest[i] == ' ' || rest[i] == '\t')) ++i;
        if (i >= rest.size()) break;
        std::size_t j = rest.find_first_of(" \t", i);
        if (j == std::string_view::npos) j = rest.size();
        std::string_view corner = rest.substr(i, j - i);
        i = j;
        std::array<long long, 3> id{-1, -1, -1};
        std::string_view parts[3];
        int np = 0;
        std::size_t a = 0;
        while (np < 3) {
          auto b = corner.find('/', a);
          parts[np++] = corner.substr(a, b == std::string_view::npos ? std::string_view::npos : b - a);
          if (b == std::string_view::npos) break;
          a = b + 1;
        }
        id[0] = resolve(parts[0], positions.size(), "position");
        if (np > 1 && !parts[1].empty()) id[1] = resolve(parts[1], uvs.size(), "texture coordinate");
        if (np > 2 && !parts[2].empty()) id[2] = resolve(parts[2], normals.size(), "normal");
        auto [it, inserted] = corner_ids.try_emplace(id, static_cast<std::uint32_t>(mesh.vertices.size()));
        if (inserted) {
          Vertex v;
          v.position = positions[id[0]];
          if (id[1] >= 0) v.uv = uvs[id[1]], any_uv = true;
          if (id[2] >= 0) v.normal = normals[id[2]], any_normal = true;
          mesh.vertices.push_back(v);
        }
        face.push_back(it->second);
      }
      if (face.size() < 3) r.fail("a face needs at least three corners");
      for (std::size_t k = 1; k + 1 < face.size(); ++k)
        mesh.indices.insert(mesh.indices.end(), {face[0], face[k], face[k + 1]});
    }
    // o, g, s, usemtl, mtllib, l, p: not geometry this toolchain draws; skipped.
  } while (r.next(line));
  if (mesh.indices.empty()) r.fail("OBJ file has no faces");
  if (any_normal) mesh.attributes |= kNormal;
  if (any_uv) mesh.attributes |= kTexCoord;
  return mesh;
}

}  // namespace cg::model_text
