// The ImGui panel in the real window under Xvfb, driven by input scripts: it is drawn (and only
// over its own column), u and --no-ui hide it, its controls change the picture, it keeps the
// mouse while the pointer is over it and the keyboard only while a field is typed in.
#include <gtest/gtest.h>

#include "window/window_session.hpp"

namespace {

using cg::test::differing;
using cg::test::kPanelArea;
using cg::test::kSceneArea;

class Panel : public cg::test::WindowSession {};

TEST_F(Panel, is_drawn_by_default_beside_the_view_and_u_or_no_ui_hide_it) {
  const std::string scene = copy_window_scene("planets");
  auto r = run_script(scene, "advance 0\nscreenshot with.png\nkey u\nadvance 0\nscreenshot hidden.png\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("panel off"), std::string::npos) << r.out;
  r = run_script(scene, "advance 0\nscreenshot none.png\nquit\n", {"--no-ui"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // A window of the view's size, without the panel.
  r = run_script(scene, "advance 0\nscreenshot view.png\nquit\n", {"--no-ui", "--size", "600x500"}, "view.txt");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cg::Image with = shot("with.png"), hidden = shot("hidden.png"), none = shot("none.png"), view = shot("view.png");
  ASSERT_EQ(with.width, 900);

  const long panel_pixels = (kPanelArea.x1 - kPanelArea.x0) * (kPanelArea.y1 - kPanelArea.y0);
  EXPECT_GT(differing(with, none, kPanelArea), panel_pixels / 2) << "the panel covers its column";
  EXPECT_EQ(cg::test::golden_diff(cg::test::cut(with, kSceneArea), view).differing_pixels, 0)
      << "beside it, the view shows the scene as a window of the view's size does";
  EXPECT_EQ(cg::test::golden_diff(hidden, none).differing_pixels, 0) << "u hides it completely";
}

TEST_F(Panel, clicking_a_toggle_changes_the_picture_as_its_key_does) {
  const std::string scene = copy_window_scene("planets");
  auto r = run_script(scene, "advance 0\nscreenshot before.png\nclick-panel wireframe\nscreenshot after.png\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_script(scene, "key m\nadvance 0\nscreenshot keyed.png\nquit\n", {"--no-ui", "--size", "600x500"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cg::Image before = shot("before.png"), after = shot("after.png"), keyed = shot("keyed.png");
  EXPECT_GT(differing(before, after, kSceneArea), 2000) << "filled spheres became wireframes";
  EXPECT_EQ(cg::test::golden_diff(cg::test::cut(after, kSceneArea), keyed).differing_pixels, 0)
      << "the checkbox does what the m key does";
  EXPECT_EQ(cg::test::check_golden("window_panel_wireframe", cg::test::cut(after, kSceneArea)), "");
}

TEST_F(Panel, clicking_a_camera_and_dragging_its_fov_reach_the_viewer) {
  const std::string scene = copy_window_scene("planets");
  // The orbit camera without a jump, then the field-of-view slider dragged to its far left (the
  // Time section folded first, so that the View section's camera row is in the window).
  const auto r = run_script(scene,
                            "advance 0\nclick-panel Time\nscreenshot before.png\nclick-panel orbit\nscreenshot orbit.png\n"
                            "click-panel field of view\nscreenshot fov.png\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("camera: orbit"), std::string::npos) << r.out;
  const cg::Image before = shot("before.png"), orbit = shot("orbit.png"), fov = shot("fov.png");
  EXPECT_EQ(differing(before, orbit, kSceneArea), 0) << "taking over with the orbit camera does not jump";
  EXPECT_GT(differing(orbit, fov, kSceneArea), 2000) << "a click in the slider sets the fov there";
}

TEST_F(Panel, keeps_the_wheel_while_the_pointer_is_over_it) {
  const std::string scene = copy_window_scene("planets");
  const auto r = run_script(scene,
                            "move 150 400\nadvance 0\nscreenshot start.png\nwheel 4\nadvance 0\n"
                            "screenshot over_panel.png\nmove 700 250\nadvance 0\nwheel 4\nadvance 0\n"
                            "screenshot over_scene.png\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cg::Image start = shot("start.png"), over_panel = shot("over_panel.png"), over_scene = shot("over_scene.png");
  EXPECT_EQ(differing(start, over_panel, kSceneArea), 0) << "the wheel over the panel does not zoom";
  EXPECT_GT(differing(over_panel, over_scene, kSceneArea), 2000) << "the wheel over the scene zooms";
}

TEST_F(Panel, takes_the_keyboard_only_while_a_field_is_typed_in) {
  const std::string scene = copy_window_scene("planets");
  // Ctrl+click turns the speed slider into a text field: m goes into it (and Esc ends the
  // editing) instead of reaching the viewer; afterwards m toggles the wireframe again.
  const auto r = run_script(scene,
                            "advance 0\npress ctrl\nclick-panel speed\nrelease ctrl\nkey m\nadvance 0\n"
                            "key esc\nadvance 0\nadvance 0\nkey m\nadvance 0\nscreenshot end.png\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto first = r.out.find("wireframe on");
  ASSERT_NE(first, std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("wireframe", first + 1), std::string::npos) << "m toggled once, not twice: " << r.out;
}

TEST_F(Panel, a_script_naming_a_control_that_is_not_shown_fails_with_its_line) {
  const std::string scene = copy_window_scene("planets");
  const auto r = run_script(scene, "advance 0\nclick-panel wireframe\n", {"--no-ui"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("script.txt:2: the panel shows no control \"wireframe\""), std::string::npos) << r.err;
}

}  // namespace
