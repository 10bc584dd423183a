// The glTF export (engine/export): the common cycle, the sampled channels against the engine's
// own animation, and the node tree a glTF player composes against the Animator's world matrices.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "anim/evaluate.hpp"
#include "cg/gltf.hpp"
#include "cg/model_io.hpp"
#include "export/channels.hpp"
#include "export/cycle.hpp"
#include "export/scene_export.hpp"
#include "primitives/primitives.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"

namespace {

namespace ge = cg::gltf_export;
using cg::gltf::Json;

double angle_between(const glm::quat& a, const glm::quat& b) {
  const glm::dquat d = glm::conjugate(glm::dquat(a)) * glm::dquat(b);
  return glm::degrees(2.0 * std::atan2(glm::length(glm::dvec3(d.x, d.y, d.z)), std::abs(d.w)));
}

glm::quat engine_rotation(const cg::scene::Transform& t, double time) {
  return glm::normalize(glm::quat_cast(glm::mat3(cg::anim::transform_matrix(t, time))));
}

TEST(ExportCycle, is_the_least_common_multiple_of_decimal_periods) {
  EXPECT_DOUBLE_EQ(ge::common_cycle({4, 5}, 3600).seconds, 20.0);
  EXPECT_DOUBLE_EQ(ge::common_cycle({3, 10}, 3600).seconds, 30.0);
  EXPECT_DOUBLE_EQ(ge::common_cycle({0.5, 0.75}, 3600).seconds, 1.5);
  EXPECT_DOUBLE_EQ(ge::common_cycle({2.5, 4, 4}, 3600).seconds, 20.0);
  EXPECT_DOUBLE_EQ(ge::common_cycle({0.1, 0.3}, 3600).seconds, 0.3);
  EXPECT_TRUE(ge::common_cycle({4, 5}, 3600).common);
  EXPECT_EQ(ge::common_cycle({}, 3600).seconds, 0.0);
}

TEST(ExportCycle, past_the_limit_is_the_longest_period_and_says_which_motions_jump) {
  const ge::Cycle c = ge::common_cycle({7, 11, 13, 17, 3.3}, 3600);  // lcm 561 561 s
  EXPECT_FALSE(c.common);
  EXPECT_DOUBLE_EQ(c.seconds, 17.0);
  EXPECT_NE(c.note.find("4 of 5 motions jump"), std::string::npos) << c.note;
}

TEST(ExportCycle, a_loop_spans_as_many_laps_as_keep_its_float_length_from_drifting) {
  const double hour = 3600, budget = 0.02 / 360;  // a spin's: its angle tolerance, in turns
  const ge::LoopLength one_lap = ge::loop_laps(0.0175, hour, 1.0, 1);
  EXPECT_EQ(one_lap.laps, 1);
  EXPECT_GT(one_lap.drift_laps, budget);  // Phobos's spin as a float: 0.3 degrees an hour
  const ge::LoopLength phobos = ge::loop_laps(0.0175, hour, budget, 1000);
  EXPECT_EQ(phobos.laps, 25);  // 0.4375 s, which a float holds exactly, as it does 24 times that
  EXPECT_LT(phobos.drift_laps, 1e-9);
  EXPECT_EQ(ge::loop_laps(4, hour, budget, 1000).laps, 1);
  const ge::LoopLength moon = ge::loop_laps(0.0969, hour, budget, 1000);
  EXPECT_GT(moon.laps, 1);
  EXPECT_LE(moon.drift_laps, budget);
}

cg::scene::Transform timed_rotate(double period, glm::vec3 axis) {
  return {cg::scene::TimedRotate{period, axis}, {}};
}

cg::scene::Transform path(double period, bool align) {
  cg::scene::TimedTranslate p;
  p.period = period;
  p.align = align;
  p.points = {{0, 0, 4}, {4, 0, 0}, {0, 0, -4}, {-4, 10, 0}};  // the staff's test_3_1 path
  return {p, {}};
}

ge::SamplingOptions over(double cycle) {
  ge::SamplingOptions o;
  o.cycle = cycle;
  return o;
}

TEST(ExportChannels, timed_rotate_keys_every_20th_of_a_lap_reproduce_the_engine_between_keys) {
  const auto t = timed_rotate(3, {1, 2, 0.5f});
  const auto channels = ge::sample_transform(t, over(30));
  ASSERT_EQ(channels.size(), 1u);
  const ge::Channel& c = channels[0];
  EXPECT_EQ(c.path, ge::Channel::Path::kRotation);
  EXPECT_EQ(c.times.size(), 201u);  // 10 laps of 20 keys, and the last at 30 s
  EXPECT_FLOAT_EQ(c.times.back(), 30.0f);
  double worst = 0;
  for (int i = 0; i <= 3000; ++i) worst = std::max(worst, angle_between(ge::play_rotation(c, i * 0.01), engine_rotation(t, i * 0.01)));
  EXPECT_LT(worst, 1e-3);
  // The error reported is the larger of slerp's (exact) and a lerp of the components' (Blender's).
  EXPECT_GT(c.error, 1e-3);
  EXPECT_LE(c.error, 0.02);
}

// The largest distance between a translation channel and the engine's path, at `samples` times
// spread over [0, span].
double worst_position(const ge::Channel& c, const cg::scene::Transform& t, double span, int samples) {
  double worst = 0;
  for (int i = 0; i <= samples; ++i) {
    const double time = i * span / samples;
    worst = std::max(worst, static_cast<double>(glm::length(ge::play_translation(c, time) -
                                                            glm::vec3(cg::anim::transform_matrix(t, time)[3]))));
  }
  return worst;
}

TEST(ExportChannels, catmull_rom_translate_is_linear_keys_within_the_bound_of_the_paths_size) {
  const auto t = path(10, false);
  const auto channels = ge::sample_transform(t, over(20));
  ASSERT_EQ(channels.size(), 1u);
  const ge::Channel& c = channels[0];
  EXPECT_EQ(c.interpolation, ge::Channel::Interpolation::kLinear);
  const double size = std::sqrt(8.0 * 8.0 + 10.0 * 10.0 + 8.0 * 8.0);  // the points' bounding box
  EXPECT_NEAR(c.size, size, 1e-5);
  EXPECT_LE(c.error, 1e-4 * size);
  EXPECT_LE(worst_position(c, t, 20, 20011), 1e-4 * size);
  EXPECT_GT(c.times.size(), 64u);  // more than a key per initial span: the curve needs them
  EXPECT_LT(c.times.size(), 2 * 2048u);
}

TEST(ExportChannels, a_key_moved_just_past_the_bound_is_seen) {
  const auto t = path(10, false);
  ge::Channel c = ge::sample_transform(t, over(10))[0];
  c.values[3 * 5] += 2e-3f;  // key 5's x: 1.3e-4 of the path's size, past the 1e-4 bound
  EXPECT_GT(worst_position(c, t, 10, 20011), 1.5e-3);
}

TEST(ExportChannels, motions_of_one_period_are_keyed_at_the_union_of_their_fractions) {
  const auto spin = timed_rotate(10, {0, 1, 0});
  const auto move = path(10, true);
  const auto o = over(10);
  const auto fractions = ge::merge_fractions(ge::lap_fractions(spin, o), ge::lap_fractions(move, o));
  const auto a = ge::sample_transform(spin, o, fractions);
  const auto b = ge::sample_transform(move, o, fractions);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(a[0].times, b[0].times);
  EXPECT_EQ(b[0].times, b[1].times);
  EXPECT_EQ(a[0].times.size(), fractions.size() + 1);  // and the end of the lap
  EXPECT_LT(a[0].error, 1e-3);
}

TEST(ExportChannels, catmull_rom_translate_on_request_is_an_exact_cubic_spline) {
  const auto t = path(10, false);
  ge::SamplingOptions o = over(10);
  o.cubic_translations = true;
  const auto channels = ge::sample_transform(t, o);
  ASSERT_EQ(channels.size(), 1u);
  const ge::Channel& c = channels[0];
  EXPECT_EQ(c.interpolation, ge::Channel::Interpolation::kCubicSpline);
  EXPECT_EQ(c.times.size(), 5u);  // one key per control point, and the end of the lap
  double worst = 0;
  for (int i = 0; i <= 997; ++i) {
    const double time = i * 10.0 / 997;
    worst = std::max(worst, static_cast<double>(glm::length(ge::play_translation(c, time) -
                                                            glm::vec3(cg::anim::transform_matrix(t, time)[3]))));
  }
  EXPECT_LT(worst, 1e-4);  // the path is about 14 units across
}

TEST(ExportChannels, aligned_translate_rotation_stays_within_the_angle_tolerance) {
  const auto t = path(10, true);
  ge::SamplingOptions o = over(20);
  const auto channels = ge::sample_transform(t, o);
  ASSERT_EQ(channels.size(), 2u);
  const ge::Channel& turn = channels[1];
  EXPECT_EQ(turn.path, ge::Channel::Path::kRotation);
  double worst = 0;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> in(0.0, 20.0);
  for (int i = 0; i < 3000; ++i) {
    const double time = in(random);
    worst = std::max(worst, angle_between(ge::play_rotation(turn, time), engine_rotation(t, time)));
  }
  EXPECT_LT(worst, o.angle_tolerance_degrees);
  EXPECT_LE(turn.error, o.angle_tolerance_degrees);
}

TEST(ExportChannels, consecutive_rotation_keys_stay_in_one_hemisphere) {
  const auto c = ge::sample_transform(timed_rotate(1, {0, 1, 0}), over(5))[0];
  for (std::size_t k = 1; k < c.times.size(); ++k) {
    const float* a = &c.values[4 * (k - 1)];
    const float* b = &c.values[4 * k];
    EXPECT_GT(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3], 0.0f) << "key " << k;
  }
}

