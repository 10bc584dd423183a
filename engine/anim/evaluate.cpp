#include "anim/evaluate.hpp"

#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <glm/gtc/matrix_transform.hpp>

#include "cg/catmull_rom.hpp"

namespace cg::anim {

namespace {

constexpr double kTwoPi = 6.283185307179586476925;

// Fraction of a lap at time t, in [0, 1), computed in double so long runs stay exact.
// t / period - floor(t / period), without fmod's cost: the quotient is exact to an ulp of
// t / period, so at t = 1e6 s the fraction is off by ~1e-16 laps at most.
double lap(double t, double period) {
  const double q = t / period;
  const double f = q - std::floor(q);
  return f < 1.0 ? f : 0.0;  // q just below an integer can round f up to 1
}

glm::vec3 safe_axis(glm::vec3 axis) {
  const float len = glm::length(axis);
  return len > 0.0f ? axis / len : glm::vec3(0.0f, 1.0f, 0.0f);
}

}  // namespace

glm::mat4 transform_matrix(const scene::Transform& transform, double t) { return TransformAt(transform)(t); }

TransformAt::TransformAt(const scene::Transform& transform) : transform_(transform) {
  if (const auto* path = std::get_if<scene::TimedTranslate>(&transform.op); path && path->align)
    frames_.emplace_back(path->points);
}

glm::mat4 TransformAt::operator()(double t) const {
  return std::visit(
      [t, this](const auto& op) -> glm::mat4 {
        using T = std::decay_t<decltype(op)>;
        const glm::mat4 identity(1.0f);
        if constexpr (std::is_same_v<T, scene::Translate>) {
          return glm::translate(identity, op.offset);
        } else if constexpr (std::is_same_v<T, scene::Rotate>) {
          return glm::rotate(identity, glm::radians(op.angle_degrees), safe_axis(op.axis));
        } else if constexpr (std::is_same_v<T, scene::Scale>) {
          return glm::scale(identity, op.factors);
        } else if constexpr (std::is_same_v<T, scene::TimedRotate>) {
          const auto angle = static_cast<float>(lap(t, op.period) * kTwoPi);
          return glm::rotate(identity, angle, safe_axis(op.axis));
        } else {
          const double f = lap(t, op.period);
          const CurveSample s = catmull_rom_loop(op.points, f);
          glm::mat4 m = glm::translate(identity, s.position);
          if (op.align) m = m * glm::mat4(frames_.front().at(f, s));
          return m;
        }
      },
      transform_.op);
}

Animator::Animator(const scene::Scene& scene) : scene_(scene) {
  std::size_t transforms = 0;
  for (const scene::Group& group : scene.groups) transforms += group.transforms.size();
  steps_.reserve(transforms);  // at most one step a transform
  first_step_.reserve(scene.groups.size() + 1);
  for (std::size_t g = 0; g < scene.groups.size(); ++g) {
    first_step_.push_back(static_cast<std::uint32_t>(steps_.size()));
    bool open_run = false;  // the last step is a static run still taking products
    for (const scene::Transform& tr : scene.groups[g].transforms) {
      const bool timed = std::holds_alternative<scene::TimedRotate>(tr.op) ||
                         std::holds_alternative<scene::TimedTranslate>(tr.op);
      if (timed) {
        const auto* spin = std::get_if<scene::TimedRotate>(&tr.op);
        const auto* path = std::get_if<scene::TimedTranslate>(&tr.op);
        int frames = -1;
        if (path && path->align) {
          frames = static_cast<int>(path_frames_.size());
          path_frames_.emplace_back(path->points);
        }
        steps_.push_back({glm::mat4(1.0f), &tr, spin ? safe_axis(spin->axis) : glm::vec3(0.0f, 1.0f, 0.0f), frames});
        open_run = false;
      } else {
        if (!open_run) steps_.push_back({glm::mat4(1.0f), nullptr});
        steps_.back().fixed = steps_.back().fixed * transform_matrix(tr, 0.0);
        open_run = true;
      }
    }
  }
  first_step_.push_back(static_cast<std::uint32_t>(steps_.size()));
  group_world_.resize(scene.groups.size());
  group_moves_.resize(scene.groups.size());
  for (std::size_t g = 0; g < scene.groups.size(); ++g) {
    const int parent = scene.groups[g].parent;
    bool moves = parent >= 0 && group_moves_[static_cast<std::size_t>(parent)];
    for (std::uint32_t k = first_step_[g]; k < first_step_[g + 1]; ++k) moves = moves || steps_[k].timed != nullptr;
    group_moves_[g] = moves;
  }
  for (const scene::Group& group : scene.groups) {
    model_count_ += group.models.size();
    for (const scene::Transform& tr : group.transforms)
      path_count_ += std::holds_alternative<scene::TimedTranslate>(tr.op) ? 1 : 0;
  }
}

namespace {

// Column arithmetic for the products below: four floats at a time where SSE2 is there (every
// x86-64), plain glm otherwise; the results are the same to rounding.
#if defined(__SSE2__)
inline __m128 load(const glm::vec4& v) { return _mm_loadu_ps(&v.x); }
inline void store(glm::vec4& v, __m128 x) { _mm_storeu_ps(&v.x, x); }
// a * x + b * y + c * z, for columns a, b, c.
inline __m128 combine(__m128 a, __m128 b, __m128 c, float x, float y, float z) {
  return _mm_add_ps(_mm_add_ps(_mm_mul_ps(a, _mm_set1_ps(x)), _mm_mul_ps(b, _mm_set1_ps(y))),
                    _mm_mul_ps(c, _mm_set1_ps(z)));
}
#endif

// m * [R 0; 0 1] without the full 4x4 product (the last column of m is untouched).
void multiply_rotation(glm::mat4& m, const glm::mat3& r) {
#if defined(__SSE2__)
  const __m128 c0 = load(m[0]), c1 = load(m[1]), c2 = load(m[2]);
  store(m[0], combine(c0, c1, c2, r[0][0], r[0][1], r[0][2]));
  store(m[1], combine(c0, c1, c2, r[1][0], r[1][1], r[1][2]));
  store(m[2], combine(c0, c1, c2, r[2][0], r[2][1], r[2][2]));
#else
  const glm::vec4 c0 = m[0], c1 = m[1], c2 = m[2];
  m[0] = c0 * r[0][0] + c1 * r[0][1] + c2 * r[0][2];
  m[1] = c0 * r[1][0] + c1 * r[1][1] + c2 * r[1][2];
  m[2] = c0 * r[2][0] + c1 * r[2][1] + c2 * r[2][2];
#endif
}

// m * translate(p).
void multiply_translation(glm::mat4& m, const glm::vec3& p) {
#if defined(__SSE2__)
  store(m[3], _mm_add_ps(combine(load(m[0]), load(m[1]), load(m[2]), p.x, p.y, p.z), load(m[3])));
#else
  m[3] += m[0] * p.x + m[1] * p.y + m[2] * p.z;
#endif
}

// m * a, both affine (last row 0 0 0 1, as every transform here is).
void multiply_affine(glm::mat4& m, const glm::mat4& a) {
#if defined(__SSE2__)
  const __m128 c0 = load(m[0]), c1 = load(m[1]), c2 = load(m[2]), c3 = load(m[3]);
  store(m[0], combine(c0, c1, c2, a[0][0], a[0][1], a[0][2]));
  store(m[1], combine(c0, c1, c2, a[1][0], a[1][1], a[1][2]));
  store(m[2], combine(c0, c1, c2, a[2][0], a[2][1], a[2][2]));
  store(m[3], _mm_add_ps(combine(c0, c1, c2, a[3][0], a[3][1], a[3][2]), c3));
#else
  m = m * a;
#endif
}

// The rotation by `radians` about `unit_axis` (right-handed, as glRotate), by Rodrigues' formula.
glm::mat3 axis_rotation(float radians, const glm::vec3& a) {
  const float c = std::cos(radians), s = std::sin(radians), k = 1.0f - c;
  return glm::mat3(glm::vec3(c + k * a.x * a.x, k * a.x * a.y + s * a.z, k * a.x * a.z - s * a.y),
                   glm::vec3(k * a.x * a.y - s * a.z, c + k * a.y * a.y, k * a.y * a.z + s * a.x),
                   glm::vec3(k * a.x * a.z + s * a.y, k * a.y * a.z - s * a.x, c + k * a.z * a.z));
}

}  // namespace

void Animator::evaluate(double t, Frame& out) {
  out.items.clear();
  out.paths.clear();
  // The exact sizes at once (grown by doubling, the first frame would leave a trail of freed
  // blocks behind).
  out.items.reserve(model_count_);
  out.paths.reserve(path_count_);
  // Pre-order storage means every parent's matrix is ready before its children need it.
  for (std::size_t g = 0; g < scene_.groups.size(); ++g) {
    const scene::Group& group = scene_.groups[g];
    glm::mat4 m = group.parent >= 0 ? group_world_[static_cast<std::size_t>(group.parent)] : glm::mat4(1.0f);
    for (std::uint32_t k = first_step_[g]; k < first_step_[g + 1]; ++k) {
      const Step& step = steps_[k];
      if (!step.timed) {
        multiply_affine(m, step.fixed);
        continue;
      }
      // The same matrices as transform_matrix(), multiplied in without full 4x4 products.
      if (const auto* path = std::get_if<scene::TimedTranslate>(&step.timed->op)) {
        out.paths.push_back({m, path});
        const double f = lap(t, path->period);
        const CurveSample s = catmull_rom_loop(path->points, f);
        multiply_translation(m, s.position);
        if (step.frames >= 0) multiply_rotation(m, path_frames_[static_cast<std::size_t>(step.frames)].at(f, s));
      } else {
        const auto& spin = std::get<scene::TimedRotate>(step.timed->op);
        multiply_rotation(m, axis_rotation(static_cast<float>(lap(t, spin.period) * kTwoPi), step.axis));
      }
    }
    group_world_[g] = m;
    const bool moves = group_moves_[g];
    for (const scene::Model& model : group.models)
      out.items.push_back({m, model.mesh, model.texture, &model.material, &model, g, moves});
  }
}

void evaluate(const scene::Scene& scene, double t, Frame& out) { Animator(scene).evaluate(t, out); }

Frame evaluate(const scene::Scene& scene, double t) {
  Frame frame;
  evaluate(scene, t, frame);
  return frame;
}

std::vector<glm::vec3> path_polyline(const scene::TimedTranslate& path, int samples) {
  std::vector<glm::vec3> out;
  out.reserve(static_cast<std::size_t>(samples));
  for (int i = 0; i < samples; ++i)
    out.push_back(catmull_rom_loop(path.points, static_cast<double>(i) / samples).position);
  return out;
}

Bounds world_bounds(const scene::Scene& scene, double t) {
  Bounds b;
  const Frame frame = evaluate(scene, t);
  for (const DrawItem& item : frame.items) {
    const Bounds moved = transformed(scene.meshes[item.mesh].bounds, item.world);
    if (!moved.empty) b.add(moved.min), b.add(moved.max);
  }
  return b;
}

}  // namespace cg::anim
