#include "export/scene_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include "anim/evaluate.hpp"
#include "cg/error.hpp"
#include "cg/version.hpp"
#include "export/assets_export.hpp"
#include "export/channels.hpp"
#include "export/cycle.hpp"
#include "export/node_tree.hpp"

namespace cg::gltf_export {

namespace {

using gltf::Json;

constexpr double kPi = 3.14159265358979323846;
// Keys an export may write in all (about 20 bytes each); past this the user is asked for a
// shorter cycle rather than given a file of hundreds of megabytes.
constexpr double kMaxKeys = 8e6;

Json quat_json(const glm::quat& q) { return gltf::vec(glm::vec4(q.x, q.y, q.z, q.w)); }

// The camera as the engine sets it up (render/view_setup.cpp): gluLookAt and gluPerspective.
int add_camera(gltf::Document& doc, const scene::Scene& scene) {
  const scene::Camera& c = scene.camera;
  const float aspect = static_cast<float>(std::max(scene.window.width, 1)) /
                       static_cast<float>(std::max(scene.window.height, 1));
  const int camera = doc.push("cameras", {{"name", "scene camera"},
                                          {"type", "perspective"},
                                          {"perspective",
                                           {{"aspectRatio", gltf::number(aspect)},
                                            {"yfov", gltf::number(glm::radians(c.fov_degrees))},
                                            {"znear", gltf::number(c.near_plane)},
                                            {"zfar", gltf::number(c.far_plane)}}}});
  // A glTF camera looks down its local -Z with +Y up: the inverse of the view matrix places it.
  const glm::mat4 world = glm::inverse(glm::lookAt(c.position, c.look_at, c.up));
  return doc.push("nodes", {{"name", "scene camera"},
                            {"camera", camera},
                            {"translation", gltf::vec(c.position)},
                            {"rotation", quat_json(glm::normalize(glm::quat_cast(glm::mat3(world))))}});
}

// The median distance from `from` to the centres of what is drawn at t = 0 (1 when nothing is).
float median_distance(const scene::Scene& scene, const glm::vec3& from) {
  std::vector<float> d;
  for (const anim::DrawItem& item : anim::evaluate(scene, 0.0).items) {
    const Bounds& b = scene.meshes[item.mesh].bounds;
    if (!b.empty) d.push_back(glm::length(glm::vec3(item.world * glm::vec4(b.centre(), 1.0f)) - from));
  }
  if (d.empty()) return 1.0f;
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  const float m = d[d.size() / 2];
  return m > 1e-6f ? m : 1.0f;
}

// KHR_lights_punctual lights, one node each (docs/formats.md, "Lights"). GL's lights do not fade
// with distance, glTF's fall off with its square: a point or spot light gets the intensity that
// matches the engine at the median distance of the models from it. With glTF's Lambert BRDF
// (colour / pi), pi lux reflect a surface's colour times n.l, as GL's unit light does.
std::vector<int> add_lights(gltf::Document& doc, const scene::Scene& scene) {
  std::vector<int> nodes;
  if (scene.lights.empty()) return nodes;
  Json lights = Json::array();
  const glm::vec3 minus_z(0.0f, 0.0f, -1.0f);
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const scene::Light& l = scene.lights[i];
    Json light = {{"color", gltf::vec(glm::clamp(l.diffuse, glm::vec3(0.0f), glm::vec3(1.0f)))}};
    Json node = Json::object();
    const std::string what = l.type == scene::LightType::kPoint         ? "point"
                             : l.type == scene::LightType::kDirectional ? "directional"
                                                                        : "spot";
    node["name"] = what + " light " + std::to_string(i);
    light["name"] = node["name"];
    light["type"] = what;
    float intensity = static_cast<float>(kPi);
    glm::vec3 shines = -l.direction;  // directional: the file says where the light is
    if (l.type != scene::LightType::kDirectional) {
      node["translation"] = gltf::vec(l.position);
      const float d = median_distance(scene, l.position);
      intensity *= d * d;
      shines = l.direction;
    }
    light["intensity"] = gltf::number(intensity);
    if (l.type == scene::LightType::kSpot) {
      const float outer = glm::radians(std::clamp(l.cutoff_degrees, 0.01f, 90.0f));
      light["spot"] = {{"innerConeAngle", gltf::number(0.98f * outer)}, {"outerConeAngle", gltf::number(outer)}};
    }
    if (l.type != scene::LightType::kPoint && glm::length(shines) > 0.0f) {
      const glm::quat r = glm::rotation(minus_z, glm::normalize(shines));
      if (r != glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) node["rotation"] = quat_json(glm::normalize(r));
    }
    light["extras"] = {{"cg_fixed_function", {{"specular", gltf::vec(l.specular)}, {"attenuation", "none"}}}};
    lights.push_back(std::move(light));
    node["extensions"] = {{"KHR_lights_punctual", {{"light", i}}}};
    nodes.push_back(doc.push("nodes", std::move(node)));
  }
  doc.json["extensions"]["KHR_lights_punctual"] = {{"lights", std::move(lights)}};
  doc.use_extension("KHR_lights_punctual");
  return nodes;
}

double period_of(const scene::Transform& t) {
  if (const auto* spin = std::get_if<scene::TimedRotate>(&t.op)) return spin->period;
  return std::get<scene::TimedTranslate>(t.op).period;
}

Cycle choose_cycle(const std::vector<AnimatedNode>& animated, const ExportOptions& options) {
  std::vector<double> periods;
  for (const AnimatedNode& a : animated) periods.push_back(period_of(*a.transform));
  if (options.cycle <= 0.0) return common_cycle(periods, options.max_common_cycle);
  Cycle c;
  c.seconds = options.cycle;
  std::size_t misfits = 0;
  for (double p : periods) {
    const double laps = options.cycle / p;
    if (std::abs(laps - std::round(laps)) > 1e-9 * std::max(laps, 1.0) || laps < 0.5) ++misfits;
  }
  c.common = misfits == 0;
  if (!c.common)
    c.note = "with the cycle set to " + std::to_string(options.cycle) + " s, " + std::to_string(misfits) + " of " +
             std::to_string(periods.size()) + " motions jump back to their start at each repeat";
  return c;
}

// The motions of one period, in document order; the periods in the order their first motion
// comes.
struct PeriodMotions {
  double period = 0.0;
  std::vector<const AnimatedNode*> motions;
  std::vector<double> fractions;  // one lap's key fractions, the union of every motion's
  int loop_laps = 1;              // the loops layout: laps in its loop
};

std::vector<PeriodMotions> by_period(const std::vector<AnimatedNode>& animated) {
  std::vector<PeriodMotions> out;
  std::map<double, std::size_t> index;
  for (const AnimatedNode& a : animated) {
    const double p = period_of(*a.transform);
    auto [it, fresh] = index.emplace(p, out.size());
    if (fresh) out.push_back({p, {}, {}, 1});
    out[it->second].motions.push_back(&a);
  }
  return out;
}

// The keys one lap of a motion writes, keyed at `fractions` (cubic translations at their points).
double keys_per_lap(const scene::Transform& t, const std::vector<double>& fractions) {
  const auto* path = std::get_if<scene::TimedTranslate>(&t.op);
  const double linear = static_cast<double>(fractions.size());
  if (!path) return linear;
  return std::max(linear, static_cast<double>(path->points.size())) + (path->align ? linear : 0.0);
}

// One glTF animation being written: its channels and samplers.
struct AnimationJson {
  Json channels = Json::array(), samplers = Json::array();
};

// Writes the channels of every animation. All key times go into one bufferView and all key
// values into another, each accessor at its own offset (write_views, once at the end): a file of
// hundreds of loops would otherwise spend more bytes on bufferView entries than on some keys.
class AnimationWriter {
 public:
  AnimationWriter(gltf::Document& doc, ExportSummary& summary) : doc_(doc), summary_(summary) {}

