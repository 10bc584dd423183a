// <window> and <camera>.
#include <cmath>

#include "scene/attributes.hpp"
#include "scene/elements.hpp"

namespace cg::scene {

namespace {

constexpr int kMaxWindowSide = 16384;

glm::vec3 read_xyz(const tinyxml2::XMLElement& e, const LoadContext& ctx) {
  Attributes a(e, ctx);
  const glm::vec3 v = a.vector({"x"}, {"y"}, {"z"}, glm::vec3(0.0f));
  a.warn_unknown();
  return v;
}

std::string words(glm::vec3 v) { return number_text(v.x) + " " + number_text(v.y) + " " + number_text(v.z); }

// True when `up` is far enough from the view direction to make a camera frame.
bool across(const glm::dvec3& view, glm::vec3 up) {
  const glm::dvec3 up_direction = glm::dvec3(up) / glm::length(glm::dvec3(up));
  return glm::length(glm::cross(view / glm::length(view), up_direction)) > 1e-6;
}

// The up used where the file's is zero or along the view: +y, or -z when looking along y.
glm::vec3 fallback_up(const glm::dvec3& view) {
  const glm::vec3 y(0.0f, 1.0f, 0.0f);
  return across(view, y) ? y : glm::vec3(0.0f, 0.0f, -1.0f);
}

}  // namespace

Window read_window(const tinyxml2::XMLElement& e, const LoadContext& ctx) {
  Attributes a(e, ctx);
  Window w;
  w.width = a.positive_int({"width"}, kMaxWindowSide);
  w.height = a.positive_int({"height"}, kMaxWindowSide);
  w.from_file = true;
  a.warn_unknown();
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
    ctx.unknown_element(*c);
  return w;
}

Camera read_camera(const tinyxml2::XMLElement& e, const LoadContext& ctx) {
  Attributes(e, ctx).warn_unknown();
  Camera cam;
  cam.from_file = true;
  const tinyxml2::XMLElement* position = nullptr;
  const tinyxml2::XMLElement* look_at = nullptr;
  const tinyxml2::XMLElement* up = nullptr;
  const tinyxml2::XMLElement* projection = nullptr;
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    const tinyxml2::XMLElement** slot = is(*c, "position")     ? &position
                                        : is(*c, "lookAt")     ? &look_at
                                        : is(*c, "up")         ? &up
                                        : is(*c, "projection") ? &projection
                                                               : nullptr;
    if (!slot) {
      ctx.unknown_element(*c);
    } else if (*slot) {
      ctx.warn(c->GetLineNum(), "second " + tag(*c) + " in <camera> ignored");
    } else {
      *slot = c;
    }
  }
  if (!position) ctx.fail(e, "<camera> needs a <position>");
  if (!look_at) ctx.fail(e, "<camera> needs a <lookAt>");
  cam.position = read_xyz(*position, ctx);
  cam.look_at = read_xyz(*look_at, ctx);
  if (up) cam.up = read_xyz(*up, ctx);
  if (projection) {
    Attributes a(*projection, ctx);
    cam.fov_degrees = a.number_or({"fov"}, cam.fov_degrees);
    cam.near_plane = a.number_or({"near"}, cam.near_plane);
    cam.far_plane = a.number_or({"far"}, cam.far_plane);
    a.warn_unknown();
  }

  // In double: a float difference of coordinates near 3e38 overflows, and a float length of a
  // vector with components past 2e19 does too; neither is "parallel".
  const glm::dvec3 view = glm::dvec3(cam.look_at) - glm::dvec3(cam.position);
  if (view == glm::dvec3(0.0))
    ctx.fail(*look_at, "camera lookAt equals its position (" + words(cam.position) + "): no view direction");
  // The renderer works in float, lengths included: refuse what overflows there.
  if (!std::isfinite(glm::length(glm::vec3(view))))
    ctx.fail(*look_at, "camera lookAt (" + words(cam.look_at) + ") is too far from its position (" +
                           words(cam.position) + "): the view direction overflows a float");
  const int up_line = up ? up->GetLineNum() : e.GetLineNum();
  if (!std::isfinite(glm::length(cam.up)))
    ctx.fail(up_line, "camera up (" + words(cam.up) + ") is so long that its length overflows a float");
  if (cam.up == glm::vec3(0.0f)) {
    cam.up = fallback_up(view);
    ctx.assume(Assumption::kCameraUp, up_line, "camera up is the zero vector", "read as " + words(cam.up));
  } else if (!across(view, cam.up)) {
    const std::string refusal = "camera up (" + words(cam.up) + ") is parallel to the view direction (" +
                                words(glm::vec3(view)) + "); give an <up> across it";
    cam.up = fallback_up(view);
    ctx.assume(Assumption::kCameraUp, up_line, refusal, "read as " + words(cam.up));
  }
  const int proj_line = projection ? projection->GetLineNum() : e.GetLineNum();
  if (!(cam.fov_degrees > 0.0f && cam.fov_degrees < 180.0f))
    ctx.fail(proj_line, "projection fov " + number_text(cam.fov_degrees) + " is outside (0, 180) degrees");
  // The renderer's perspective divides by tan(fov / 2) in float: a fov so small that it
  // overflows draws nothing, so it is refused by name.
  if (!std::isfinite(1.0f / std::tan(glm::radians(cam.fov_degrees) / 2.0f)))
    ctx.fail(proj_line, "projection fov " + number_text(cam.fov_degrees) +
                            " is so small that the projection overflows a float");
  if (!(cam.near_plane > 0.0f))
    ctx.fail(proj_line, "projection near " + number_text(cam.near_plane) + " must be more than 0");
  if (!(cam.far_plane > cam.near_plane))
    ctx.fail(proj_line, "projection far " + number_text(cam.far_plane) + " must be more than near " +
                            number_text(cam.near_plane));
  return cam;
}

}  // namespace cg::scene
