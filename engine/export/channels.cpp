#include "export/channels.hpp"

#include <algorithm>
#include <cmath>

#include "anim/evaluate.hpp"
#include "cg/catmull_rom.hpp"

namespace cg::gltf_export {

namespace {

using Path = Channel::Path;
using Interpolation = Channel::Interpolation;

// Refinement limits for adaptively placed keys: a lap's keys never exceed kMaxKeysPerLap, and an
// interval is halved at most kMaxDepth times (a cusp in a path cannot make keys without end; the
// measured error then says what is left).
constexpr int kMaxDepth = 14;
constexpr std::size_t kMaxKeysPerLap = 20000;

double lap_fraction(double t, double period) {
  const double q = t / period;
  const double f = q - std::floor(q);
  return f < 1.0 ? f : 0.0;
}

// The engine's transform at time t.
glm::mat4 engine_matrix(const scene::Transform& transform, double t) {
  return anim::transform_matrix(transform, t);
}
glm::dvec3 engine_position(const scene::Transform& transform, double t) {
  return glm::dvec3(glm::vec3(engine_matrix(transform, t)[3]));
}
glm::dquat engine_rotation(const scene::Transform& transform, double t) {
  return glm::normalize(glm::quat_cast(glm::dmat3(glm::mat3(engine_matrix(transform, t)))));
}

// The angle between two rotations, in degrees, accurate for tiny angles too.
double angle_degrees(const glm::dquat& a, const glm::dquat& b) {
  const glm::dquat d = glm::conjugate(a) * b;
  const double v = glm::length(glm::dvec3(d.x, d.y, d.z));
  return glm::degrees(2.0 * std::atan2(v, std::abs(d.w)));
}

glm::dquat slerp(glm::dquat a, glm::dquat b, double s) {
  // glTF's LINEAR rotation: the shortest arc between the keys (the spec's appendix on slerp).
  if (glm::dot(a, b) < 0.0) b = -b;
  return glm::normalize(glm::slerp(a, b, s));
}

// The key times of [0, cycle] for one lap's fractions `fractions` (sorted, in [0, 1)), repeated lap
// after lap, the last key at `cycle`; each time is rounded to float, as the file stores it.
std::vector<float> key_times(const std::vector<double>& fractions, double period, double cycle) {
  std::vector<float> times;
  for (std::size_t lap = 0;; ++lap) {
    bool done = false;
    for (double f : fractions) {
      const double t = (static_cast<double>(lap) + f) * period;
      if (t >= cycle * (1.0 - 1e-12)) {
        done = true;
        break;
      }
      const float tf = static_cast<float>(t);
      if (times.empty() || tf > times.back()) times.push_back(tf);
    }
    if (done) break;
  }
  const float end = static_cast<float>(cycle);
  if (times.empty() || end > times.back()) times.push_back(end);
  return times;
}

// One lap's key fractions for a quantity q(f), refined until `error(a, b, s)` (the deviation at
// fraction a + s (b - a) of an interpolation between the keys at a and b) is within tolerance.
template <typename Error>
std::vector<double> adaptive_fractions(int initial, double tolerance, Error error) {
  std::vector<double> out;
  struct Span {
    double a, b;
    int depth;
  };
  std::vector<Span> stack;
  for (int i = initial - 1; i >= 0; --i)
    stack.push_back({static_cast<double>(i) / initial, static_cast<double>(i + 1) / initial, 0});
  while (!stack.empty()) {
    const Span s = stack.back();
    stack.pop_back();
    double worst = 0.0;
    for (double at : {0.25, 0.5, 0.75}) worst = std::max(worst, error(s.a, s.b, at));
    if (worst > tolerance && s.depth < kMaxDepth && out.size() + stack.size() < kMaxKeysPerLap) {
      const double mid = 0.5 * (s.a + s.b);
      stack.push_back({mid, s.b, s.depth + 1});
      stack.push_back({s.a, mid, s.depth + 1});
      continue;
    }
    out.push_back(s.a);
  }
  return out;  // in increasing order: spans are popped left to right
}

void push3(std::vector<float>& v, const glm::dvec3& x) {
  v.insert(v.end(), {static_cast<float>(x.x), static_cast<float>(x.y), static_cast<float>(x.z)});
}

void push_quat(std::vector<float>& v, glm::dquat q, const glm::dquat* previous) {
  if (previous && glm::dot(*previous, q) < 0.0) q = -q;
  v.insert(v.end(), {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z),
                     static_cast<float>(q.w)});
}

glm::dvec3 value3(const Channel& c, std::size_t key, int slot) {
  const std::size_t stride = c.interpolation == Interpolation::kCubicSpline ? 9 : 3;
  const float* p = &c.values[key * stride + (c.interpolation == Interpolation::kCubicSpline ? 3 * slot : 0)];
  return {p[0], p[1], p[2]};
}

glm::dquat value4(const Channel& c, std::size_t key) {
  const float* p = &c.values[key * 4];
  return glm::normalize(glm::dquat(p[3], p[0], p[1], p[2]));
}

// The player's value within key interval k (times[k] .. times[k + 1]) at fraction s.
glm::dvec3 translation_in(const Channel& c, std::size_t k, double s) {
  if (c.interpolation == Interpolation::kLinear) return glm::mix(value3(c, k, 1), value3(c, k + 1, 1), s);
  const double td = static_cast<double>(c.times[k + 1]) - static_cast<double>(c.times[k]);
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * value3(c, k, 1) + td * (s3 - 2 * s2 + s) * value3(c, k, 2) +
         (-2 * s3 + 3 * s2) * value3(c, k + 1, 1) + td * (s3 - s2) * value3(c, k + 1, 0);
}

glm::dquat rotation_in(const Channel& c, std::size_t k, double s) { return slerp(value4(c, k), value4(c, k + 1), s); }

// The interval holding t and the fraction of it, as a player finds them.
std::size_t locate(const Channel& c, double t, double& s) {
  const auto it = std::upper_bound(c.times.begin(), c.times.end(), static_cast<float>(t));
  if (it == c.times.begin()) return s = 0.0, 0;
  if (it == c.times.end()) return s = 1.0, c.times.size() - 2;
  const std::size_t k = static_cast<std::size_t>(it - c.times.begin()) - 1;
  const double t0 = c.times[k], t1 = c.times[k + 1];
  s = (t - t0) / (t1 - t0);
  return k;
}

// The largest deviation from the engine between the keys of `c`.
double measure(const Channel& c, const scene::Transform& transform, int points) {
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < c.times.size(); ++k) {
    const double t0 = c.times[k], t1 = c.times[k + 1];
    for (int j = 1; j <= points; ++j) {
      const double s = static_cast<double>(j) / (points + 1);
      const double t = t0 + s * (t1 - t0);
      const double e = c.path == Path::kTranslation
                           ? glm::length(translation_in(c, k, s) - engine_position(transform, t))
                           : angle_degrees(rotation_in(c, k, s), engine_rotation(transform, t));
      worst = std::max(worst, e);
    }
  }
  return worst;
}

