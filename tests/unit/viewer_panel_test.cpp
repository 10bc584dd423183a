// The viewer state the panel, picking, follow and live reload rely on.
#include <gtest/gtest.h>

#include "view/viewer.hpp"

namespace {

using cg::view::CameraMode;
using cg::view::InputEvent;
using cg::view::MouseButton;
using cg::view::Viewer;

cg::scene::Camera scene_camera() {
  cg::scene::Camera c;
  c.position = {3, 4, 5};
  c.look_at = {0, 1, 0};
  c.from_file = true;
  return c;
}

Viewer make_viewer() { return Viewer(scene_camera(), cg::render::RenderOptions{}, 0.0, 640, 480); }

void press(Viewer& v, char key) {
  v.handle(InputEvent::key_event(key, true));
  v.handle(InputEvent::key_event(key, false));
}

void click(Viewer& v, int x, int y, int jitter = 0) {
  v.handle(InputEvent::mouse_button(MouseButton::kLeft, true, x, y));
  if (jitter) v.handle(InputEvent::mouse_move(x + jitter, y));
  v.handle(InputEvent::mouse_button(MouseButton::kLeft, false, x + jitter, y));
}

TEST(ViewerPicking, a_click_asks_to_pick_at_the_pressed_pixel_and_leaves_the_view_alone) {
  Viewer v = make_viewer();
  EXPECT_FALSE(v.take_pick_request());
  click(v, 100, 120, 2);  // a hand's tremble is still a click
  const auto at = v.take_pick_request();
  ASSERT_TRUE(at);
  EXPECT_EQ(*at, std::make_pair(100, 120));
  EXPECT_FALSE(v.take_pick_request()) << "once per click";
  EXPECT_EQ(v.mode(), CameraMode::kScene) << "a click does not take the scene camera away";
  EXPECT_EQ(v.camera().position, scene_camera().position);
}

TEST(ViewerPicking, a_drag_turns_the_view_and_picks_nothing) {
  Viewer v = make_viewer();
  click(v, 100, 120, 30);
  EXPECT_FALSE(v.take_pick_request());
  EXPECT_EQ(v.mode(), CameraMode::kOrbit);
}

TEST(ViewerPicking, selecting_nothing_clears_the_selection_and_ends_follow) {
  Viewer v = make_viewer();
  v.select({2, 0}, "model planet.3d (s.xml:9)");
  EXPECT_EQ(v.take_message(), "selected model planet.3d (s.xml:9)");
  v.set_following(true);
  ASSERT_TRUE(v.following());
  v.select({}, "nothing");
  EXPECT_TRUE(v.selection().empty());
  EXPECT_FALSE(v.following());
  EXPECT_EQ(v.take_message(), "selection cleared");
}

TEST(ViewerFollow, needs_a_selection) {
  Viewer v = make_viewer();
  press(v, 'o');
  EXPECT_FALSE(v.following());
  EXPECT_NE(v.take_message().find("nothing selected"), std::string::npos);
}

TEST(ViewerFollow, keeps_the_body_centred_at_the_users_distance_and_angle) {
  Viewer v = make_viewer();
  v.select({1, 0}, "model");
  press(v, 'o');
  ASSERT_TRUE(v.following());
  EXPECT_EQ(v.mode(), CameraMode::kOrbit) << "follow is the orbit camera's";
  // The user turns and zooms while following.
  v.handle(InputEvent::wheel_event(+1));
  v.handle(InputEvent::mouse_button(MouseButton::kLeft, true, 10, 10));
  v.handle(InputEvent::mouse_move(60, 30));
  v.handle(InputEvent::mouse_button(MouseButton::kLeft, false, 60, 30));
  v.track(glm::vec3(0, 1, 0));
  const glm::vec3 offset = v.camera().position - v.camera().look_at;
  for (const glm::vec3 body : {glm::vec3(10, 0, 0), glm::vec3(-4, 2, 7), glm::vec3(0, -3, 1)}) {
    v.track(body);
    EXPECT_EQ(v.camera().look_at, body);
    EXPECT_LT(glm::length(v.camera().position - v.camera().look_at - offset), 1e-4f)
        << "the eye moves with the body: same distance, same heading";
  }
}

TEST(ViewerFollow, leaving_follow_keeps_the_view_where_it_is) {
  Viewer v = make_viewer();
  v.select({1, 0}, "model");
  v.set_following(true);
  v.track(glm::vec3(8, 0, 0));
  const cg::scene::Camera before = v.camera();
  press(v, 'o');
  EXPECT_FALSE(v.following());
  v.track(glm::vec3(-8, 0, 0));  // the body moves on; the view does not
  EXPECT_EQ(v.camera().position, before.position);
  EXPECT_EQ(v.camera().look_at, before.look_at);
}

TEST(ViewerFollow, ends_when_the_camera_leaves_orbit_or_the_body_is_gone) {
  Viewer v = make_viewer();
  v.select({1, 0}, "model");
  v.set_following(true);
  press(v, 'c');  // orbit -> fly
  EXPECT_FALSE(v.following());
  v.set_following(true);
  EXPECT_EQ(v.mode(), CameraMode::kOrbit);
  v.track(std::nullopt);
  EXPECT_FALSE(v.following());
}

TEST(ViewerPanel, u_flips_the_panel_and_the_fov_applies_to_every_camera) {
  Viewer v = make_viewer();
  EXPECT_TRUE(v.panel_visible());
  press(v, 'u');
  EXPECT_FALSE(v.panel_visible());
  press(v, 'u');
  EXPECT_TRUE(v.panel_visible());
  v.set_fov(35);
  EXPECT_FLOAT_EQ(v.camera().fov_degrees, 35);
  press(v, 'c');
  EXPECT_FLOAT_EQ(v.camera().fov_degrees, 35);
  v.set_fov(500);
  EXPECT_FLOAT_EQ(v.fov(), Viewer::kMaxFov);
}

TEST(ViewerPanel, clock_controls_clamp_like_the_keys) {
  Viewer v = make_viewer();
  v.clock().set_speed(1000);
  EXPECT_DOUBLE_EQ(v.clock().speed(), 64);
  v.clock().set_speed(0);
  EXPECT_DOUBLE_EQ(v.clock().speed(), 1.0 / 64);
  v.clock().set_paused(true);
  v.update(1);
  EXPECT_DOUBLE_EQ(v.clock().time(), 0);
  v.clock().set_paused(false);
  v.clock().set_reversed(true);
  v.clock().set_speed(2);
  v.update(1);
  EXPECT_DOUBLE_EQ(v.clock().time(), -2);
}

TEST(ViewerReload, a_changed_file_camera_replaces_the_scene_camera_and_other_state_stays) {
  Viewer v = make_viewer();
  v.update(3.0);
  press(v, 'm');
  v.select({2, 1}, "model");
  cg::scene::Camera moved = scene_camera();
  moved.position = {0, 10, 0.5f};
  moved.fov_degrees = 40;
  v.scene_reloaded(moved);
  EXPECT_EQ(v.camera().position, moved.position);
  EXPECT_FLOAT_EQ(v.camera().fov_degrees, 40);
  EXPECT_DOUBLE_EQ(v.clock().time(), 3.0);
  EXPECT_TRUE(v.options().wireframe);
  EXPECT_EQ(v.selection(), (cg::view::Selection{2, 1}));
}

TEST(ViewerReload, the_orbit_camera_and_a_framed_camera_are_kept) {
  Viewer v = make_viewer();
  press(v, 'c');
  v.handle(InputEvent::wheel_event(+1));
  const cg::scene::Camera before = v.camera();
  v.scene_reloaded(scene_camera());  // the file's camera did not change
  EXPECT_EQ(v.camera().position, before.position);

  cg::scene::Camera framed;  // no <camera>: the loader framed the scene
  framed.from_file = false;
  Viewer w(framed, {}, 0.0, 640, 480);
  cg::scene::Camera reframed = framed;
  reframed.position = {50, 50, 50};  // the models changed, so did the framing
  w.scene_reloaded(reframed);
  EXPECT_EQ(w.camera().position, framed.position) << "the framing shown is kept";
}

}  // namespace
