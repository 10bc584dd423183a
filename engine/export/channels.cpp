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

// The engine's transform at time t (anim::TransformAt: an aligned path's frames integrated once).
class Engine {
 public:
  explicit Engine(const scene::Transform& transform) : at_(transform) {}
  glm::dvec3 position(double t) const { return glm::dvec3(glm::vec3(at_(t)[3])); }
  glm::dquat rotation(double t) const { return glm::normalize(glm::quat_cast(glm::dmat3(glm::mat3(at_(t))))); }

 private:
  anim::TransformAt at_;
};

// How far apart two unit rotations are, as the tangent of half the angle between them: a measure
// that grows with the angle (2 atan of it is the angle), cheap enough for every measured point.
double half_angle_tangent(const glm::dquat& a, const glm::dquat& b) {
  const glm::dquat d = glm::conjugate(a) * b;
  return glm::length(glm::dvec3(d.x, d.y, d.z)) / std::abs(d.w);
}

double degrees_of_half_angle_tangent(double tangent) { return glm::degrees(2.0 * std::atan(tangent)); }

// The angle between two rotations, in degrees, accurate for tiny angles too (a half turn: the
// tangent is infinite, the angle 180).
double angle_degrees(const glm::dquat& a, const glm::dquat& b) {
  return degrees_of_half_angle_tangent(half_angle_tangent(a, b));
}

glm::dquat slerp(glm::dquat a, glm::dquat b, double s) {
  // glTF's LINEAR rotation: the shortest arc between the keys (the spec's appendix on slerp).
  if (glm::dot(a, b) < 0.0) b = -b;
  return glm::normalize(glm::slerp(a, b, s));
}

// What Blender's importer (and assimp's users that blend components) play between two LINEAR
// rotation keys instead: each component interpolated on its own, then normalised.
glm::dquat nlerp(glm::dquat a, glm::dquat b, double s) {
  if (glm::dot(a, b) < 0.0) b = -b;
  return glm::normalize(a * (1.0 - s) + b * s);
}

// The larger of the two players' deviations from `want` between keys a and b, at fraction s.
double rotation_gap(const glm::dquat& a, const glm::dquat& b, double s, const glm::dquat& want) {
  return std::max(angle_degrees(slerp(a, b, s), want), angle_degrees(nlerp(a, b, s), want));
}

// Keys a lap of a timed rotate: quarter laps, or as many more (a multiple of 4) as keep a
// normalised lerp between neighbours within `tolerance` degrees of the turn (a slerp is exact at
// any spacing; 16 keys a lap keep the lerp within 0.014 degrees, 20 within 0.0072).
int spin_keys_per_lap(double tolerance) {
  for (int n = 4;; n += 4) {
    const double step = 2.0 * 3.14159265358979323846 / n;
    const glm::dquat a(1.0, 0.0, 0.0, 0.0), b = glm::angleAxis(step, glm::dvec3(0.0, 1.0, 0.0));
    double worst = 0.0;
    for (int j = 1; j < 16; ++j) {
      const double s = j / 16.0;
      worst = std::max(worst, angle_degrees(nlerp(a, b, s), glm::angleAxis(s * step, glm::dvec3(0.0, 1.0, 0.0))));
    }
    if (worst <= tolerance || n >= 360) return n;
  }
}

// The key times of [0, cycle] for one lap's fractions `fractions` (sorted, in [0, 1)), repeated lap
// after lap, the last key at `cycle`; each time is rounded to float, as the file stores it.
// `exact`, when given, gets each key's time before that rounding.
std::vector<float> key_times(const std::vector<double>& fractions, double period, double cycle,
                             std::vector<double>* exact = nullptr) {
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
      if (times.empty() || tf > times.back()) {
        times.push_back(tf);
        if (exact) exact->push_back(t);
      }
    }
    if (done) break;
  }
  const float end = static_cast<float>(cycle);
  if (times.empty() || end > times.back()) {
    times.push_back(end);
    if (exact) exact->push_back(cycle);
  }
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