Channel rotation_channel(const scene::Transform& transform, const std::vector<double>& fractions, double period,
                         double cycle) {
  Channel c;
  c.path = Path::kRotation;
  c.times = key_times(fractions, period, cycle);
  glm::dquat previous;
  for (std::size_t k = 0; k < c.times.size(); ++k) {
    const glm::dquat q = engine_rotation(transform, c.times[k]);
    push_quat(c.values, q, k ? &previous : nullptr);
    previous = value4(c, k);
  }
  return c;
}

Channel linear_translation(const scene::Transform& transform, const std::vector<double>& fractions, double period,
                           double cycle) {
  Channel c;
  c.times = key_times(fractions, period, cycle);
  for (float t : c.times) push3(c.values, engine_position(transform, t));
  return c;
}

Channel cubic_translation(const scene::Transform& transform, const scene::TimedTranslate& path, double cycle) {
  Channel c;
  c.interpolation = Interpolation::kCubicSpline;
  std::vector<double> fractions;
  for (std::size_t i = 0; i < path.points.size(); ++i)
    fractions.push_back(static_cast<double>(i) / static_cast<double>(path.points.size()));
  c.times = key_times(fractions, path.period, cycle);
  for (float t : c.times) {
    const glm::dvec3 velocity =
        glm::dvec3(catmull_rom_loop(path.points, lap_fraction(t, path.period)).derivative) / path.period;
    push3(c.values, velocity);
    push3(c.values, engine_position(transform, t));
    push3(c.values, velocity);
  }
  return c;
}