// ---- the whole document ---------------------------------------------------------------------

// Reads accessor `index` of `doc` as floats.
std::vector<float> floats(const cg::gltf::Document& doc, int index) {
  const Json& a = doc.json["accessors"][static_cast<std::size_t>(index)];
  const Json& v = doc.json["bufferViews"][a["bufferView"].get<std::size_t>()];
  const std::size_t components = a["type"] == "VEC4" ? 4 : a["type"] == "VEC3" ? 3 : a["type"] == "VEC2" ? 2 : 1;
  std::vector<float> out(a["count"].get<std::size_t>() * components);
  std::memcpy(out.data(), doc.bin.data() + v["byteOffset"].get<std::size_t>() + a.value("byteOffset", std::size_t{0}),
              out.size() * sizeof(float));
  return out;
}

glm::vec3 vec3_of(const Json& j, glm::vec3 fallback) {
  return j.is_array() ? glm::vec3(j[0].get<float>(), j[1].get<float>(), j[2].get<float>()) : fallback;
}
glm::quat quat_of(const Json& j) {
  return j.is_array() ? glm::quat(j[3].get<float>(), j[0].get<float>(), j[1].get<float>(), j[2].get<float>())
                      : glm::quat(1, 0, 0, 0);
}

// A glTF player: every mesh node's world matrix at time t, in depth-first order.
class Player {
 public:
  explicit Player(const cg::gltf::Document& doc) : doc_(doc) {
    if (!doc.json.contains("animations")) return;
    const Json& anim = doc.json["animations"][0];
    for (const Json& ch : anim["channels"]) {
      const Json& s = anim["samplers"][ch["sampler"].get<std::size_t>()];
      ge::Channel c;
      c.path = ch["target"]["path"] == "rotation" ? ge::Channel::Path::kRotation : ge::Channel::Path::kTranslation;
      c.interpolation = s["interpolation"] == "CUBICSPLINE" ? ge::Channel::Interpolation::kCubicSpline
                                                            : ge::Channel::Interpolation::kLinear;
      c.times = floats(doc, s["input"].get<int>());
      c.values = floats(doc, s["output"].get<int>());
      (c.path == ge::Channel::Path::kRotation ? rotation_ : translation_)[ch["target"]["node"].get<int>()] = c;
    }
  }

