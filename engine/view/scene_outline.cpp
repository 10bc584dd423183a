#include "view/scene_outline.hpp"

#include <cmath>
#include <cstdio>
#include <numeric>
#include <type_traits>

#include "view/selection.hpp"

namespace cg::view {

namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", std::abs(v) < 5e-5 ? 0.0 : v);
  return text;
}

std::string colour_text(const glm::vec3& c) {
  return std::to_string(std::lround(c.r * 255.0f)) + " " + std::to_string(std::lround(c.g * 255.0f)) +
         " " + std::to_string(std::lround(c.b * 255.0f));
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

std::vector<std::vector<int>> group_children(const scene::Scene& scene) {
  std::vector<std::vector<int>> children(scene.groups.size());
  for (std::size_t i = 1; i < scene.groups.size(); ++i) {
    const int parent = scene.groups[i].parent;
    if (parent >= 0) children[static_cast<std::size_t>(parent)].push_back(static_cast<int>(i));
  }
  return children;
}

std::string group_text(const scene::Scene& scene, int group) {
  std::size_t subgroups = 0;
  for (const scene::Group& g : scene.groups) subgroups += g.parent == group ? 1 : 0;
  const scene::Group& g = scene.groups[static_cast<std::size_t>(group)];
  std::vector<std::string> parts;
  if (!g.models.empty()) parts.push_back(plural(g.models.size(), "model", "models"));
  if (subgroups > 0) parts.push_back(plural(subgroups, "group", "groups"));
  std::string text = "group " + std::to_string(group);
  for (std::size_t i = 0; i < parts.size(); ++i) text.append(i == 0 ? ": " : ", ").append(parts[i]);
  const std::string hint = group_hint(scene, group);
  if (!hint.empty()) text.append(" (").append(hint).append(")");
  return text;
}

std::string model_hint(const scene::Scene& scene, const scene::Model& model) {
  const std::string& name =
      model.texture >= 0 ? scene.textures[static_cast<std::size_t>(model.texture)].path : model.file;
  const auto slash = name.find_last_of('/');
  return slash == std::string::npos ? name : name.substr(slash + 1);
}

std::string group_hint(const scene::Scene& scene, int group) {
  for (std::size_t i = static_cast<std::size_t>(group); i < scene.groups.size(); ++i) {
    if (!group_within(scene, static_cast<int>(i), group)) break;  // pre-order: the subtree is a run
    if (!scene.groups[i].models.empty()) return model_hint(scene, scene.groups[i].models.front());
  }
  return "";
}

std::string point_text(const glm::vec3& p) { return number(p.x) + " " + number(p.y) + " " + number(p.z); }

std::string transform_text(const scene::Transform& transform) {
  return std::visit(
      [](const auto& op) -> std::string {
        using T = std::decay_t<decltype(op)>;
        if constexpr (std::is_same_v<T, scene::Translate>) return "translate " + point_text(op.offset);
        else if constexpr (std::is_same_v<T, scene::Rotate>)
          return "rotate " + number(op.angle_degrees) + "\u00b0 about " + point_text(op.axis);
        else if constexpr (std::is_same_v<T, scene::Scale>) return "scale " + point_text(op.factors);
        else if constexpr (std::is_same_v<T, scene::TimedRotate>)
          return "rotate 360\u00b0 every " + number(op.period) + " s about " + point_text(op.axis);
        else
          return "translate along " + plural(op.points.size(), "point", "points") + ", a lap every " +
                 number(op.period) + " s" + (op.align ? ", aligned" : "");
      },
      transform.op);
}

std::string model_text(const scene::Scene& scene, const scene::Model& model) {
  const Mesh& mesh = scene.meshes[model.mesh].mesh;
  return model.file + ": " + plural(mesh.triangle_count(), "triangle", "triangles");
}

std::vector<std::string> model_details(const scene::Scene& scene, const scene::Model& model) {
  std::vector<std::string> lines;
  lines.push_back("file " + scene.meshes[model.mesh].path);
  const scene::Material& m = model.material;
  if (model.has_color)
    lines.push_back("diffuse " + colour_text(m.diffuse) + ", ambient " + colour_text(m.ambient) +
                    ", specular " + colour_text(m.specular) + ", emissive " + colour_text(m.emissive) +
                    ", shininess " + number(m.shininess));
  else
    lines.push_back("material: the default (no <color>)");
  lines.push_back(model.texture >= 0 ? "texture " + scene.textures[static_cast<std::size_t>(model.texture)].path
                                     : std::string("no texture"));
  return lines;
}

const char* light_type_name(scene::LightType type) {
  switch (type) {
    case scene::LightType::kPoint: return "point";
    case scene::LightType::kDirectional: return "directional";
    case scene::LightType::kSpot: return "spot";
  }
  return "?";
}

std::string light_text(const scene::Light& light) {
  switch (light.type) {
    case scene::LightType::kPoint: return "point at " + point_text(light.position);
    case scene::LightType::kDirectional: return "directional towards " + point_text(light.direction);
    case scene::LightType::kSpot:
      return "spot at " + point_text(light.position) + " towards " + point_text(light.direction) +
             ", cutoff " + number(light.cutoff_degrees) + "\u00b0";
  }
  return "?";
}

double scene_cycle(const scene::Scene& scene) {
  constexpr long long kMaxCycleMs = 3600LL * 1000;
  double longest = 0.0;
  long long lcm_ms = 1;
  bool whole = true;
  for (const scene::Group& g : scene.groups)
    for (const scene::Transform& t : g.transforms) {
      double period = 0.0;
      if (const auto* r = std::get_if<scene::TimedRotate>(&t.op)) period = r->period;
      else if (const auto* p = std::get_if<scene::TimedTranslate>(&t.op)) period = p->period;
      else continue;
      longest = std::max(longest, period);
      const double ms = period * 1000.0;
      if (!whole || std::abs(ms - std::round(ms)) > 1e-6 * std::max(1.0, ms) || ms < 1.0 ||
          ms > static_cast<double>(kMaxCycleMs)) {
        whole = false;
        continue;
      }
      lcm_ms = std::lcm(lcm_ms, std::llround(ms));
      if (lcm_ms > kMaxCycleMs) whole = false;
    }
  if (longest == 0.0) return 0.0;
  return whole ? static_cast<double>(lcm_ms) / 1000.0 : longest;
}

}  // namespace cg::view
