#include <cmath>

#include <gtest/gtest.h>

#include "cg/error.hpp"
#include "view/heading.hpp"
#include "view/input_script.hpp"
#include "view/viewer.hpp"

namespace {

using cg::view::CameraMode;
using cg::view::InputEvent;
using cg::view::Viewer;

cg::scene::Camera scene_camera() {
  cg::scene::Camera c;
  c.position = {3, 4, 5};
  c.look_at = {0, 1, 0};
  return c;
}

Viewer make_viewer() { return Viewer(scene_camera(), cg::render::RenderOptions{}, 0.0, 640, 480); }

void press(Viewer& v, char key) {
  v.handle(InputEvent::key_event(key, true));
  v.handle(InputEvent::key_event(key, false));
}

float distance(const glm::vec3& a, const glm::vec3& b) { return glm::length(a - b); }

TEST(Viewer, starts_with_the_scene_camera) {
  const Viewer v = make_viewer();
  EXPECT_EQ(v.mode(), CameraMode::kScene);
  EXPECT_EQ(v.camera().position, scene_camera().position);
  EXPECT_EQ(v.camera().look_at, scene_camera().look_at);
}

TEST(Viewer, toggle_keys_flip_each_drawing_option) {
  Viewer v = make_viewer();
  const auto before = v.options();
  press(v, 'm');
  EXPECT_NE(v.options().wireframe, before.wireframe);
  press(v, 'x');
  EXPECT_NE(v.options().axes, before.axes);
  press(v, 'k');
  EXPECT_NE(v.options().curves, before.curves);
  press(v, 'b');
  EXPECT_NE(v.options().cull_back_faces, before.cull_back_faces);
  press(v, 'l');
  EXPECT_NE(v.options().lighting, before.lighting);
  press(v, 't');
  EXPECT_NE(v.options().textures, before.textures);
  press(v, 'g');
  EXPECT_NE(v.options().frustum_culling, before.frustum_culling);
  for (char k : {'m', 'x', 'k', 'b', 'l', 't', 'g'}) press(v, k);
  EXPECT_EQ(v.options(), before);
}

TEST(Viewer, dragging_orbits_around_the_look_at_point_at_constant_distance) {
  Viewer v = make_viewer();
  const float d0 = distance(v.camera().position, v.camera().look_at);
  v.handle(InputEvent::mouse_button(cg::view::MouseButton::kLeft, true, 100, 100));
  v.handle(InputEvent::mouse_move(160, 130));
  v.handle(InputEvent::mouse_button(cg::view::MouseButton::kLeft, false, 160, 130));
  EXPECT_EQ(v.mode(), CameraMode::kOrbit);
  EXPECT_GT(distance(v.camera().position, scene_camera().position), 0.5f);
  EXPECT_NEAR(distance(v.camera().position, v.camera().look_at), d0, 1e-4f);
  EXPECT_EQ(v.camera().look_at, scene_camera().look_at);
}

TEST(Viewer, switching_to_the_orbit_camera_does_not_jump) {
  Viewer v = make_viewer();
  press(v, 'c');
  EXPECT_EQ(v.mode(), CameraMode::kOrbit);
  EXPECT_LT(distance(v.camera().position, scene_camera().position), 1e-4f);
}

TEST(Viewer, wheel_zooms_the_orbit_camera_in_and_out) {
  Viewer v = make_viewer();
  press(v, 'c');
  const float d0 = distance(v.camera().position, v.camera().look_at);
  v.handle(InputEvent::wheel_event(+1));
  const float d1 = distance(v.camera().position, v.camera().look_at);
  EXPECT_LT(d1, d0);
  v.handle(InputEvent::wheel_event(-1));
  EXPECT_NEAR(distance(v.camera().position, v.camera().look_at), d0, 1e-4f);
}

TEST(Viewer, fly_movement_is_per_second_not_per_frame) {
  Viewer a = make_viewer(), b = make_viewer();
  for (Viewer* v : {&a, &b}) {
    press(*v, 'c');
    press(*v, 'c');
    ASSERT_EQ(v->mode(), CameraMode::kFly);
    v->handle(InputEvent::key_event('w', true));
  }
  a.update(1.0);                             // one frame of a second
  for (int i = 0; i < 60; ++i) b.update(1.0 / 60);  // sixty frames
  EXPECT_LT(distance(a.camera().position, b.camera().position), 1e-3f);
  EXPECT_GT(distance(a.camera().position, scene_camera().position), 0.1f);
  // Forward is towards where the camera looked.
  const glm::vec3 look = glm::normalize(scene_camera().look_at - scene_camera().position);
  EXPECT_GT(glm::dot(a.camera().position - scene_camera().position, look), 0.0f);
}

TEST(Viewer, reset_key_returns_to_the_scene_camera) {
  Viewer v = make_viewer();
  press(v, 'c');
  v.handle(InputEvent::wheel_event(+1));
  press(v, '0');
  EXPECT_EQ(v.mode(), CameraMode::kScene);
  EXPECT_EQ(v.camera().position, scene_camera().position);
}

TEST(Viewer, clock_pauses_scales_and_reverses) {
  Viewer v = make_viewer();
  v.update(1.0);
  EXPECT_DOUBLE_EQ(v.clock().time(), 1.0);
  press(v, ' ');
  v.update(1.0);
  EXPECT_DOUBLE_EQ(v.clock().time(), 1.0);
  press(v, ' ');
  press(v, '.');
  v.update(1.0);
  EXPECT_DOUBLE_EQ(v.clock().time(), 3.0);
  press(v, 'v');
  v.update(0.5);
  EXPECT_DOUBLE_EQ(v.clock().time(), 2.0);
  press(v, ',');
  v.update(1.0);
  EXPECT_DOUBLE_EQ(v.clock().time(), 1.0);
}

TEST(Viewer, hours_of_frames_keep_the_clock_exact) {
  cg::view::SceneClock clock;
  const int frames = 5 * 3600 * 60;  // five hours at 60 fps
  for (int i = 0; i < frames; ++i) clock.advance(1.0 / 60.0);
  EXPECT_NEAR(clock.time(), 5 * 3600.0, 1e-6);
}

TEST(Viewer, a_window_resized_to_zero_keeps_a_drawable_size) {
  Viewer v = make_viewer();
  v.handle(InputEvent::resize(0, 0));
  EXPECT_EQ(v.width(), 1);
  EXPECT_EQ(v.height(), 1);
}

TEST(Viewer, quit_help_and_screenshot_requests) {
  Viewer v = make_viewer();
  press(v, 'h');
  EXPECT_TRUE(v.take_help_request());
  EXPECT_FALSE(v.take_help_request());
  press(v, 'p');
  EXPECT_TRUE(v.take_screenshot_request());
  EXPECT_FALSE(v.quit_requested());
  v.handle(InputEvent::key_event(27, true));
  EXPECT_TRUE(v.quit_requested());
}

TEST(InputScript, parses_each_command) {
  const auto steps = cg::view::parse_input_script(
      "# comment\nkey m\npress w\nadvance 0.5\nrelease w\ndrag 1 2 30 40\nwheel -2\n"
      "resize 320 200\nscreenshot a.png\nquit\n",
      "s.txt");
  // A drag is: the pointer to its start, a frame, button down, a frame, move, a frame, button up.
  ASSERT_EQ(steps.size(), 2u + 1 + 1 + 1 + 7 + 2 + 1 + 1 + 1);
  EXPECT_EQ(steps[0].event.key, 'm');
  EXPECT_EQ(steps[3].kind, cg::view::ScriptStep::Kind::kAdvance);
  EXPECT_DOUBLE_EQ(steps[3].seconds, 0.5);
  EXPECT_EQ(steps[5].event.type, cg::view::InputEvent::Type::kMouseMove);
  EXPECT_EQ(steps[6].kind, cg::view::ScriptStep::Kind::kAdvance);
  EXPECT_DOUBLE_EQ(steps[6].seconds, 0.0) << "a frame, no scene time";
  EXPECT_TRUE(steps[7].event.down);
  EXPECT_EQ(steps[8].kind, cg::view::ScriptStep::Kind::kAdvance);
  EXPECT_EQ(steps[10].kind, cg::view::ScriptStep::Kind::kAdvance);
  EXPECT_FALSE(steps[11].event.down);
  EXPECT_EQ(steps[15].kind, cg::view::ScriptStep::Kind::kScreenshot);
  EXPECT_EQ(steps[15].path, "a.png");
  EXPECT_EQ(steps[15].line, 9);
}

TEST(InputScript, errors_name_the_line) {
  try {
    cg::view::parse_input_script("key m\nadvance soon\n", "s.txt");
    FAIL() << "no error";
  } catch (const cg::UserError& e) {
    EXPECT_STREQ(e.what(), "s.txt:2: expected a number, got \"soon\"");
  }
  try {
    cg::view::parse_input_script("\n\njump 3\n", "s.txt");
    FAIL() << "no error";
  } catch (const cg::UserError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(std::string(e.what()).find("unknown script command \"jump\""), std::string::npos);
  }
}

}  // namespace

