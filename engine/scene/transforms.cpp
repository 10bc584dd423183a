// <translate> (static or a timed Catmull-Rom path), <rotate> (static or timed) and <scale>.
#include <algorithm>

#include "cg/text.hpp"
#include "scene/attributes.hpp"
#include "scene/elements.hpp"

namespace cg::scene {

namespace {

// The course's minimum: one point before the first segment and one after the last.
constexpr std::size_t kMinPathPoints = 4;

// The same closed loop run the other way: position(t) of the result is position(-t) of `points`
// (segment i runs from point i to point i + 1, so the first point stays and the rest reverse).
std::vector<glm::vec3> run_backwards(std::vector<glm::vec3> points) {
  if (points.size() > 2) std::reverse(points.begin() + 1, points.end());
  return points;
}

std::vector<glm::vec3> read_points(const tinyxml2::XMLElement& e, const LoadContext& ctx) {
  std::vector<glm::vec3> points;
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (!is(*c, "point")) {
      ctx.unknown_element(*c);
      continue;
    }
    Attributes p(*c, ctx);
    points.push_back(p.vector({"x"}, {"y"}, {"z"}, glm::vec3(0.0f)));
    p.warn_unknown();
  }
  return points;
}

// Appends the translate `e`, or nothing when it is a path too short to move along.
void read_translate(const tinyxml2::XMLElement& e, const LoadContext& ctx, std::vector<Transform>& out) {
  Attributes a(e, ctx);
  Transform t;
  t.where = ctx.at(e);
  const std::optional<Duration> time = a.optional_duration({"time"});
  if (!time) {
    t.op = Translate{a.vector({"x"}, {"y"}, {"z"}, glm::vec3(0.0f))};
    a.warn_unknown();
    for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
      ctx.warn(c->GetLineNum(), tag(*c) + " ignored: its <translate> has no time");
    out.push_back(std::move(t));
    return;
  }
  TimedTranslate path;
  path.period = time->seconds;
  path.align = a.flag({"align"});
  a.warn_unknown();
  path.points = read_points(e, ctx);
  if (path.points.size() < kMinPathPoints) {
    ctx.assume(Assumption::kShortPath, e.GetLineNum(),
               "timed <translate> needs at least " + std::to_string(kMinPathPoints) + " <point>s, has " +
                   std::to_string(path.points.size()),
               "read as no motion");
    return;
  }
  if (time->backwards) path.points = run_backwards(std::move(path.points));
  t.op = std::move(path);
  out.push_back(std::move(t));
}

Transform read_rotate(const tinyxml2::XMLElement& e, const LoadContext& ctx) {
  Attributes a(e, ctx);
  Transform t;
  t.where = ctx.at(e);
  const std::optional<Duration> time = a.optional_duration({"time"});
  float angle = 0.0f;
  if (time) {
    if (a.has({"angle"})) ctx.warn(e.GetLineNum(), "<rotate> has both time and angle; angle ignored");
  } else if (ctx.dialect == Dialect::kOldScene) {
    angle = a.number_or({"angle"}, 0.0f);
  } else if (const std::optional<float> given = a.optional_number({"angle"})) {
    angle = *given;
  } else {
    ctx.assume(Assumption::kMissingValue, e.GetLineNum(), "<rotate> needs attribute angle (or time)", "read as 0");
  }
  glm::vec3 axis = a.vector({"x", "axisX"}, {"y", "axisY"}, {"z", "axisZ"}, glm::vec3(0.0f));
  a.warn_unknown();
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
    ctx.unknown_element(*c);
  if (axis == glm::vec3(0.0f)) {
    ctx.assume(Assumption::kZeroAxis, e.GetLineNum(), "<rotate> axis is the zero vector", "read as no rotation");
    t.op = Rotate{0.0f, glm::vec3(0.0f, 1.0f, 0.0f)};
    return t;
  }
  if (time) {
    t.op = TimedRotate{time->seconds, time->backwards ? -axis : axis};
  } else {
    t.op = Rotate{angle, axis};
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
    read_translate(e, ctx, out);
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
