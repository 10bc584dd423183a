#include "cg/patch.hpp"

#include <cmath>
#include <limits>

#include "cg/bulk_memory.hpp"
#include "cg/error.hpp"
#include "cg/text.hpp"

namespace cg {

namespace {

struct Lines {
  std::string_view text;
  const std::string& name;
  std::size_t pos = 0;
  int line = 0;

  // A line ends at "\n", "\r\n" or a lone "\r" (old Mac OS files), as in the model readers.
  bool next(std::string_view& out) {
    while (pos < text.size()) {
      auto end = text.find_first_of("\r\n", pos);
      if (end == std::string_view::npos) end = text.size();
      out = trim(text.substr(pos, end - pos));
      pos = end + (text.substr(end, 2) == "\r\n" ? 2 : 1);
      ++line;
      if (!out.empty()) return true;
    }
    return false;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw UserError(SourcePos{name, line}, what);
  }
  std::string_view need(const char* what) {
    std::string_view l;
    if (!next(l)) {
      ++line;
      fail(std::string("file ends early: expected ") + what);
    }
    return l;
  }
};

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t a = 0;
  while (true) {
    auto b = line.find(',', a);
    out.push_back(trim(line.substr(a, b == std::string_view::npos ? std::string_view::npos : b - a)));
    if (b == std::string_view::npos) break;
    a = b + 1;
  }
  return out;
}

long long count_line(Lines& in, const char* what) {
  std::string_view l = in.need(what);
  auto n = parse_int(l);
  if (!n) in.fail(std::string("expected ") + what + ", got " + quoted(l));
  if (*n < 1) in.fail(std::string(what) + " must be at least 1, got " + std::to_string(*n));
  return *n;
}

}  // namespace

PatchSet parse_patch(std::string_view text, const std::string& name) {
  if (trim(text).empty()) throw UserError(SourcePos{name, 0}, "patch file is empty");
  Lines in{text, name};
  PatchSet set;
  const long long patch_count = count_line(in, "the number of patches");
  if (static_cast<unsigned long long>(patch_count) > text.size() / 32)
    in.fail("patch count " + std::to_string(patch_count) + " is more than the file can hold");
  set.patches.resize(static_cast<std::size_t>(patch_count));
  std::vector<int> index_lines(set.patches.size());
  for (std::size_t p = 0; p < set.patches.size(); ++p) {
    std::string_view l = in.need("a line of 16 control-point indices");
    auto fields = split_commas(l);
    if (fields.size() != 16)
      in.fail("patch " + std::to_string(p) + " needs 16 comma-separated indices, has " +
              std::to_string(fields.size()));
    for (int k = 0; k < 16; ++k) {
      auto v = parse_int(fields[k]);
      if (!v || *v < 0 || *v > std::numeric_limits<std::uint32_t>::max())
        in.fail("expected a control-point index, got " + quoted(fields[k]));
      set.patches[p][k] = static_cast<std::uint32_t>(*v);
    }
    index_lines[p] = in.line;
  }
  const long long point_count = count_line(in, "the number of control points");
  if (static_cast<unsigned long long>(point_count) > text.size() / 5)
    in.fail("control-point count " + std::to_string(point_count) + " is more than the file can hold");
  set.points.resize(static_cast<std::size_t>(point_count));
  for (auto& point : set.points) {
    std::string_view l = in.need("a control point \"x, y, z\"");
    auto fields = split_commas(l);
    if (fields.size() != 3) in.fail("a control point needs 3 comma-separated numbers, got " + quoted(l));
    for (int k = 0; k < 3; ++k) {
      auto v = parse_float(fields[k]);
      if (!v) in.fail("expected a finite number, got " + quoted(fields[k]));
      point[k] = *v;
    }
  }
  std::string_view extra;
  if (in.next(extra)) in.fail("unexpected data after the last control point: " + quoted(extra));
  for (std::size_t p = 0; p < set.patches.size(); ++p)
    for (std::uint32_t idx : set.patches[p])
      if (idx >= set.points.size())
        throw UserError(SourcePos{name, index_lines[p]},
                        "control-point index " + std::to_string(idx) + " out of range (the file has " +
                            std::to_string(set.points.size()) + " points)");
  return set;
}

PatchSet read_patch_file(const std::string& path) {
  return parse_patch(read_file(path, kMaxPatchFileBytes, "patch file"), path);
}

