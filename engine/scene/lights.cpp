// <lights> and <light>.
#include <array>

#include "cg/text.hpp"
#include "scene/attributes.hpp"
#include "scene/colour_range.hpp"
#include "scene/elements.hpp"

namespace cg::scene {

namespace {

// Fixed-function OpenGL guarantees this many lights; more are kept but the renderer may drop them.
constexpr std::size_t kMaxLights = 8;

// OpenGL's own defaults, used where a file gives a zero direction or a spot no cutoff: light 0's
// position (0, 0, 1, 0) shines from +z; a spot shines along -z; GL_SPOT_CUTOFF is 180.
constexpr glm::vec3 kDefaultTowardsLight{0.0f, 0.0f, 1.0f};
constexpr glm::vec3 kDefaultSpotDirection{0.0f, 0.0f, -1.0f};
constexpr float kDefaultCutoff = 180.0f;

struct TypeSpelling {
  std::string_view name;
  LightType type;
  bool canonical;  // false: another spelling, read with a warning
};

constexpr std::array<TypeSpelling, 14> kTypeSpellings{{
    {"point", LightType::kPoint, true},
    {"directional", LightType::kDirectional, true},
    {"spot", LightType::kSpot, true},
    {"spotlight", LightType::kSpot, true},
    {"pointlight", LightType::kPoint, false},
    {"point_light", LightType::kPoint, false},
    {"omni", LightType::kPoint, false},
    {"dir", LightType::kDirectional, false},
    {"direction", LightType::kDirectional, false},
    {"directionnal", LightType::kDirectional, false},
    {"directionallight", LightType::kDirectional, false},
    {"directional_light", LightType::kDirectional, false},
    {"spot_light", LightType::kSpot, false},
    {"spot-light", LightType::kSpot, false},
}};

std::string_view type_name(LightType t) {
  return t == LightType::kPoint ? "point" : t == LightType::kDirectional ? "directional" : "spot";
}

LightType read_type(Attributes& a, const LoadContext& ctx) {
  const std::string written = a.required_text({"type"});
  const std::string key = to_lower(trim(written));
  const std::string refusal =
      "light type " + cg::quoted(written) + " is not point, directional, spot or spotlight";
  for (const TypeSpelling& s : kTypeSpellings) {
    if (s.name != key) continue;
    if (!s.canonical) ctx.assume(Assumption::kLightTypeSpelling, a.line(), refusal, "read as " + std::string(type_name(s.type)));
    return s.type;
  }
  ctx.fail(a.line(), refusal);
}

// Old-dialect colour attributes such as diffR diffG diffB (0..1); `fallback` when none is given.
glm::vec3 light_colour(Attributes& a, const LoadContext& ctx, std::string_view prefix, glm::vec3 fallback) {
  const std::string r = std::string(prefix) + "R", g = std::string(prefix) + "G", b = std::string(prefix) + "B";
  const auto vr = a.optional_number({r}), vg = a.optional_number({g}), vb = a.optional_number({b});
  if (!vr && !vg && !vb) return fallback;
  const glm::vec3 c(vr.value_or(0.0f), vg.value_or(0.0f), vb.value_or(0.0f));
  return unit_colour(c, a.line(), ctx, [&](int, float v) {
    return "light colour " + std::string(prefix) + " component " + number_text(v) + " is outside 0..1";
  });
}

glm::vec3 direction(Attributes& a, const LoadContext& ctx, glm::vec3 fallback) {
  const glm::vec3 d = a.vector({"dirX"}, {"dirY"}, {"dirZ"}, glm::vec3(0.0f));
  if (d != glm::vec3(0.0f)) return d;
  ctx.assume(Assumption::kZeroDirection, a.line(), "light direction is the zero vector",
             "read as OpenGL's default, " + number_text(fallback.x) + " " + number_text(fallback.y) + " " +
                 number_text(fallback.z));
  return fallback;
}

float cutoff(Attributes& a, const LoadContext& ctx) {
  if (!a.has({"cutoff"})) {
    ctx.assume(Assumption::kSpotWithoutCutoff, a.line(), "<light> needs attribute cutoff",
               "read as OpenGL's default cutoff, 180 degrees (light in every direction)");
    return kDefaultCutoff;
  }
  const float degrees = a.number({"cutoff"}, kDefaultCutoff);
  if (!((degrees > 0.0f && degrees <= 90.0f) || degrees == 180.0f))
    ctx.fail(a.line(), "spot cutoff " + number_text(degrees) + " is outside (0, 90] degrees (or 180)");
  return degrees;
}

Light read_light(const tinyxml2::XMLElement& e, const LoadContext& ctx) {
  Attributes a(e, ctx);
  Light light;
  light.where = ctx.at(e);
  light.type = read_type(a, ctx);
  if (light.type != LightType::kDirectional)
    light.position = a.vector({"posX"}, {"posY"}, {"posZ"}, glm::vec3(0.0f));
  if (light.type == LightType::kDirectional) light.direction = direction(a, ctx, kDefaultTowardsLight);
  if (light.type == LightType::kSpot) {
    light.direction = direction(a, ctx, kDefaultSpotDirection);
    light.cutoff_degrees = cutoff(a, ctx);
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
