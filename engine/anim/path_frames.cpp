#include "anim/path_frames.hpp"

#include <algorithm>
#include <cmath>


namespace cg::anim {

namespace {

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// `r` made unit and perpendicular to the unit `x`; where that is not possible, the up that one
// step of the slides' rule gives from `previous`.
glm::vec3 across(glm::vec3 r, glm::vec3 x, glm::vec3 previous) {
  r -= glm::dot(r, x) * x;
  const float len = glm::length(r);
  return len > 1e-6f && std::isfinite(len) ? r / len : align_frame(x, previous)[1];
}

// The frame at (x1, t1) carried from (x0, t0, r0) by double reflection: reflect in the plane
// halfway between the two points, then in the plane that takes the reflected tangent onto t1.
// Both are orthogonal maps, so r stays unit and perpendicular to the tangent; a repeated point
// (v1 = 0) or an unchanged tangent (v2 = 0) skips its reflection.
glm::vec3 double_reflection(glm::vec3 x0, glm::vec3 t0, glm::vec3 r0, glm::vec3 x1, glm::vec3 t1) {
  const glm::vec3 v1 = x1 - x0;
  const float c1 = glm::dot(v1, v1);
  glm::vec3 r = r0, t = t0;
  if (c1 > 0.0f) {
    r -= (2.0f / c1) * glm::dot(v1, r) * v1;
    t -= (2.0f / c1) * glm::dot(v1, t) * v1;
  }
  const glm::vec3 v2 = t1 - t;
  const float c2 = glm::dot(v2, v2);
  if (c2 > 0.0f) r -= (2.0f / c2) * glm::dot(v2, r) * v2;
  return across(r, t1, r0);
}

// r turned by `radians` about the unit x it is perpendicular to.
glm::vec3 turn_about(glm::vec3 r, glm::vec3 x, float radians) {
  return std::cos(radians) * r + std::sin(radians) * glm::cross(x, r);
}

double wrap(double f) {
  const double w = f - std::floor(f);
  return w < 1.0 ? w : 0.0;
}

}  // namespace

glm::mat3 align_frame(glm::vec3 tangent, glm::vec3 previous_up) {
  const float len = glm::length(tangent);
  const glm::vec3 x = len > 1e-12f && std::isfinite(len) ? tangent / len : glm::vec3(1.0f, 0.0f, 0.0f);
  const float up_len = glm::length(previous_up);
  glm::vec3 up = up_len > 1e-12f && std::isfinite(up_len) ? previous_up / up_len : glm::vec3(0.0f, 1.0f, 0.0f);
  if (std::abs(glm::dot(x, up)) > 0.999f)
    up = std::abs(x.z) <= std::abs(x.x) ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 z = glm::normalize(glm::cross(x, up));
  return glm::mat3(x, glm::cross(z, x), z);
}

PathFrames::PathFrames(std::span<const glm::vec3> points) : points_(points.begin(), points.end()) {
  float extent = 0.0f;
  for (const glm::vec3& p : points_)
    if (finite(p)) extent = std::max(extent, glm::length(p - points_.front()));
  tiny_ = extent * 1e-6f;

  const int steps = static_cast<int>(std::max<std::size_t>(points_.size(), 1)) * kStepsPerSegment;
  steps_.resize(static_cast<std::size_t>(steps));
  Point p = point(0.0);
  const glm::vec3 up0 = align_frame(p.tangent, glm::vec3(0.0f, 1.0f, 0.0f))[1];  // the slides' first step
  glm::vec3 r = up0;
  steps_[0] = {p, up0};
  for (int k = 1; k <= steps; ++k) {
    const Point next = point(k == steps ? 0.0 : static_cast<double>(k) / steps);
    r = double_reflection(p.position, p.tangent, r, next.position, next.tangent);
    p = next;
    if (k < steps) steps_[static_cast<std::size_t>(k)] = {p, r};
  }
  // Back at lap fraction 0 with the same tangent: r is the first up turned by the twist about it.
  twist_ = std::atan2(glm::dot(glm::cross(r, up0), p.tangent), glm::dot(r, up0));
  if (!std::isfinite(twist_)) twist_ = 0.0f;
}

glm::vec3 PathFrames::unit_tangent(const CurveSample& s, double lap_fraction) const {
  const float len = glm::length(s.derivative);
  if (len > tiny_ && std::isfinite(len)) return s.derivative / len;
  // A stop (e.g. at a repeated point): the way the curve goes on from here, a little later.
  const glm::vec3 ahead = catmull_rom_loop(points_, lap_fraction + 1e-3 / steps()).position - s.position;
  const float ahead_len = glm::length(ahead);
  if (ahead_len > 0.0f && std::isfinite(ahead_len)) return ahead / ahead_len;
  return glm::vec3(1.0f, 0.0f, 0.0f);
}

PathFrames::Point PathFrames::point(double lap_fraction) const {
  const CurveSample s = catmull_rom_loop(points_, lap_fraction);
  return {s.position, unit_tangent(s, lap_fraction)};
}

glm::vec3 PathFrames::tangent(double lap_fraction) const { return point(wrap(lap_fraction)).tangent; }

glm::mat3 PathFrames::at(double lap_fraction) const {
  const double f = wrap(lap_fraction);
  return at(f, catmull_rom_loop(points_, f));
}

glm::mat3 PathFrames::at(double f, const CurveSample& sample) const {
  const int steps = this->steps();
  const double scaled = f * steps;  // NaN or out of [0, 1) (a caller's slip) still picks a step
  const int k = scaled >= 0.0 ? static_cast<int>(std::min(scaled, static_cast<double>(steps - 1))) : 0;
  const Step& before = steps_[static_cast<std::size_t>(k)];
  const glm::vec3 x = unit_tangent(sample, f);
  const glm::vec3 carried = double_reflection(before.at.position, before.at.tangent, before.up, sample.position, x);
  const glm::vec3 y = twist_ != 0.0f ? turn_about(carried, x, twist_ * static_cast<float>(f)) : carried;
  return glm::mat3(x, y, glm::cross(x, y));
}

}  // namespace cg::anim
