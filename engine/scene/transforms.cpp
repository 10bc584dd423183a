// <translate> (static or a timed Catmull-Rom path), <rotate> (static or timed) and <scale>.
#include "cg/text.hpp"
#include "scene/attributes.hpp"
#include "scene/elements.hpp"

namespace cg::scene {

namespace {

// The course's minimum: one point before the first segment and one after the last.
constexpr std::size_t kMinPathPoints = 4;

Transform read_translate(const tinyxml2::XMLElement& e, const LoadContext& ctx) {
  Attributes a(e, ctx);
  Transform t;
  t.where = ctx.at(e);
  const std::optional<double> time = a.optional_seconds({"time"});
  if (!time) {
    t.op = Translate{a.vector({"x"}, {"y"}, {"z"}, glm::vec3(0.0f))};
    a.warn_unknown();
    for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
      ctx.warn(c->GetLineNum(), tag(*c) + " ignored: its <translate> has no time");
    return t;
  }
  TimedTranslate path;
  path.period = *time;
  path.align = a.flag({"align"});
  a.warn_unknown();
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (!is(*c, "point")) {
      ctx.unknown_element(*c);
      continue;
    }
    Attributes p(*c, ctx);
    path.points.push_back(p.vector({"x"}, {"y"}, {"z"}, glm::vec3(0.0f)));
    p.warn_unknown();
  }
  if (path.points.size() < kMinPathPoints)
    ctx.fail(e, "timed <translate> needs at least " + std::to_string(kMinPathPoints) + " <point>s, has " +
                    std::to_string(path.points.size()));
  t.op = std::move(path);
  return t;
}

Transform read_rotate(const tinyxml2::XMLElement& e, const LoadContext& ctx) {
  Attributes a(e, ctx);
  Transform t;
  t.where = ctx.at(e);
  const std::optional<double> time = a.optional_seconds({"time"});
  std::optional<float> angle;
  if (time) {
    if (a.has({"angle"})) ctx.warn(e.GetLineNum(), "<rotate> has both time and angle; angle ignored");
  } else {
    angle = ctx.dialect == Dialect::kOldScene ? a.number_or({"angle"}, 0.0f) : a.optional_number({"angle"});
    if (!angle) ctx.fail(e, "<rotate> needs attribute angle (or time)");
  }
  const glm::vec3 axis = a.vector({"x", "axisX"}, {"y", "axisY"}, {"z", "axisZ"}, glm::vec3(0.0f));
  if (axis == glm::vec3(0.0f)) ctx.fail(e, "<rotate> axis is the zero vector");
  a.warn_unknown();
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
    ctx.unknown_element(*c);
  if (time) {
    t.op = TimedRotate{*time, axis};
  } else {
    t.op = Rotate{*angle, axis};
  }
  return t;
}

Transform read_scale(const tinyxml2::XMLElement& e, const LoadContext& ctx) {
  Attributes a(e, ctx);
  Transform t;
  t.where = ctx.at(e);
  t.op = Scale{a.vector({"x"}, {"y"}, {"z"}, glm::vec3(1.0f))};
  a.warn_unknown();
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
    ctx.unknown_element(*c);
  return t;
}

}  // namespace

bool read_transform(const tinyxml2::XMLElement& e, const LoadContext& ctx, std::vector<Transform>& out) {
  if (is(e, "translate")) {
    out.push_back(read_translate(e, ctx));
  } else if (is(e, "rotate")) {
    out.push_back(read_rotate(e, ctx));
  } else if (is(e, "scale")) {
    out.push_back(read_scale(e, ctx));
  } else {
    return false;
  }
  return true;
}

}  // namespace cg::scene