  std::vector<glm::mat4> mesh_worlds(double t) const {
    std::vector<glm::mat4> out;
    for (const Json& root : doc_.json["scenes"][0]["nodes"]) visit(root.get<int>(), glm::mat4(1.0f), t, out);
    return out;
  }

 private:
  void visit(int index, const glm::mat4& parent, double t, std::vector<glm::mat4>& out) const {
    const Json& n = doc_.json["nodes"][static_cast<std::size_t>(index)];
    glm::vec3 translation = vec3_of(n.value("translation", Json()), glm::vec3(0.0f));
    glm::quat rotation = quat_of(n.value("rotation", Json()));
    const glm::vec3 scale = vec3_of(n.value("scale", Json()), glm::vec3(1.0f));
    if (auto it = translation_.find(index); it != translation_.end()) translation = ge::play_translation(it->second, t);
    if (auto it = rotation_.find(index); it != rotation_.end()) rotation = ge::play_rotation(it->second, t);
    const glm::mat4 world = parent * glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) *
                            glm::scale(glm::mat4(1.0f), scale);
    if (n.contains("mesh")) out.push_back(world);
    if (n.contains("children"))
      for (const Json& c : n["children"]) visit(c.get<int>(), world, t, out);
  }

  const cg::gltf::Document& doc_;
  std::map<int, ge::Channel> translation_, rotation_;
};