  void add(AnimationJson& anim, int node, const Channel& c) {
    auto input = inputs_.find(c.times);  // channels with the same key times share them
    if (input == inputs_.end()) input = inputs_.emplace(c.times, accessor(c.times, 1, true)).first;
    const bool rotation = c.path == Channel::Path::kRotation;
    const int components = rotation ? 4 : 3;
    // And the same values (the loops' spins of one axis and laps): looked up for short channels
    // only, as a long one (the cycle layout's) is never repeated and would be held twice.
    int output = -1;
    if (c.values.size() <= kShareValuesUpTo) {
      auto same = outputs_.find(c.values);
      if (same == outputs_.end()) same = outputs_.emplace(c.values, accessor(c.values, components, false)).first;
      output = same->second;
    } else {
      output = accessor(c.values, components, false);
    }
    anim.samplers.push_back(
        {{"input", input->second},
         {"output", output},
         {"interpolation", c.interpolation == Channel::Interpolation::kCubicSpline ? "CUBICSPLINE" : "LINEAR"}});
    anim.channels.push_back({{"sampler", anim.samplers.size() - 1},
                             {"target", {{"node", node}, {"path", rotation ? "rotation" : "translation"}}}});
    summary_.keys += c.times.size();
    ++summary_.channels;
    if (rotation) {
      summary_.worst_angle_error_degrees = std::max(summary_.worst_angle_error_degrees, c.error);
    } else {
      ++summary_.translation_channels;
      summary_.worst_position_error = std::max(summary_.worst_position_error, c.error);
      summary_.worst_relative_position_error =
          std::max(summary_.worst_relative_position_error, c.size > 0 ? c.error / c.size : 0.0);
    }
  }

