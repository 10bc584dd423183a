// Selection, highlight and follow logic over a hand-built scene: no files, no GL.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "anim/evaluate.hpp"
#include "view/selection.hpp"

namespace {

using cg::view::Selection;

// root (0) { model a.3d ; group 1 { model b.3d, model c.3d ; group 2 { model d.3d } } ; group 3 { model e.3d } }
cg::scene::Scene tree() {
  cg::scene::Scene s;
  s.file = "scene.xml";
  cg::scene::MeshAsset unit;
  unit.bounds.add({-1, -1, -1});
  unit.bounds.add({1, 1, 1});
  s.meshes.push_back(unit);
  auto group = [&](int parent, std::vector<std::string> files, int line) {
    cg::scene::Group g;
    g.parent = parent;
    g.where = {"scene.xml", line};
    for (const std::string& f : files) {
      cg::scene::Model m;
      m.file = f;
      m.where = {"scene.xml", line + 1};
      g.models.push_back(m);
    }
    s.groups.push_back(g);
  };
  group(-1, {"a.3d"}, 1);
  group(0, {"b.3d", "c.3d"}, 10);
  group(1, {"d.3d"}, 20);
  group(0, {"e.3d"}, 30);
  return s;
}

TEST(Selection, an_item_selects_the_model_it_draws) {
  const auto scene = tree();
  const auto frame = cg::anim::evaluate(scene, 0.0);
  ASSERT_EQ(frame.items.size(), 5u);
  for (std::size_t i = 0; i < frame.items.size(); ++i) {
    const Selection s = cg::view::selection_of_item(scene, frame, i);
    EXPECT_EQ(s.group, static_cast<int>(frame.items[i].group));
    EXPECT_EQ(&scene.groups[s.group].models[s.model], frame.items[i].model);
  }
  EXPECT_TRUE(cg::view::selection_of_item(scene, frame, 99).empty());
}

TEST(Selection, a_group_covers_its_models_and_its_subgroups_models_only) {
  const auto scene = tree();
  const auto frame = cg::anim::evaluate(scene, 0.0);
  auto files = [&](const Selection& s) {
    std::vector<std::string> out;
    for (std::size_t i : cg::view::selected_items(scene, frame, s)) out.push_back(frame.items[i].model->file);
    std::sort(out.begin(), out.end());
    return out;
  };
  EXPECT_EQ(files({1, -1}), (std::vector<std::string>{"b.3d", "c.3d", "d.3d"}));
  EXPECT_EQ(files({1, 1}), (std::vector<std::string>{"c.3d"}));
  EXPECT_EQ(files({3, -1}), (std::vector<std::string>{"e.3d"}));
  EXPECT_EQ(files({0, -1}).size(), 5u);
  EXPECT_TRUE(files({}).empty());
  EXPECT_TRUE(files({7, -1}).empty()) << "a selection past the scene covers nothing";
}

TEST(Selection, centre_is_the_middle_of_the_selected_models_world_boxes) {
  auto scene = tree();
  scene.groups[3].transforms.push_back({cg::scene::Translate{{5, 0, 0}}, {}});
  scene.groups[2].transforms.push_back({cg::scene::TimedRotate{4.0, {0, 1, 0}}, {}});
  scene.groups[2].transforms.push_back({cg::scene::Translate{{0, 0, 3}}, {}});

  const auto frame = cg::anim::evaluate(scene, 0.0);
  const auto e = cg::view::selection_centre(scene, frame, {3, 0});
  ASSERT_TRUE(e);
  EXPECT_NEAR(glm::length(*e - glm::vec3(5, 0, 0)), 0.0f, 1e-5f);
  // d.3d circles the Y axis at radius 3: a quarter period later it is a quarter turn on.
  const auto d0 = cg::view::selection_centre(scene, frame, {2, 0});
  const auto d1 = cg::view::selection_centre(scene, cg::anim::evaluate(scene, 1.0), {2, 0});
  ASSERT_TRUE(d0 && d1);
  EXPECT_NEAR(glm::length(*d0 - glm::vec3(0, 0, 3)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(*d1 - glm::vec3(3, 0, 0)), 0.0f, 1e-4f);
  EXPECT_FALSE(cg::view::selection_centre(scene, frame, {}));
}

TEST(Selection, its_place_in_the_tree_survives_a_reload_that_renumbers_groups) {
  const auto before = tree();
  const auto path = cg::view::path_of(before, {3, 0});  // e.3d, the root's second child group
  auto after = tree();
  // A new group inside group 1 comes before group 3 in pre-order: group 3 becomes group 4.
  cg::scene::Group extra;
  extra.parent = 1;
  after.groups.insert(after.groups.begin() + 3, extra);
  after.groups[4].parent = 0;
  const Selection s = cg::view::resolve(after, path);
  EXPECT_EQ(s, (Selection{4, 0}));
  EXPECT_EQ(after.groups[4].models[0].file, "e.3d");
}

TEST(Selection, is_dropped_when_its_place_is_gone_or_holds_another_file) {
  const auto before = tree();
  auto fewer = tree();
  fewer.groups.pop_back();  // group 3 removed
  EXPECT_TRUE(cg::view::resolve(fewer, cg::view::path_of(before, {3, 0})).empty());
  auto renamed = tree();
  renamed.groups[1].models[1].file = "other.3d";
  EXPECT_TRUE(cg::view::resolve(renamed, cg::view::path_of(before, {1, 1})).empty());
  EXPECT_EQ(cg::view::resolve(renamed, cg::view::path_of(before, {1, -1})), (Selection{1, -1}))
      << "a group selection needs only its place";
  EXPECT_EQ(cg::view::resolve(before, cg::view::path_of(before, {0, -1})), (Selection{0, -1}));
  EXPECT_TRUE(cg::view::resolve(before, cg::view::path_of(before, {})).empty());
}

TEST(Selection, describes_itself_by_what_tells_it_apart_and_its_place) {
  auto scene = tree();
  EXPECT_EQ(cg::view::describe(scene, {1, 1}), "model 1 of group 1 (c.3d) scene.xml:11");
  EXPECT_EQ(cg::view::describe(scene, {2, -1}), "group 2 (d.3d) scene.xml:20");
  EXPECT_EQ(cg::view::describe(scene, {0, -1}), "group 0 (a.3d) scene.xml:1") << "the first model below it";
  EXPECT_EQ(cg::view::describe(scene, {}), "nothing");
  // Planets share one model file; their textures tell them apart.
  scene.textures.push_back({"textures/venus.png", {}});
  scene.groups[3].models[0].texture = 0;
  EXPECT_EQ(cg::view::describe(scene, {3, -1}), "group 3 (venus.png) scene.xml:30");
  EXPECT_EQ(cg::view::describe(scene, {3, 0}), "model 0 of group 3 (venus.png) scene.xml:31");
}

}  // namespace
