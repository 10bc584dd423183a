// The panel's text for a scene and the length of the time scrubber's cycle.
#include <gtest/gtest.h>

#include "scene/scene.hpp"
#include "view/scene_outline.hpp"

namespace {

cg::scene::Transform timed_rotate(double period) {
  cg::scene::Transform t;
  t.op = cg::scene::TimedRotate{period, {0, 1, 0}};
  return t;
}

cg::scene::Scene scene_with_periods(std::vector<double> periods) {
  cg::scene::Scene s;
  s.groups.emplace_back();
  for (double p : periods) s.groups[0].transforms.push_back(timed_rotate(p));
  return s;
}

TEST(SceneOutline, transforms_read_as_the_file_says_them) {
  cg::scene::Transform t;
  t.op = cg::scene::Translate{{1, 2.5f, -3}};
  EXPECT_EQ(cg::view::transform_text(t), "translate 1 2.5 -3");
  t.op = cg::scene::Rotate{30, {0, 1, 0}};
  EXPECT_EQ(cg::view::transform_text(t), "rotate 30\u00b0 about 0 1 0");
  t.op = cg::scene::Scale{{2, 2, 2}};
  EXPECT_EQ(cg::view::transform_text(t), "scale 2 2 2");
  EXPECT_EQ(cg::view::transform_text(timed_rotate(10)), "rotate 360\u00b0 every 10 s about 0 1 0");
  cg::scene::TimedTranslate path;
  path.period = 4.82;
  path.align = true;
  path.points.resize(8);
  t.op = path;
  EXPECT_EQ(cg::view::transform_text(t), "translate along 8 points, a lap every 4.82 s, aligned");
}

TEST(SceneOutline, lights_name_their_type_and_parameters) {
  cg::scene::Light l;
  l.type = cg::scene::LightType::kSpot;
  l.position = {0, 5, 0};
  l.direction = {0, -1, 0};
  l.cutoff_degrees = 30;
  EXPECT_EQ(cg::view::light_text(l), "spot at 0 5 0 towards 0 -1 0, cutoff 30\u00b0");
  l.type = cg::scene::LightType::kDirectional;
  EXPECT_EQ(cg::view::light_text(l), "directional towards 0 -1 0");
}

TEST(SceneOutline, groups_count_what_they_hold_and_hint_at_what_they_draw) {
  cg::scene::Scene s;
  s.meshes.emplace_back();
  s.textures.push_back({"textures/earth.png", {}});
  s.groups.resize(3);
  s.groups[1].parent = 0;
  s.groups[2].parent = 1;
  cg::scene::Model m;
  m.file = "sphere.3d";
  m.texture = 0;
  s.groups[2].models = {m, m};
  EXPECT_EQ(cg::view::group_text(s, 0), "group 0: 1 group (earth.png)");
  EXPECT_EQ(cg::view::group_text(s, 2), "group 2: 2 models (earth.png)");
  s.groups[2].models[0].texture = -1;
  EXPECT_EQ(cg::view::group_text(s, 1), "group 1: 1 group (sphere.3d)");
  const auto children = cg::view::group_children(s);
  EXPECT_EQ(children[0], std::vector<int>{1});
  EXPECT_EQ(children[1], std::vector<int>{2});
  EXPECT_TRUE(children[2].empty());
}

TEST(SceneOutline, the_cycle_is_the_least_common_multiple_of_the_periods) {
  EXPECT_DOUBLE_EQ(cg::view::scene_cycle(scene_with_periods({2, 3})), 6.0);
  EXPECT_DOUBLE_EQ(cg::view::scene_cycle(scene_with_periods({10, 2.5})), 10.0);
  EXPECT_DOUBLE_EQ(cg::view::scene_cycle(scene_with_periods({0.25, 0.4})), 2.0);
}

TEST(SceneOutline, an_endless_cycle_falls_back_to_the_longest_period) {
  // 7.001 s and 11.003 s repeat together only after 77 032 s, past an hour.
  EXPECT_DOUBLE_EQ(cg::view::scene_cycle(scene_with_periods({7.001, 11.003})), 11.003);
  // 1.4949 s is not a whole number of milliseconds.
  EXPECT_DOUBLE_EQ(cg::view::scene_cycle(scene_with_periods({1.4949, 0.0175, 50})), 50.0);
}

TEST(SceneOutline, a_still_scene_has_no_cycle) {
  EXPECT_EQ(cg::view::scene_cycle(scene_with_periods({})), 0.0);
}

}  // namespace
