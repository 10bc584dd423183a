// <lights> and <light>.
#include "cg/text.hpp"
#include "scene/attributes.hpp"
#include "scene/elements.hpp"

namespace cg::scene {

namespace {

// Fixed-function OpenGL guarantees this many lights; more are kept but the renderer may drop them.
constexpr std::size_t kMaxLights = 8;

std::optional<LightType> light_type(const std::string& name) {
  const std::string t = to_lower(trim(name));
  if (t == "point") return LightType::kPoint;
  if (t == "directional") return LightType::kDirectional;
  if (t == "spot" || t == "spotlight") return LightType::kSpot;
  return std::nullopt;
}

// Old-dialect colour attributes such as diffR diffG diffB (0..1); `fallback` when none is given.
glm::vec3 light_colour(Attributes& a, const LoadContext& ctx, std::string_view prefix, glm::vec3 fallback) {
  const std::string r = std::string(prefix) + "R", g = std::string(prefix) + "G", b = std::string(prefix) + "B";
  const auto vr = a.optional_number({r}), vg = a.optional_number({g}), vb = a.optional_number({b});
  if (!vr && !vg && !vb) return fallback;
  const glm::vec3 c(vr.value_or(0.0f), vg.value_or(0.0f), vb.value_or(0.0f));
  for (int i = 0; i < 3; ++i)
    if (c[i] < 0.0f || c[i] > 1.0f)
      ctx.fail(a.line(), "light colour " + std::string(prefix) + " component " + number_text(c[i]) +
                             " is outside 0..1");
  return c;
}

Light read_light(const tinyxml2::XMLElement& e, const LoadContext& ctx) {
  Attributes a(e, ctx);
  Light light;
  light.where = ctx.at(e);
  const std::string type_name = a.required_text({"type"});
  const std::optional<LightType> type = light_type(type_name);
  if (!type)
    ctx.fail(e, "light type " + cg::quoted(type_name) + " is not point, directional, spot or spotlight");
  light.type = *type;
  if (light.type != LightType::kDirectional)
    light.position = a.vector({"posX"}, {"posY"}, {"posZ"}, glm::vec3(0.0f));
  if (light.type != LightType::kPoint) {
    light.direction = a.vector({"dirX"}, {"dirY"}, {"dirZ"}, glm::vec3(0.0f));
    if (light.direction == glm::vec3(0.0f)) ctx.fail(e, "light direction is the zero vector");
  }
  if (light.type == LightType::kSpot) {
    light.cutoff_degrees = a.number({"cutoff"});
    if (!((light.cutoff_degrees > 0.0f && light.cutoff_degrees <= 90.0f) || light.cutoff_degrees == 180.0f))
      ctx.fail(e, "spot cutoff " + number_text(light.cutoff_degrees) + " is outside (0, 90] degrees (or 180)");
  }
  light.diffuse = light_colour(a, ctx, "diff", light.diffuse);
  light.specular = light_colour(a, ctx, "spec", light.specular);
  a.warn_unknown();
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
    ctx.unknown_element(*c);
  return light;
}

}  // namespace

void read_lights(const tinyxml2::XMLElement& e, const LoadContext& ctx, std::vector<Light>& out) {
  Attributes(e, ctx).warn_unknown();
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (!is(*c, "light")) {
      ctx.unknown_element(*c);
      continue;
    }
    out.push_back(read_light(*c, ctx));
    if (out.size() == kMaxLights + 1)
      ctx.warn(c->GetLineNum(), "more than " + std::to_string(kMaxLights) +
                                    " lights; OpenGL's fixed pipeline may show only the first " +
                                    std::to_string(kMaxLights));
  }
}

}  // namespace cg::scene
