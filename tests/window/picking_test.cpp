// Picking and the follow camera in the real window under Xvfb: a click on the planet selects it
// (and highlights it), in follow the planet stays at the middle of the view while it moves, and
// a click on empty space clears the selection.
#include <cmath>

#include <gtest/gtest.h>

#include "anim/evaluate.hpp"
#include "render/view_setup.hpp"
#include "scene/scene.hpp"
#include "support/missing_tool.hpp"
#include "view/selection.hpp"
#include "window/window_session.hpp"

namespace {

using cg::test::kSceneArea;

class Picking : public cg::test::WindowSession {
 protected:
  // The window pixel at the middle of the scene's planet (group 2, model 0) at time t: the scene's
  // camera over the view beside the panel (600 x 500, its own aspect), offset by the panel.
  std::pair<int, int> planet_pixel(const std::string& scene_path, double t) {
    const auto scene = cg::scene::load_scene(scene_path);
    const auto frame = cg::anim::evaluate(scene, t);
    const auto centre = cg::view::selection_centre(scene, frame, {2, 0});
    EXPECT_TRUE(centre);
    const int width = 900 - cg::test::kPanelWidth;
    const auto view = cg::render::view_from_camera(scene.camera, width, 500);
    const glm::vec4 clip = view.projection * view.view * glm::vec4(centre.value_or(glm::vec3(0)), 1.0f);
    return {cg::test::kPanelWidth + static_cast<int>(std::lround((clip.x / clip.w * 0.5 + 0.5) * width)),
            static_cast<int>(std::lround((0.5 - clip.y / clip.w * 0.5) * 500))};
  }
};

TEST_F(Picking, a_click_selects_the_planet_and_follow_keeps_it_centred_as_it_moves) {
  const std::string scene = copy_window_scene("planets");
  const auto [x, y] = planet_pixel(scene, 0.0);
  ASSERT_GT(x, kSceneArea.x0 + 20) << "the planet starts right of the panel";
  const std::string click = "click " + std::to_string(x) + " " + std::to_string(y) + "\n";
  auto r = run_script(scene, click + "key o\nadvance 1.3\nscreenshot follow1.png\nadvance 0.9\n"
                                     "screenshot follow2.png\nclick 880 20\nadvance 0\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("selected model 0 of group 2 (sphere.3d) " + scene + ":30"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("follow on"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("selection cleared"), std::string::npos) << "the click on empty space: " << r.out;

  // Without follow the planet leaves the middle: the control run.
  r = run_script(scene, click + "advance 1.3\nscreenshot still.png\nquit\n", {}, "still.txt");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // Seen from the same distance and angle, the planet looks the same in both and sits at the
  // middle (its lit, front-facing half's lines: within 3 px of the exact centre).
  const auto c1 = cg::test::highlight_centroid(shot("follow1.png"), kSceneArea);
  const auto c2 = cg::test::highlight_centroid(shot("follow2.png"), kSceneArea);
  EXPECT_GT(c1.count, 100) << "the selected planet is highlighted";
  EXPECT_NEAR(c1.count, c2.count, c1.count / 20);
  EXPECT_NEAR(c1.x, c2.x, 0.5);
  EXPECT_NEAR(c1.y, c2.y, 0.5);
  EXPECT_NEAR(c1.x, cg::test::kViewCentreX, 3.0) << "at the middle of the view, not of the window";
  EXPECT_NEAR(c1.y, cg::test::kViewCentreY, 3.0);
  const auto still = cg::test::highlight_centroid(shot("still.png"), kSceneArea);
  const auto moved_to = planet_pixel(scene, 1.3);
  EXPECT_GT(still.count, 100);
  EXPECT_NEAR(still.x, moved_to.first, 3.0) << "without follow the view stays and the planet moves on";
  EXPECT_NEAR(still.y, moved_to.second, 3.0);
  EXPECT_GT(std::hypot(still.x - cg::test::kViewCentreX, still.y - cg::test::kViewCentreY), 40.0);
  EXPECT_EQ(cg::test::check_golden("window_follow", cg::test::cut(shot("follow2.png"), kSceneArea)), "");
}

TEST_F(Picking, a_click_on_the_sun_selects_the_sun_not_the_planet) {
  const std::string scene = copy_window_scene("planets");
  const auto r = run_script(scene, "click 600 250\nadvance 0\nscreenshot sun.png\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("selected model 0 of group 1 (sphere.3d) " + scene + ":16"), std::string::npos) << r.out;
  const auto c = cg::test::highlight_centroid(shot("sun.png"), kSceneArea);
  EXPECT_GT(c.count, 500);
  EXPECT_NEAR(c.x, cg::test::kViewCentreX, 4.0);
  EXPECT_NEAR(c.y, cg::test::kViewCentreY, 4.0);
}

TEST_F(Picking, a_click_on_the_panel_picks_nothing) {
  const std::string scene = copy_window_scene("planets");
  const auto r = run_script(scene, "click 150 470\nadvance 0\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("selection cleared"), std::string::npos) << "the panel kept the click: " << r.out;
  EXPECT_EQ(r.out.find("selected"), std::string::npos) << r.out;
}

TEST_F(Picking, real_x_clicks_select_through_the_panel_layer) {
  if (!cg::test::have_tool("/usr/bin/xdotool")) CG_SKIP_MISSING("xdotool is not installed (scripts/install-deps.sh)");
  const std::string scene = copy_window_scene("planets");
  // The clock runs in real time here, so click the sun, which stays at the middle.
  const std::string shell =
      std::string("'") + CG_ENGINE_EXE + "' '" + scene + "' & pid=$!; " +
      "w=$(xdotool search --sync --onlyvisible --name scene.xml | head -1) && sleep 0.5 && "
      "xdotool mousemove --window $w 600 250 sleep 0.3 click 1 sleep 0.5 key --window $w q; wait $pid";
  const auto r = under_xvfb({"/bin/sh", "-c", shell});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("selected model 0 of group 1 (sphere.3d) " + scene + ":16"), std::string::npos) << r.out;
}

}  // namespace