double extent(const std::vector<glm::vec3>& points) {
  Bounds b;
  for (const glm::vec3& p : points) b.add(p);
  return b.empty ? 0.0 : static_cast<double>(glm::length(b.max - b.min));
}

}  // namespace

glm::vec3 play_translation(const Channel& channel, double t) {
  if (channel.times.size() == 1) return glm::vec3(value3(channel, 0, 1));
  double s = 0.0;
  const std::size_t k = locate(channel, t, s);
  return glm::vec3(translation_in(channel, k, s));
}

glm::quat play_rotation(const Channel& channel, double t) {
  if (channel.times.size() == 1) return glm::quat(value4(channel, 0));
  double s = 0.0;
  const std::size_t k = locate(channel, t, s);
  return glm::quat(rotation_in(channel, k, s));
}

std::vector<Channel> sample_transform(const scene::Transform& transform, const SamplingOptions& options) {
  std::vector<Channel> out;
  const double cycle = options.cycle;
  if (const auto* spin = std::get_if<scene::TimedRotate>(&transform.op)) {
    out.push_back(rotation_channel(transform, {0.0, 0.25, 0.5, 0.75}, spin->period, cycle));
  } else if (const auto* path = std::get_if<scene::TimedTranslate>(&transform.op)) {
    const double period = path->period;
    const double size = std::max(extent(path->points), 1e-9);
    const double tolerance = options.position_tolerance * size;
    Channel move = cubic_translation(transform, *path, cycle);
    move.error = measure(move, transform, options.measure_points);
    if (move.error > tolerance) {
      // The engine's curve is not the cubic the keys assume: sample it instead.
      const int initial = 8 * static_cast<int>(std::max<std::size_t>(path->points.size(), 1));
      const auto fractions = adaptive_fractions(initial, tolerance / 2, [&](double a, double b, double s) {
        const glm::dvec3 pa = engine_position(transform, a * period), pb = engine_position(transform, b * period);
        return glm::length(glm::mix(pa, pb, s) - engine_position(transform, (a + s * (b - a)) * period));
      });
      move = linear_translation(transform, fractions, period, cycle);
      move.error = measure(move, transform, options.measure_points);
    }
    move.size = size;
    out.push_back(std::move(move));
    if (path->align) {
      const int initial = 8 * static_cast<int>(std::max<std::size_t>(path->points.size(), 1));
      const double tol = options.angle_tolerance_degrees / 2;
      const auto fractions = adaptive_fractions(initial, tol, [&](double a, double b, double s) {
        const glm::dquat qa = engine_rotation(transform, a * period), qb = engine_rotation(transform, b * period);
        return angle_degrees(slerp(qa, qb, s), engine_rotation(transform, (a + s * (b - a)) * period));
      });
      Channel turn = rotation_channel(transform, fractions, period, cycle);
      turn.error = measure(turn, transform, options.measure_points);
      out.push_back(std::move(turn));
    }
  }
  for (Channel& c : out)
    if (c.path == Path::kRotation && std::holds_alternative<scene::TimedRotate>(transform.op))
      c.error = measure(c, transform, options.measure_points);
  return out;
}

}  // namespace cg::gltf_export
