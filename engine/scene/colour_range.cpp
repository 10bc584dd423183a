#include "scene/colour_range.hpp"

#include <algorithm>

namespace cg::scene {

namespace {

constexpr float kMaxShininess = 128.0f;  // OpenGL's GL_SHININESS range

// The first channel of `c` outside lo..hi, or -1.
int first_outside(glm::vec3 c, float lo, float hi) {
  for (int i = 0; i < 3; ++i)
    if (c[i] < lo || c[i] > hi) return i;
  return -1;
}

std::string rgb_text(glm::vec3 c) { return number_text(c.r) + " " + number_text(c.g) + " " + number_text(c.b); }

}  // namespace

glm::vec3 unit_colour(glm::vec3 c, int line, const LoadContext& ctx, const ChannelRefusal& refusal) {
  const int bad = first_outside(c, 0.0f, 1.0f);
  if (bad < 0) return c;
  const std::string why = refusal(bad, c[bad]);
  if (first_outside(c, 0.0f, 255.0f) < 0 && c == glm::floor(c)) {
    const glm::vec3 scaled = c / 255.0f;
    ctx.assume(Assumption::kColourRescaled, line, why,
               "read as " + rgb_text(scaled) + ": the colour was written on the 0..255 scale and is divided by 255");
    return scaled;
  }
  const glm::vec3 clamped = glm::clamp(c, glm::vec3(0.0f), glm::vec3(1.0f));
  ctx.assume(Assumption::kColourClamped, line, why, "read as " + rgb_text(clamped) + ", clamped to 0..1 as OpenGL does");
  return clamped;
}

float byte_channel(float value, int line, const LoadContext& ctx, const std::string& refusal) {
  if (value >= 0.0f && value <= 255.0f) return value;
  const float clamped = std::clamp(value, 0.0f, 255.0f);
  ctx.assume(Assumption::kColourClamped, line, refusal, "read as " + number_text(clamped) + ", clamped to 0..255");
  return clamped;
}

float shininess_in_range(float value, int line, const LoadContext& ctx) {
  if (value >= 0.0f && value <= kMaxShininess) return value;
  const float clamped = std::clamp(value, 0.0f, kMaxShininess);
  ctx.assume(Assumption::kShininessClamped, line, "shininess " + number_text(value) + " is outside 0..128",
             "read as " + number_text(clamped) + ", clamped to OpenGL's range");
  return clamped;
}

}  // namespace cg::scene