namespace {

TEST(Heading, direction_and_heading_are_inverse_and_pitch_never_passes_the_pole) {
  for (float yaw : {-170.0f, -45.0f, 0.0f, 30.0f, 135.0f})
    for (float pitch : {-80.0f, -10.0f, 0.0f, 45.0f, 88.0f}) {
      const auto h = cg::view::heading_of(cg::view::direction_of({yaw, pitch}));
      EXPECT_NEAR(h.yaw, yaw, 1e-3f);
      EXPECT_NEAR(h.pitch, pitch, 1e-3f);
    }
  EXPECT_NEAR(cg::view::heading_of({0, 0, 1}).yaw, 0.0f, 1e-6f);
  EXPECT_NEAR(cg::view::heading_of({1, 0, 0}).yaw, 90.0f, 1e-4f);
  EXPECT_FLOAT_EQ(cg::view::turned({0, 80}, 0, 30).pitch, cg::view::kMaxPitch);
  EXPECT_FLOAT_EQ(cg::view::heading_of({0, 1, 0}).pitch, cg::view::kMaxPitch);
}

}  // namespace

// The viewer state the panel, picking, follow and live reload rely on.
namespace {

using cg::view::MouseButton;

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

// The scene camera as a file gives it (not framed by the loader).
cg::scene::Camera file_camera() {
  cg::scene::Camera c = scene_camera();
  c.from_file = true;
  return c;
}

TEST(ViewerReload, a_changed_file_camera_replaces_the_scene_camera_and_other_state_stays) {
  Viewer v(file_camera(), cg::render::RenderOptions{}, 0.0, 640, 480);
  v.update(3.0);
  press(v, 'm');
  v.select({2, 1}, "model");
  cg::scene::Camera moved = file_camera();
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
  Viewer v(file_camera(), cg::render::RenderOptions{}, 0.0, 640, 480);
  press(v, 'c');
  v.handle(InputEvent::wheel_event(+1));
  const cg::scene::Camera before = v.camera();
  v.scene_reloaded(file_camera());  // the file's camera did not change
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