class ExportScene : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cg::test::scratch_dir("gltf_export_unit");
    cg::write_model_file(dir_ + "/box.3d", cg::primitives::box(1, 2), cg::ModelFormat::kTriangles);
  }
  cg::scene::Scene parse(const std::string& xml) { return cg::scene::parse_scene(xml, dir_ + "/scene.xml"); }
  std::string dir_;
};

// Every order the staff's files use, timed transforms among static ones, a rotation after a
// non-uniform scale (which one TRS cannot hold), nested groups and several models in one group.
const char* kNestedScene = R"(<world>
  <window width="400" height="300"/>
  <camera><position x="6" y="5" z="9"/><lookAt x="0" y="1" z="0"/><projection fov="50" near="0.5" far="80"/></camera>
  <lights><light type="directional" dirx="0.3" diry="1" dirz="0.5"/><light type="spot" posx="0" posy="5" posz="0" dirx="0" diry="-1" dirz="0" cutoff="30"/></lights>
  <group>
    <transform><translate x="1" y="0" z="-1"/><rotate angle="30" x="0" y="1" z="0"/><scale x="2" y="1" z="0.5"/><rotate angle="45" x="1" y="0" z="1"/></transform>
    <models><model file="box.3d"/></models>
    <group>
      <transform>
        <rotate time="4" x="0" y="1" z="0.3"/>
        <translate x="3" y="0" z="0"/>
        <translate time="5" align="true"><point x="4" y="0" z="0"/><point x="0" y="1.5" z="4"/><point x="-4" y="0" z="0"/><point x="0" y="-1.5" z="-4"/></translate>
        <scale x="0.6" y="0.3" z="0.6"/>
        <rotate angle="-90" x="1" y="0" z="0"/>
      </transform>
      <models><model file="box.3d"><color><diffuse R="200" G="90" B="60"/></color></model><model file="box.3d"/></models>
      <group><transform><translate time="2.5"><point x="0" y="0" z="1"/><point x="1" y="0" z="0"/><point x="0" y="0" z="-1"/><point x="-1" y="0" z="0"/></translate></transform>
        <models><model file="box.3d"/></models></group>
    </group>
  </group>
