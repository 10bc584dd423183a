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
  press(v, 'u');
  EXPECT_NE(v.options().frustum_culling, before.frustum_culling);
  for (char k : {'m', 'x', 'k', 'b', 'l', 't', 'u'}) press(v, k);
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

TEST(Viewer, binding_text_names_every_binding) {
  const std::string text = cg::view::key_bindings_text();
  for (const auto& b : cg::view::key_bindings()) EXPECT_NE(text.find(b.action), std::string::npos) << b.keys;
}

TEST(InputScript, parses_each_command) {
  const auto steps = cg::view::parse_input_script(
      "# comment\nkey m\npress w\nadvance 0.5\nrelease w\ndrag 1 2 30 40\nwheel -2\n"
      "resize 320 200\nscreenshot a.png\nquit\n",
      "s.txt");
  ASSERT_EQ(steps.size(), 2u + 1 + 1 + 1 + 3 + 2 + 1 + 1 + 1);
  EXPECT_EQ(steps[0].event.key, 'm');
  EXPECT_EQ(steps[3].kind, cg::view::ScriptStep::Kind::kAdvance);
  EXPECT_DOUBLE_EQ(steps[3].seconds, 0.5);
  EXPECT_EQ(steps[11].kind, cg::view::ScriptStep::Kind::kScreenshot);
  EXPECT_EQ(steps[11].path, "a.png");
  EXPECT_EQ(steps[11].line, 9);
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