  void finish(AnimationJson&& anim, const std::string& name) {
    if (anim.channels.empty()) return;
    doc_.push("animations", {{"name", name}, {"channels", std::move(anim.channels)}, {"samplers", std::move(anim.samplers)}});
    ++summary_.animations;
  }

  // The two bufferViews, and every accessor pointed at its own.
  void write_views() {
    if (pending_.empty()) return;
    const int times = doc_.add_view(times_.data(), times_.size() * sizeof(float), 0);
    const int values = doc_.add_view(values_.data(), values_.size() * sizeof(float), 0);
    for (const auto& [index, is_time] : pending_)
      doc_.json["accessors"][static_cast<std::size_t>(index)]["bufferView"] = is_time ? times : values;
  }

 private:
  static constexpr int kFloat = 5126;
  static constexpr std::size_t kShareValuesUpTo = 1 << 16;  // floats

  // A FLOAT accessor of `data` (`components` a key: 1 for times, with their bounds, which glTF
  // requires of an animation's input), its bufferView filled in by write_views.
  int accessor(const std::vector<float>& data, int components, bool is_time) {
    std::vector<float>& into = is_time ? times_ : values_;
    const std::size_t offset = into.size() * sizeof(float);
    into.insert(into.end(), data.begin(), data.end());
    static const char* const kTypes[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
    Json a = {{"bufferView", 0},
              {"byteOffset", offset},
              {"componentType", kFloat},
              {"count", data.size() / static_cast<std::size_t>(components)},
              {"type", kTypes[components]}};
    if (is_time && !data.empty()) {
      const auto [lo, hi] = std::minmax_element(data.begin(), data.end());
      a["min"] = Json::array({gltf::exact(*lo)});
      a["max"] = Json::array({gltf::exact(*hi)});
    }
    const int index = doc_.push("accessors", std::move(a));
    pending_.emplace_back(index, is_time);
    return index;
  }

  gltf::Document& doc_;
  ExportSummary& summary_;
  std::map<std::vector<float>, int> inputs_, outputs_;
  std::vector<float> times_, values_;
  std::vector<std::pair<int, bool>> pending_;  // accessor, and whether it holds times
};

// A loop's length: whole laps of its period, so that, stored as a float, it drifts from the
// engine by less than the keys' own bounds in kLoopHorizon seconds of play (export/cycle.hpp):
// a spin by its angle tolerance (0.02 degrees: 5.6e-5 laps), a path by its position tolerance
// over pi (a round path's circumference is pi times its size: 3.2e-5 laps). The drift grows on
// linearly after that; a loop that a float holds exactly never drifts.
constexpr double kLoopHorizon = 3600;  // an hour
constexpr int kMaxLoopLaps = 1000;

double drift_budget_laps(const PeriodMotions& p, const ExportOptions& options) {
  double budget = options.angle_tolerance_degrees / 360.0;
  for (const AnimatedNode* a : p.motions)
    if (std::holds_alternative<scene::TimedTranslate>(a->transform->op))
      budget = std::min(budget, options.position_tolerance / kPi);
  return budget;
}

std::string loop_name(double period, int laps) {
  char buf[96];
  if (laps == 1) std::snprintf(buf, sizeof buf, "loop %g s", period);
  else std::snprintf(buf, sizeof buf, "loop %g s (%d laps of %g s)", laps * period, laps, period);
  return buf;
}

void add_animation(gltf::Document& doc, const scene::Scene& scene, const NodeTree& tree, const ExportOptions& options,
                   ExportSummary& summary) {
  if (tree.animated.empty()) return;
  const bool loops = options.layout == AnimationLayout::kLoops;
  const Cycle cycle = choose_cycle(tree.animated, options);
  summary.cycle = cycle.seconds;
  summary.seamless = cycle.common;
  summary.cycle_note = cycle.note;
  // A player can tell the common cycle (a scrubber's length) where there is one.
  if (cycle.common) doc.json["scenes"][0]["extras"]["cg_common_cycle"] = gltf::number(cycle.seconds);

  SamplingOptions sampling;
  sampling.position_tolerance = options.position_tolerance;
  sampling.angle_tolerance_degrees = options.angle_tolerance_degrees;
  sampling.cubic_translations = options.cubic_translations;
  std::vector<PeriodMotions> periods = by_period(tree.animated);
  double estimate = 0.0;
  summary.shortest_period = periods.front().period;
  for (PeriodMotions& p : periods) {
    for (const AnimatedNode* a : p.motions) p.fractions = merge_fractions(p.fractions, lap_fractions(*a->transform, sampling));
    if (loops) {
      const LoopLength length = loop_laps(p.period, kLoopHorizon, drift_budget_laps(p, options), kMaxLoopLaps);
      p.loop_laps = length.laps;
      summary.loop_drift_laps = std::max(summary.loop_drift_laps, length.drift_laps);
    }
    const double laps = loops ? p.loop_laps : cycle.seconds / p.period;
    for (const AnimatedNode* a : p.motions) estimate += laps * keys_per_lap(*a->transform, p.fractions);
    summary.shortest_period = std::min(summary.shortest_period, p.period);
    summary.longest_period = std::max(summary.longest_period, p.period);
  }
  if (estimate > kMaxKeys)
    throw UserError(SourcePos{scene.file, 0}, "the animation over its cycle of " + std::to_string(cycle.seconds) +
                                                  " s would need about " +
                                                  std::to_string(static_cast<long long>(estimate)) +
                                                  " keys; give a shorter cycle with --export-cycle SECONDS, or "
                                                  "write one loop a period with --export-animation loops");

  AnimationWriter writer(doc, summary);
  AnimationJson whole;
  for (const PeriodMotions& p : periods) {
    sampling.cycle = loops ? p.loop_laps * p.period : cycle.seconds;
    AnimationJson one;
    for (const AnimatedNode* a : p.motions)
      for (const Channel& c : sample_transform(*a->transform, sampling, p.fractions))
        writer.add(loops ? one : whole, a->node, c);
    if (loops) writer.finish(std::move(one), loop_name(p.period, p.loop_laps));
  }
  if (!loops) writer.finish(std::move(whole), "scene");
  writer.write_views();
}

}  // namespace

gltf::Document build_document(const scene::Scene& scene, const ExportOptions& options, ExportSummary& summary) {
  gltf::Document doc(std::string("cg-toolchain engine ") + kVersion);
  AssetExporter assets(doc, scene, scene.lights.empty());
  const NodeTree tree = add_group_nodes(doc, scene, [&](const scene::Model& m) { return assets.mesh_for(m); });
  Json roots = Json::array();
  for (int r : tree.roots) roots.push_back(r);
  roots.push_back(add_camera(doc, scene));
  const std::vector<int> lights = add_lights(doc, scene);
  for (int l : lights) roots.push_back(l);
  const std::string name = std::filesystem::path(scene.file).filename().string();
  doc.json["scene"] = doc.push("scenes", {{"name", name}, {"nodes", std::move(roots)}});
  add_animation(doc, scene, tree, options, summary);
  summary.nodes = doc.json["nodes"].size();
  summary.meshes = assets.meshes();
  summary.materials = assets.materials();
  summary.textures = assets.textures();
  summary.lights = lights.size();
  summary.cameras = doc.json["cameras"].size();
  summary.warnings = assets.warnings();
  return doc;
}

ExportSummary write_scene(const scene::Scene& scene, const std::string& path, const ExportOptions& options) {
  ExportSummary summary;
  const gltf::Document doc = build_document(scene, options, summary);
  summary.files = gltf::write_gltf(doc, path, options.vet_output);
  return summary;
}

}  // namespace cg::gltf_export