</world>)";

TEST_F(ExportScene, a_players_node_matrices_equal_the_engines_world_matrices_at_any_time) {
  const auto scene = parse(kNestedScene);
  ge::ExportSummary summary;
  const cg::gltf::Document doc = ge::build_document(scene, {}, summary);
  EXPECT_DOUBLE_EQ(summary.cycle, 20.0);  // lcm(4, 5, 2.5)
  EXPECT_TRUE(summary.seamless);
  const Player player(doc);
  cg::anim::Animator animator(scene);
  cg::anim::Frame frame;
  for (double t : {0.0, 0.37, 1.25, 3.1, 4.99, 7.77, 12.5, 19.99}) {
    animator.evaluate(t, frame);
    const std::vector<glm::mat4> worlds = player.mesh_worlds(t);
    ASSERT_EQ(worlds.size(), frame.items.size());
    for (std::size_t i = 0; i < worlds.size(); ++i)
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
          EXPECT_NEAR(worlds[i][c][r], frame.items[i].world[c][r], 2e-3) << "model " << i << " t=" << t;
  }
}

TEST_F(ExportScene, loops_are_one_animation_a_period_each_a_whole_number_of_laps_long) {
  const auto scene = parse(kNestedScene);
  ge::ExportOptions options;
  options.layout = ge::AnimationLayout::kLoops;
  ge::ExportSummary summary;
  const cg::gltf::Document doc = ge::build_document(scene, options, summary);
  EXPECT_EQ(summary.animations, 3u);  // 4 s, 5 s and 2.5 s
  ASSERT_EQ(doc.json["animations"].size(), 3u);
  EXPECT_DOUBLE_EQ(doc.json["scenes"][0]["extras"]["cg_common_cycle"].get<double>(), 20.0);
  for (const Json& anim : doc.json["animations"]) {
    const std::string name = anim["name"];
    const double length = std::stod(name.substr(5));  // "loop 4 s"
    for (const Json& sampler : anim["samplers"]) {
      const std::vector<float> times = floats(doc, sampler["input"].get<int>());
      EXPECT_EQ(times.front(), 0.0f) << name;
      EXPECT_FLOAT_EQ(times.back(), static_cast<float>(length)) << name;
    }
  }
  // The aligned path's translation and rotation share one time accessor.
  const Json& path = doc.json["animations"][1];
  ASSERT_EQ(path["samplers"].size(), 2u);
  EXPECT_EQ(path["samplers"][0]["input"], path["samplers"][1]["input"]);
}

TEST_F(ExportScene, one_vertex_set_per_model_file_shared_by_a_mesh_per_material) {
  const auto scene = parse(kNestedScene);
  ge::ExportSummary summary;
  const cg::gltf::Document doc = ge::build_document(scene, {}, summary);
  EXPECT_EQ(summary.meshes, 2u);  // box.3d with the default material and with the colour
  const Json& meshes = doc.json["meshes"];
  EXPECT_EQ(meshes[0]["primitives"][0]["attributes"], meshes[1]["primitives"][0]["attributes"]);
  EXPECT_NE(meshes[0]["primitives"][0]["material"], meshes[1]["primitives"][0]["material"]);
}