namespace {

// Cubic Bernstein basis and its derivative at t: B = T·M with T = [t³ t² t 1] and M the Bezier
// matrix; written out here.
struct Basis {
  float b[4];
  float d[4];
};

Basis basis(float t) {
  const float s = 1.0f - t;
  return {{s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t},
          {-3 * s * s, 3 * s * s - 6 * t * s, 6 * t * s - 3 * t * t, 3 * t * t}};
}

PatchSample sample(const PatchSet& set, std::size_t patch, const Basis& bu, const Basis& bv) {
  PatchSample s{glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)};
  const auto& idx = set.patches[patch];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const glm::vec3& p = set.points[idx[4 * i + j]];
      s.position += (bu.b[i] * bv.b[j]) * p;
      s.du += (bu.d[i] * bv.b[j]) * p;
      s.dv += (bu.b[i] * bv.d[j]) * p;
    }
  return s;
}

// Normal orientation: cross(dv, du) points out of the teapot for the course's patch data (the
// index order of Newell's patches); the tests check it on the teapot.
glm::vec3 raw_normal(const PatchSample& s) { return glm::cross(s.dv, s.du); }

// A derivative shorter than this fraction of the patch's extent counts as zero.
constexpr float kVanish = 1e-5f;

// The diagonal of the patch's control points' bounding box: its size, for "negligible" tests.
float control_extent(const PatchSet& set, std::size_t patch) {
  glm::vec3 lo(set.points[set.patches[patch][0]]), hi = lo;
  for (std::uint32_t i : set.patches[patch]) {
    lo = glm::min(lo, set.points[i]);
    hi = glm::max(hi, set.points[i]);
  }
  return glm::length(hi - lo);
}

}  // namespace

PatchSample evaluate_patch(const PatchSet& set, std::size_t patch, float u, float v) {
  return sample(set, patch, basis(u), basis(v));
}

Mesh tessellate(const PatchSet& set, int level) {
  Mesh mesh;
  const int n = level;
  const std::size_t side = static_cast<std::size_t>(n) + 1;
  reserve_bulk(mesh.vertices, set.patches.size() * side * side);
  reserve_bulk(mesh.indices, set.patches.size() * static_cast<std::size_t>(n) * n * 6);
  std::vector<Basis> bases(side);
  for (int i = 0; i <= n; ++i) bases[i] = basis(static_cast<float>(i) / static_cast<float>(n));

  for (std::size_t p = 0; p < set.patches.size(); ++p) {
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    const float extent = control_extent(set, p);
    for (int i = 0; i <= n; ++i) {
      const float u = static_cast<float>(i) / static_cast<float>(n);
      for (int j = 0; j <= n; ++j) {
        const float v = static_cast<float>(j) / static_cast<float>(n);
        const PatchSample s = sample(set, p, bases[i], bases[j]);
        glm::vec3 normal = raw_normal(s);
        // A collapsed edge (all its control points at one point, as at the teapot's knob and
        // bottom) makes the derivative along it vanish; in float it is rounding noise, not zero,
        // so "vanishes" is judged against the patch's size, not against the other derivative.
        const bool du_vanishes = glm::length(s.du) <= kVanish * extent;
        const bool dv_vanishes = glm::length(s.dv) <= kVanish * extent;
        const bool parallel = glm::length(normal) <= 1e-6f * glm::length(s.du) * glm::length(s.dv);
        if (du_vanishes || dv_vanishes || parallel) {
          // The normal there is the limit from inside the patch: step a hair across the
          // collapsed edge (both ways when the derivatives are merely parallel).
          constexpr float kStep = 1e-3f;
          const float uu = dv_vanishes || parallel ? (u < 0.5f ? u + kStep : u - kStep) : u;
          const float vv = du_vanishes || parallel ? (v < 0.5f ? v + kStep : v - kStep) : v;
          normal = raw_normal(evaluate_patch(set, p, uu, vv));
        }
        const float len = glm::length(normal);
        normal = len > 0.0f && std::isfinite(len) ? normal / len : glm::vec3(0.0f, 0.0f, 1.0f);
        mesh.vertices.push_back(Vertex{s.position, normal, glm::vec2(u, v)});
      }
    }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const std::uint32_t a = base + static_cast<std::uint32_t>(i * side + j);
        const std::uint32_t b = a + static_cast<std::uint32_t>(side);  // (i+1, j)
        // Counter-clockwise about cross(dv, du): (i,j) -> (i,j+1) -> (i+1,j).
        mesh.indices.insert(mesh.indices.end(), {a, a + 1, b, b, a + 1, b + 1});
      }
  }
  return mesh;
}

}  // namespace cg