// The largest distance between a translation channel and the engine at `points` points between
// consecutive keys.
double measure_translation(const Channel& c, const Engine& engine, int points) {
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < c.times.size(); ++k) {
    const double t0 = c.times[k], t1 = c.times[k + 1];
    for (int j = 1; j <= points; ++j) {
      const double s = static_cast<double>(j) / (points + 1);
      worst = std::max(worst, glm::length(translation_in(c, k, s) - engine.position(t0 + s * (t1 - t0))));
    }
  }
  return worst;
}

// The largest angle, in degrees, between the engine and either player of a rotation channel
// (slerp, and the normalised lerp of components) at `points` points between consecutive keys.
// The same figure as rotation_gap at each point, with the slerp's angle between the keys taken
// once an interval.
double measure_rotation(const Channel& c, const Engine& engine, int points) {
  double worst = 0.0;  // as a half-angle tangent
  for (std::size_t k = 0; k + 1 < c.times.size(); ++k) {
    const double t0 = c.times[k], t1 = c.times[k + 1];
    const glm::dquat a = value4(c, k);
    glm::dquat b = value4(c, k + 1);
    if (glm::dot(a, b) < 0.0) b = -b;
    const double cosine = std::min(glm::dot(a, b), 1.0);
    const double theta = std::acos(cosine), sine = std::sin(theta);
    for (int j = 1; j <= points; ++j) {
      const double s = static_cast<double>(j) / (points + 1);
      const glm::dquat want = engine.rotation(t0 + s * (t1 - t0));
      const glm::dquat lerped = glm::normalize(a * (1.0 - s) + b * s);
      // Where the keys are this close, slerp and the normalised lerp agree to rounding.
      const glm::dquat slerped =
          sine > 1e-6 ? glm::normalize(a * (std::sin((1.0 - s) * theta) / sine) + b * (std::sin(s * theta) / sine))
                      : lerped;
      worst = std::max({worst, half_angle_tangent(slerped, want), half_angle_tangent(lerped, want)});
    }
  }
  return degrees_of_half_angle_tangent(worst);
}

// The largest deviation from the engine between the keys of `c`.
double measure(const Channel& c, const Engine& engine, int points) {
  return c.path == Path::kTranslation ? measure_translation(c, engine, points) : measure_rotation(c, engine, points);
}

// Rotation keys at `fractions` of each lap. Each key holds the engine's rotation at its time as
// stored, a float; a timed rotate's instead at its exact time where the float is within
// `spin_slack` degrees of that turn: every lap's keys, and those of the spins of one axis, are
// then the same values, which the file stores once (the loops layout: 0.0175 s spin keys at a
// float's step of 1e-8 s are 2e-4 degrees apart).
Channel rotation_channel(const Engine& engine, const std::vector<double>& fractions, double period,
                         double cycle, double spin_slack = -1.0) {
  Channel c;
  c.path = Path::kRotation;
  std::vector<double> exact;
  c.times = key_times(fractions, period, cycle, &exact);
  glm::dquat previous;
  for (std::size_t k = 0; k < c.times.size(); ++k) {
    const double off_degrees = 360.0 * std::abs(static_cast<double>(c.times[k]) - exact[k]) / period;
    const glm::dquat q = engine.rotation(off_degrees <= spin_slack ? exact[k] : c.times[k]);
    push_quat(c.values, q, k ? &previous : nullptr);
    previous = value4(c, k);
  }
  return c;
}

Channel linear_translation(const Engine& engine, const std::vector<double>& fractions, double period,
                           double cycle) {
  Channel c;
  c.times = key_times(fractions, period, cycle);
  for (float t : c.times) push3(c.values, engine.position(t));
  return c;
}

Channel cubic_translation(const Engine& engine, const scene::TimedTranslate& path, double cycle) {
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
    push3(c.values, engine.position(t));
    push3(c.values, velocity);
  }
  return c;
}

double extent(const std::vector<glm::vec3>& points) {
  Bounds b;
  for (const glm::vec3& p : points) b.add(p);
  return b.empty ? 0.0 : static_cast<double>(glm::length(b.max - b.min));
}

double path_size(const scene::TimedTranslate& path) { return std::max(extent(path.points), 1e-9); }

int initial_keys(const scene::TimedTranslate& path) {
  return 8 * static_cast<int>(std::max<std::size_t>(path.points.size(), 1));
}

