#include "commands.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "cg/error.hpp"
#include "cg/patch.hpp"
#include "cg/text.hpp"
#include "primitives/primitives.hpp"

namespace cg::generator {

namespace {

// Largest count accepted for any one argument: beyond this the output exceeds the size limit
// anyway, and the arithmetic below stays far from overflow.
constexpr long long kMaxCount = 1'000'000;

// Sizes (lengths and radii) a primitive accepts: at least the smallest normal float, so that
// halves and fractions of a size keep their precision and every normal can be computed, and at
// most kMaxSize, so that positions and their sums stay far from float overflow.
constexpr float kMinSize = std::numeric_limits<float>::min();  // about 1.2e-38
constexpr float kMaxSize = 1e30f;

// True when `text` writes a number other than zero (its mantissa has a digit 1-9).
bool nonzero_text(const std::string& text) {
  for (char c : text) {
    if (c == 'e' || c == 'E') break;
    if (c >= '1' && c <= '9') return true;
  }
  return false;
}

float size_value(const std::string& name, const std::string& value, bool zero_allowed) {
  const char* shape = zero_allowed ? " must be a finite number >= 0, got " : " must be a finite number > 0, got ";
  const std::optional<float> v = parse_float(value);
  if (!v && why_not_number(value, NumberType::kFloat).starts_with("out of range"))
    throw ArgumentError(name + " must be at most 1e30, got " + quoted(value));
  if (!v || *v < 0.0f) throw ArgumentError(name + shape + quoted(value));
  if (*v > kMaxSize) throw ArgumentError(name + " must be at most 1e30, got " + quoted(value));
  if (*v < kMinSize && (*v != 0.0f || nonzero_text(value)))
    throw ArgumentError(name + " must be at least 1.2e-38 (the smallest normal float; smaller sizes lose their "
                               "precision), got " + quoted(value));
  if (*v == 0.0f && !zero_allowed) throw ArgumentError(name + shape + quoted(value));
  return *v;
}

float positive_size(const std::string& name, const std::string& value) { return size_value(name, value, false); }

float size_at_least_zero(const std::string& name, const std::string& value) { return size_value(name, value, true); }

int count(const std::string& name, const std::string& value, int minimum) {
  auto v = parse_int(value);
  if (!v && !why_not_number(value, NumberType::kInteger).starts_with("out of range"))
    throw ArgumentError(name + " must be an integer >= " + std::to_string(minimum) + ", got " +
                        quoted(value));
  if (v && *v < minimum)
    throw ArgumentError(name + " must be an integer >= " + std::to_string(minimum) + ", got " +
                        quoted(value));
  if (!v || *v > kMaxCount)
    throw ArgumentError(name + " must be at most " + std::to_string(kMaxCount) + ", got " + quoted(value));
  return static_cast<int>(*v);
}

using U = std::uint64_t;
using Args = std::vector<std::string>;

// Each primitive's plan: its arguments checked, and its size by formula (see primitives.hpp).
Plan plan_plane(const Args& a) {
  const float length = positive_size("length", a[0]);
  const int d = count("divisions", a[1], 1);
  const U n = static_cast<U>(d);
  return Plan{(n + 1) * (n + 1), 2 * n * n, false, [=] { return primitives::plane(length, d); }};
}

Plan plan_box(const Args& a) {
  const float length = positive_size("length", a[0]);
  const int d = count("divisions", a[1], 1);
  const U n = static_cast<U>(d);
  return Plan{6 * (n + 1) * (n + 1), 12 * n * n, false, [=] { return primitives::box(length, d); }};
}

Plan plan_sphere(const Args& a) {
  const float r = positive_size("radius", a[0]);
  const int sl = count("slices", a[1], 3), st = count("stacks", a[2], 2);
  const U s = static_cast<U>(sl), t = static_cast<U>(st);
  return Plan{(s + 1) * (t + 1), 2 * s * (t - 1), false, [=] { return primitives::sphere(r, sl, st); }};
}

Plan plan_cone(const Args& a) {
  const float r = positive_size("radius", a[0]), h = positive_size("height", a[1]);
  const int sl = count("slices", a[2], 3), st = count("stacks", a[3], 1);
  const U s = static_cast<U>(sl), t = static_cast<U>(st);
  return Plan{(s + 2) + (s + 1) * (t + 1), s + 2 * s * t - s, false, [=] { return primitives::cone(r, h, sl, st); }};
}

Plan plan_cylinder(const Args& a) {
  const float r = positive_size("radius", a[0]), h = positive_size("height", a[1]);
  const int sl = count("slices", a[2], 3), st = count("stacks", a[3], 1);
  const U s = static_cast<U>(sl), t = static_cast<U>(st);
  return Plan{2 * (s + 2) + (s + 1) * (t + 1), 2 * s + 2 * s * t, false,
              [=] { return primitives::cylinder(r, h, sl, st); }};
}

Plan plan_torus(const Args& a) {
  const float r = positive_size("radius", a[0]);
  const float tube = positive_size("tube-radius", a[1]);
  if (!(tube < r))
    throw ArgumentError("tube-radius must be less than radius, got " + quoted(a[1]) + " and " + quoted(a[0]));
  const int sl = count("slices", a[2], 3), st = count("stacks", a[3], 3);
  const U s = static_cast<U>(sl), t = static_cast<U>(st);
  return Plan{(s + 1) * (t + 1), 2 * s * t, false, [=] { return primitives::torus(r, tube, sl, st); }};
}

Plan plan_ring(const Args& a) {
  const float in = size_at_least_zero("inner-radius", a[0]);
  const float out = positive_size("outer-radius", a[1]);
  if (!(in < out))
    throw ArgumentError("inner-radius must be less than outer-radius, got " + quoted(a[0]) + " and " +
                        quoted(a[1]));
  const int sl = count("slices", a[2], 3);
  const U s = static_cast<U>(sl);
  const U triangles = in == 0.0f ? 2 * s : 4 * s;  // inner 0: a disc, see ring()
  return Plan{4 * (s + 1), triangles, false, [=] { return primitives::ring(in, out, sl); }};
}

Plan plan_patch(const Args& a) {
  const int level = count("tessellation", a[1], 1);
  // The file is read now, so that its errors come before any output exists.
  auto set = std::make_shared<PatchSet>(read_patch_file(a[0]));
  const U n = static_cast<U>(level), p = set->patches.size();
  return Plan{p * (n + 1) * (n + 1), p * 2 * n * n, true, [=] { return tessellate(*set, level); }};
}

std::vector<Command> make_commands() {
  return {
      {{"plane"}, {"length", "divisions"}, "square in the XZ plane, centred, facing +Y", plan_plane},
      {{"box"}, {"length", "divisions"}, "cube centred at the origin, a grid on each face", plan_box},
      {{"sphere"}, {"radius", "slices", "stacks"}, "sphere centred at the origin", plan_sphere},
      {{"cone"}, {"radius", "height", "slices", "stacks"}, "cone, base on y=0, apex at y=height", plan_cone},
      {{"cylinder"}, {"radius", "height", "slices", "stacks"}, "cylinder centred at the origin along Y, with caps",
       plan_cylinder},
      {{"torus"}, {"radius", "tube-radius", "slices", "stacks"}, "torus around the Y axis", plan_torus},
      {{"ring"}, {"inner-radius", "outer-radius", "slices"}, "flat annulus in the XZ plane, both faces (planet rings)",
       plan_ring},
      {{"patch", "bezier", "bezier-patch"}, {"patch-file", "tessellation"},
       "Bezier patches of a .patch file (written indexed)", plan_patch},
  };
}

}  // namespace

const std::vector<Command>& commands() {
  static const std::vector<Command> table = make_commands();
  return table;
}

const Command* find_command(const std::string& name) {
  for (const Command& c : commands())
    for (const std::string& n : c.names)
      if (n == name) return &c;
  return nullptr;
}

}  // namespace cg::generator
