// <model>: its file, texture and material.
#include <array>

#include "cg/model_io.hpp"
#include "cg/text.hpp"
#include "scene/attributes.hpp"
#include "scene/elements.hpp"

namespace cg::scene {

namespace {

constexpr float kMaxShininess = 128.0f;  // OpenGL's GL_SHININESS range

// <diffuse R G B/> and its kin: 0..255 each (leading zeros as in "00" are fine).
glm::vec3 read_rgb255(const tinyxml2::XMLElement& e, const LoadContext& ctx) {
  Attributes a(e, ctx);
  glm::vec3 c;
  const std::array<std::string_view, 3> names{"R", "G", "B"};
  for (int i = 0; i < 3; ++i) {
    c[i] = a.number({names[static_cast<std::size_t>(i)]});
    if (c[i] < 0.0f || c[i] > 255.0f)
      ctx.fail(e, tag(e) + " " + std::string(names[static_cast<std::size_t>(i)]) + " = " + number_text(c[i]) +
                      " is outside 0..255");
  }
  a.warn_unknown();
  return c / 255.0f;
}

float read_shininess(Attributes& a, const LoadContext& ctx, Names names, float fallback) {
  const float s = a.number_or(names, fallback);
  if (s < 0.0f || s > kMaxShininess)
    ctx.fail(a.line(), "shininess " + number_text(s) + " is outside 0..128");
  return s;
}

// <color> with <diffuse> <ambient> <specular> <emissive> <shininess>; absent parts keep the
// staff's defaults.
Material read_color(const tinyxml2::XMLElement& e, const LoadContext& ctx) {
  Attributes(e, ctx).warn_unknown();
  Material m;
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (is(*c, "diffuse")) {
      m.diffuse = read_rgb255(*c, ctx);
    } else if (is(*c, "ambient")) {
      m.ambient = read_rgb255(*c, ctx);
    } else if (is(*c, "specular")) {
      m.specular = read_rgb255(*c, ctx);
    } else if (is(*c, "emissive")) {
      m.emissive = read_rgb255(*c, ctx);
    } else if (is(*c, "shininess")) {
      Attributes a(*c, ctx);
      if (!a.has({"value"})) ctx.fail(*c, "<shininess> needs attribute value");
      m.shininess = read_shininess(a, ctx, {"value"}, 0.0f);
      a.warn_unknown();
    } else {
      ctx.unknown_element(*c);
    }
  }
  return m;
}

// Old-dialect material attributes (0..1), e.g. diffR diffG diffB; the spellings projects used are
// all accepted. A colour with any component given starts from black; true when one was given.
bool read_attr_colour(Attributes& a, const LoadContext& ctx, std::initializer_list<std::string_view> prefixes,
                      glm::vec3& out) {
  bool any = false;
  glm::vec3 c(0.0f);
  const char* channels[3] = {"R", "G", "B"};
  for (int i = 0; i < 3; ++i) {
    std::optional<float> v;
    for (std::string_view p : prefixes) {
      const std::optional<float> got = a.optional_number({std::string(p) + channels[i]});
      if (got && !v) v = got;
    }
    if (!v) continue;
    if (*v < 0.0f || *v > 1.0f)
      ctx.fail(a.line(), "material " + std::string(*prefixes.begin()) + channels[i] + " = " + number_text(*v) +
                             " is outside 0..1");
    c[i] = *v;
    any = true;
  }
  if (any) out = c;
  return any;
}

}  // namespace

void read_model(const tinyxml2::XMLElement& e, const LoadContext& ctx, AssetResolver& assets,
                std::vector<Model>& out) {
  Attributes a(e, ctx);
  Model model;
  model.where = ctx.at(e);
  model.file = a.required_text({"file"});
  const std::string layout = a.text({"layout"}).value_or("");
  if (const std::optional<std::string> bad = model_layout_error(layout); bad && !layout.empty()) ctx.fail(e, *bad);
  const std::vector<AssetResolver::ModelPart> parts = assets.model_parts(model.file, model.where, layout);
  model.mesh = parts.front().mesh;
  if (const std::optional<std::string> texture = a.text({"texture"}))
    model.texture = assets.texture(*texture, model.where);

  bool colour = false;
  colour |= read_attr_colour(a, ctx, {"diff"}, model.material.diffuse);
  colour |= read_attr_colour(a, ctx, {"amb", "ambi"}, model.material.ambient);
  colour |= read_attr_colour(a, ctx, {"spec"}, model.material.specular);
  colour |= read_attr_colour(a, ctx, {"emi", "emis", "emiss"}, model.material.emissive);
  if (a.has({"shininess", "shine", "shin"})) {
    model.material.shininess = read_shininess(a, ctx, {"shininess", "shine", "shin"}, 0.0f);
    colour = true;
  }
  a.warn_unknown();

  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (is(*c, "texture")) {
      Attributes t(*c, ctx);
      if (model.texture >= 0) ctx.warn(c->GetLineNum(), "second texture for this <model>; this one is used");
      model.texture = assets.texture(t.required_text({"file"}), ctx.at(*c));
      t.warn_unknown();
    } else if (is(*c, "color") || is(*c, "colour")) {
      if (colour) ctx.warn(c->GetLineNum(), "<model> has material attributes and a <color>; <color> is used");
      model.material = read_color(*c, ctx);
      colour = true;
    } else {
      ctx.unknown_element(*c);
    }
  }
  model.has_color = colour;
  for (const AssetResolver::ModelPart& part : parts) {
    Model m = model;
    m.mesh = part.mesh;
    if (!colour && part.material) m.material = *part.material, m.has_color = part.colour_given;
    if (m.texture < 0) m.texture = part.texture;
    out.push_back(std::move(m));
  }
}

}  // namespace cg::scene