// One lap's fractions where straight lines between the engine's positions stay within half the
// position tolerance of its curve (the other half is left for float rounding and the points
// between the refinement's test points).
std::vector<double> position_fractions(const Engine& engine, const scene::TimedTranslate& path,
                                       const SamplingOptions& options) {
  const double period = path.period;
  const double tolerance = options.position_tolerance * path_size(path) / 2;
  return adaptive_fractions(initial_keys(path), tolerance, [&](double a, double b, double s) {
    const glm::dvec3 pa = engine.position(a * period), pb = engine.position(b * period);
    return glm::length(glm::mix(pa, pb, s) - engine.position((a + s * (b - a)) * period));
  });
}

// One lap's fractions where a slerp between the engine's frames stays within half the angle
// tolerance of them.
std::vector<double> rotation_fractions(const Engine& engine, const scene::TimedTranslate& path,
                                       const SamplingOptions& options) {
  const double period = path.period;
  return adaptive_fractions(initial_keys(path), options.angle_tolerance_degrees / 2, [&](double a, double b, double s) {
    const glm::dquat qa = engine.rotation(a * period), qb = engine.rotation(b * period);
    return rotation_gap(qa, qb, s, engine.rotation((a + s * (b - a)) * period));
  });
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

std::vector<double> lap_fractions(const scene::Transform& transform, const SamplingOptions& options) {
  if (std::holds_alternative<scene::TimedRotate>(transform.op)) {
    // Half the tolerance, as the adaptive keys: a child at distance r from the axis is then
    // within the angle (in radians) times r, under 10^-4 of its circle's size.
    const int n = spin_keys_per_lap(options.angle_tolerance_degrees / 2);
    std::vector<double> out;
    for (int k = 0; k < n; ++k) out.push_back(static_cast<double>(k) / n);
    return out;
  }
  const auto* path = std::get_if<scene::TimedTranslate>(&transform.op);
  if (!path) return {};
  const Engine engine(transform);
  std::vector<double> out;
  if (!options.cubic_translations) out = position_fractions(engine, *path, options);
  if (path->align) out = merge_fractions(out, rotation_fractions(engine, *path, options));
  return out;
}

std::vector<double> merge_fractions(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> all(a);
  all.insert(all.end(), b.begin(), b.end());
  std::sort(all.begin(), all.end());
  std::vector<double> out;
  for (double f : all)
    if (out.empty() || f - out.back() > 1e-12) out.push_back(f);
  return out;
}

std::vector<Channel> sample_transform(const scene::Transform& transform, const SamplingOptions& options) {
  return sample_transform(transform, options, lap_fractions(transform, options));
}

std::vector<Channel> sample_transform(const scene::Transform& transform, const SamplingOptions& options,
                                      const std::vector<double>& fractions) {
  std::vector<Channel> out;
  const double cycle = options.cycle;
  const Engine engine(transform);
  if (const auto* spin = std::get_if<scene::TimedRotate>(&transform.op)) {
    out.push_back(rotation_channel(engine, fractions, spin->period, cycle, options.angle_tolerance_degrees / 10));
    out.back().error = measure(out.back(), engine, options.measure_points);
  } else if (const auto* path = std::get_if<scene::TimedTranslate>(&transform.op)) {
    const double period = path->period;
    const double size = path_size(*path);
    Channel move;
    if (options.cubic_translations) {
      move = cubic_translation(engine, *path, cycle);
      move.error = measure(move, engine, options.measure_points);
    }
    if (!options.cubic_translations || move.error > options.position_tolerance * size) {
      // LINEAR keys (by default, or where the engine's curve is not the cubic the keys assume).
      const std::vector<double> at =
          options.cubic_translations ? merge_fractions(fractions, position_fractions(engine, *path, options)) : fractions;
      move = linear_translation(engine, at, period, cycle);
      move.error = measure(move, engine, options.measure_points);
    }
    move.size = size;
    out.push_back(std::move(move));
    if (path->align) {
      Channel turn = rotation_channel(engine, fractions, period, cycle);
      turn.error = measure(turn, engine, options.measure_points);
      out.push_back(std::move(turn));
    }
  }
  return out;
}

}  // namespace cg::gltf_export