TEST_F(ExportScene, camera_node_is_the_scenes_camera) {
  const auto scene = parse(kNestedScene);
  ge::ExportSummary summary;
  const cg::gltf::Document doc = ge::build_document(scene, {}, summary);
  const Json& camera = doc.json["cameras"][0]["perspective"];
  EXPECT_NEAR(camera["yfov"].get<double>(), glm::radians(50.0), 1e-6);
  EXPECT_NEAR(camera["aspectRatio"].get<double>(), 400.0 / 300.0, 1e-6);
  EXPECT_NEAR(camera["znear"].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(camera["zfar"].get<double>(), 80.0, 1e-9);
  for (const Json& n : doc.json["nodes"]) {
    if (!n.contains("camera")) continue;
    const glm::vec3 forward = quat_of(n["rotation"]) * glm::vec3(0, 0, -1);
    const glm::vec3 up = quat_of(n["rotation"]) * glm::vec3(0, 1, 0);
    EXPECT_NEAR(glm::dot(forward, glm::normalize(glm::vec3(0, 1, 0) - glm::vec3(6, 5, 9))), 1.0f, 1e-5f);
    EXPECT_GT(up.y, 0.5f);
    EXPECT_EQ(vec3_of(n["translation"], {}), glm::vec3(6, 5, 9));
  }
}

TEST_F(ExportScene, lights_shine_where_the_scene_says) {
  const auto scene = parse(kNestedScene);
  ge::ExportSummary summary;
  const cg::gltf::Document doc = ge::build_document(scene, {}, summary);
  const Json& lights = doc.json["extensions"]["KHR_lights_punctual"]["lights"];
  ASSERT_EQ(lights.size(), 2u);
  EXPECT_EQ(lights[0]["type"], "directional");
  EXPECT_EQ(lights[1]["type"], "spot");
  EXPECT_NEAR(lights[1]["spot"]["outerConeAngle"].get<double>(), glm::radians(30.0), 1e-6);
  EXPECT_LT(lights[1]["spot"]["innerConeAngle"].get<double>(), lights[1]["spot"]["outerConeAngle"].get<double>());
  for (const Json& n : doc.json["nodes"]) {
    if (!n.contains("extensions")) continue;
    const int light = n["extensions"]["KHR_lights_punctual"]["light"].get<int>();
    const glm::vec3 shines = quat_of(n.value("rotation", Json())) * glm::vec3(0, 0, -1);
    const glm::vec3 want = light == 0 ? -glm::normalize(glm::vec3(0.3f, 1, 0.5f)) : glm::vec3(0, -1, 0);
    EXPECT_NEAR(glm::dot(shines, want), 1.0f, 1e-5f) << "light " << light;
  }
}

TEST_F(ExportScene, a_scene_without_lights_is_unlit_as_the_engine_draws_it) {
  const auto scene = parse(R"(<world><group><models><model file="box.3d"/>
    <model file="box.3d"><color><diffuse R="255" G="0" B="0"/></color></model></models></group></world>)");
  ge::ExportSummary summary;
  const cg::gltf::Document doc = ge::build_document(scene, {}, summary);
  ASSERT_EQ(doc.json["materials"].size(), 2u);
  for (const Json& m : doc.json["materials"]) EXPECT_TRUE(m["extensions"].contains("KHR_materials_unlit"));
  // White without a colour, the colour with one (render/renderer.cpp's unlit rule).
  EXPECT_EQ(doc.json["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"], Json::array({1.0, 1.0, 1.0, 1.0}));
  EXPECT_EQ(doc.json["materials"][1]["pbrMetallicRoughness"]["baseColorFactor"], Json::array({1.0, 0.0, 0.0, 1.0}));
  EXPECT_FALSE(doc.json.contains("animations"));
}

TEST(ExportMaterial, roughness_and_shininess_map_both_ways) {
  EXPECT_FLOAT_EQ(cg::gltf::roughness_for(glm::vec3(0.0f), 128), 1.0f);  // no highlight
  EXPECT_FLOAT_EQ(cg::gltf::roughness_for(glm::vec3(1.0f), 0), 1.0f);
  for (float n : {1.0f, 8.0f, 32.0f, 64.0f, 128.0f})
    EXPECT_NEAR(cg::gltf::shininess_for(cg::gltf::roughness_for(glm::vec3(1.0f), n)), n, 1e-2 * n);
  EXPECT_LT(cg::gltf::roughness_for(glm::vec3(1.0f), 128), cg::gltf::roughness_for(glm::vec3(1.0f), 8));
}

}  // namespace
