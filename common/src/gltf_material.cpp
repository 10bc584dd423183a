// The fixed-function material <-> glTF metallic-roughness mapping (docs/formats.md, "Materials").
#include <algorithm>
#include <cmath>

#include "cg/gltf.hpp"

namespace cg::gltf {

// Blinn-Phong exponent n and GGX: alpha^2 = 2 / (n + 2), and glTF's roughness is sqrt(alpha).
float roughness_for(const glm::vec3& specular, float shininess) {
  if (std::max({specular.r, specular.g, specular.b}) <= 0.0f) return 1.0f;
  return static_cast<float>(std::pow(2.0 / (std::max(shininess, 0.0f) + 2.0), 0.25));
}

float shininess_for(float roughness) {
  if (!(roughness < 1.0f)) return 0.0f;
  const double r = std::max(roughness, 0.01f);
  return static_cast<float>(std::clamp(2.0 / (r * r * r * r) - 2.0, 0.0, 128.0));
}

namespace {

glm::vec3 clamp01(const glm::vec3& c) { return glm::clamp(c, glm::vec3(0.0f), glm::vec3(1.0f)); }

}  // namespace

Json material_json(Document& doc, const FixedMaterial& m, int texture, bool unlit,
                   const glm::vec3& unlit_colour, const std::string& name) {
  Json pbr = Json::object();
  const glm::vec3 base = clamp01(unlit ? unlit_colour : m.diffuse);
  pbr["baseColorFactor"] = vec(glm::vec4(base, 1.0f));
  if (texture >= 0) pbr["baseColorTexture"] = {{"index", texture}};
  pbr["metallicFactor"] = 0;
  pbr["roughnessFactor"] = number(unlit ? 1.0f : roughness_for(m.specular, m.shininess));
  Json out = Json::object();
  if (!name.empty()) out["name"] = name;
  out["pbrMetallicRoughness"] = std::move(pbr);
  const glm::vec3 emissive = clamp01(m.emissive);
  if (!unlit && emissive != glm::vec3(0.0f)) out["emissiveFactor"] = vec(emissive);
  if (unlit) {
    out["extensions"] = {{"KHR_materials_unlit", Json::object()}};
    doc.use_extension("KHR_materials_unlit");
  }
  out["extras"] = {{"cg_fixed_function",
                    {{"diffuse", vec(m.diffuse)},
                     {"ambient", vec(m.ambient)},
                     {"specular", vec(m.specular)},
                     {"emissive", vec(m.emissive)},
                     {"shininess", number(m.shininess)},
                     {"colour_given", m.colour_given}}}};
  return out;
}

}  // namespace cg::gltf
