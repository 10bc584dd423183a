// <model>: its file, texture and material.
#include <array>

#include "cg/model_io.hpp"
#include "cg/text.hpp"
#include "scene/attributes.hpp"
#include "scene/colour_range.hpp"
#include "scene/elements.hpp"

namespace cg::scene {

namespace {

const std::array<std::string_view, 3> kChannels{"R", "G", "B"};

// R G B on the 0..255 scale (leading zeros as in "00" are fine), as 0..1.
glm::vec3 read_rgb255(Attributes& a, const LoadContext& ctx) {
  glm::vec3 c;
  for (std::size_t i = 0; i < 3; ++i) {
    const float v = a.number({kChannels[i]}, 0.0f);
    c[static_cast<int>(i)] = byte_channel(
        v, a.line(), ctx, tag(a.element()) + " " + std::string(kChannels[i]) + " = " + number_text(v) + " is outside 0..255");
  }
  return c / 255.0f;
}

// <diffuse R G B/> and its kin.
glm::vec3 read_rgb255(const tinyxml2::XMLElement& e, const LoadContext& ctx) {
  Attributes a(e, ctx);
  const glm::vec3 c = read_rgb255(a, ctx);
  a.warn_unknown();
  return c;
}

float read_shininess(Attributes& a, const LoadContext& ctx, Names names, float fallback) {
  return shininess_in_range(a.number_or(names, fallback), a.line(), ctx);
}

// <color> with <diffuse> <ambient> <specular> <emissive> <shininess>; absent parts keep the
// staff's defaults.
Material read_color(const tinyxml2::XMLElement& e, const LoadContext& ctx) {
  Attributes a(e, ctx);
  Material m;
  if (a.has({"R"}) || a.has({"G"}) || a.has({"B"})) {
    ctx.assume(Assumption::kColourOnColor, e.GetLineNum(), "<color> has attributes R G B of its own",
               "read as its <diffuse>");
    m.diffuse = read_rgb255(a, ctx);
  }
  a.warn_unknown();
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
    c[i] = *v;
    any = true;
  }
  if (any) out = unit_colour(c, a.line(), ctx, [&](int channel, float v) {
    return "material " + std::string(*prefixes.begin()) + channels[channel] + " = " + number_text(v) + " is outside 0..1";
  });
  return any;
}

}  // namespace

void read_model(const tinyxml2::XMLElement& e, const LoadContext& ctx, AssetResolver& assets,
                std::vector<Model>& out) {
  Attributes a(e, ctx);
  Model model;
  model.where = ctx.at(e);
  if (!a.has({"file"})) {
    ctx.assume(Assumption::kModelWithoutFile, e.GetLineNum(), "<model> needs attribute file", "skipped");
    return;
  }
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
