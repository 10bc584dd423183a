// The panel beside the 3D view in the real window under Xvfb: the view is laid out in the part
// of the window the panel leaves (a sphere at the scene's centre is seen whole, at the view's
// middle, with the panel shown), the panel folds to a strip in narrow windows and its last
// section can be scrolled to and clicked there, its edge drags wider, and a failed reload shows
// a red strip across the view with the panel hidden.
#include <gtest/gtest.h>

#include "window/window_session.hpp"

namespace {

using cg::test::Area;

// The magenta sphere's pixels (centred_sphere.xml draws it unlit, 255 0 255).
struct Blob {
  long count = 0;
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  double cx = 0, cy = 0;
};

Blob magenta(const cg::Image& image) {
  Blob b;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 4];
      if (!(p[0] > 200 && p[1] < 60 && p[2] > 200)) continue;
      ++b.count, b.cx += x, b.cy += y;
      b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y), b.x1 = std::max(b.x1, x), b.y1 = std::max(b.y1, y);
    }
  if (b.count) b.cx /= b.count, b.cy /= b.count;
  return b;
}

// Pixels of `area` that are not the black background.
long drawn(const cg::Image& image, const Area& a) {
  long n = 0;
  for (int y = a.y0; y < a.y1; ++y)
    for (int x = a.x0; x < a.x1; ++x) {
      const std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 4];
      n += p[0] + p[1] + p[2] > 30;
    }
  return n;
}

struct WindowCase {
  int width, height;
  Area view;  // where the view must be: beside the docked panel, or below the folded strip
  Area panel;
};

void PrintTo(const WindowCase& c, std::ostream* os) { *os << c.width << "x" << c.height; }

class SphereSeenWhole : public cg::test::WindowSession, public ::testing::WithParamInterface<WindowCase> {};

TEST_P(SphereSeenWhole, with_the_panel_shown) {
  const WindowCase c = GetParam();
  const std::string scene = copy_window_scene("centred_sphere");
  const std::string size = std::to_string(c.width) + "x" + std::to_string(c.height);
  const auto r = run_script(scene, "advance 0\nscreenshot shown.png\nquit\n", {"--size", size});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cg::Image shown = shot("shown.png");
  ASSERT_EQ(shown.width, c.width);
  EXPECT_GT(drawn(shown, c.panel), (c.panel.x1 - c.panel.x0) * (c.panel.y1 - c.panel.y0) / 2) << "the panel is there";

  const Blob b = magenta(shown);
  ASSERT_GT(b.count, 1000) << "the sphere is drawn";
  // Whole: a round disc, inside the view and off its edges, centred in it.
  EXPECT_GT(b.x0, c.view.x0 + 2);
  EXPECT_LT(b.x1, c.view.x1 - 3);
  EXPECT_GT(b.y0, c.view.y0 + 2);
  EXPECT_LT(b.y1, c.view.y1 - 3);
  const double w = b.x1 - b.x0 + 1, h = b.y1 - b.y0 + 1;
  EXPECT_NEAR(w, h, 2.0) << "round, not cut by the panel";
  EXPECT_NEAR(static_cast<double>(b.count), 3.14159 / 4 * w * h, 0.04 * w * h) << "a full disc";
  EXPECT_NEAR(b.cx, (c.view.x0 + c.view.x1 - 1) / 2.0, 1.5) << "at the view's middle";
  EXPECT_NEAR(b.cy, (c.view.y0 + c.view.y1 - 1) / 2.0, 1.5);
  // The scene camera keeps its vertical field of view over the view: the sphere spans the same
  // share of the view's height as in a window of the view's own size without the panel.
  const std::string bare = std::to_string(c.view.x1 - c.view.x0) + "x" + std::to_string(c.view.y1 - c.view.y0);
  const auto alone = run_script(scene, "advance 0\nscreenshot alone.png\nquit\n", {"--size", bare, "--no-ui"}, "alone.txt");
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  const cg::Image same = shot("alone.png");
  EXPECT_EQ(cg::test::golden_diff(cg::test::cut(shown, c.view), same).differing_pixels, 0)
      << "the view shows what a window of its size shows";
}

INSTANTIATE_TEST_SUITE_P(
    Windows, SphereSeenWhole,
    ::testing::Values(WindowCase{512, 512, {0, 24, 512, 512}, {0, 0, 512, 24}},  // narrow: the folded strip
                      WindowCase{640, 480, {300, 0, 640, 480}, {0, 0, 300, 480}}),  // the docked column
    [](const auto& info) { return std::to_string(info.param.width) + "x" + std::to_string(info.param.height); });

class PanelLayout : public cg::test::WindowSession {};

TEST_F(PanelLayout, the_last_section_is_reachable_at_480x360) {
  const std::string scene = copy_window_scene("planets");
  // Folded at this width: open it from its strip, scroll to the bottom, open Load warnings.
  const auto r = run_script(scene,
                            "advance 0\nclick-panel panel\nmove 100 200\nadvance 0\nwheel -40\nadvance 0\n"
                            "advance 0\nclick-panel Load warnings\nadvance 0\nscreenshot bottom.png\nquit\n",
                            {"--size", "480x360"});
  ASSERT_EQ(r.exit_code, 0) << "Load warnings was on screen to click: " << r.err;
  const cg::Image bottom = shot("bottom.png");
  EXPECT_EQ(bottom.width, 480);
  EXPECT_EQ(bottom.height, 360);
}

TEST_F(PanelLayout, its_last_section_is_off_screen_before_scrolling) {
  const std::string scene = copy_window_scene("planets");
  const auto r = run_script(scene, "advance 0\nclick-panel panel\nadvance 0\nclick-panel Load warnings\nquit\n",
                            {"--size", "480x360"});
  EXPECT_EQ(r.exit_code, 1) << "the panel is taller than the window and scrolls: " << r.err;
  EXPECT_NE(r.err.find("script.txt:4: the panel shows no control \"Load warnings\""), std::string::npos) << r.err;
}

TEST_F(PanelLayout, dragging_the_panel_edge_widens_it_and_narrows_the_view) {
  const std::string scene = copy_window_scene("planets");
  // The column's right edge is at x 300; dragged 100 px right, then the panel hidden and shown,
  // and the window made narrower and wide again: the width stays.
  const auto r = run_script(scene,
                            "advance 0\nmove 300 250\nadvance 0\ndrag 300 250 400 250\nadvance 0\nadvance 0\n"
                            "screenshot wide.png\nkey u\nadvance 0\nkey u\nadvance 0\nadvance 0\n"
                            "screenshot again.png\nresize 620 500\nadvance 0\nadvance 0\nresize 900 500\n"
                            "advance 0\nadvance 0\nscreenshot regrown.png\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cg::Image wide = shot("wide.png"), again = shot("again.png");
  // The view is now the 500 pixels right of x 400: what a 500 x 500 window shows.
  const auto alone = run_script(scene, "advance 0\nscreenshot alone.png\nquit\n", {"--no-ui", "--size", "500x500"}, "alone.txt");
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  EXPECT_EQ(cg::test::golden_diff(cg::test::cut(wide, {400, 0, 900, 500}), shot("alone.png")).differing_pixels, 0)
      << "the panel's edge moved 100 pixels right and the view with it";
  EXPECT_EQ(cg::test::golden_diff(wide, again).differing_pixels, 0) << "hidden and shown again, the width is kept";
  EXPECT_EQ(cg::test::golden_diff(wide, shot("regrown.png")).differing_pixels, 0)
      << "a window too small for it clamps the width for a while; grown again, the user's width is back";
}

TEST_F(PanelLayout, the_p_key_saves_the_view_alone) {
  const std::string scene = copy_window_scene("planets");
  const auto r = run_script(scene, "advance 0\nkey p\nadvance 0\nscreenshot window.png\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote screenshot-000.png (the 3D view, 600x500; t=0 s)"), std::string::npos) << r.out;
  const cg::Image view = shot("screenshot-000.png"), window = shot("window.png");
  ASSERT_EQ(view.width, 600);
  EXPECT_EQ(cg::test::golden_diff(view, cg::test::cut(window, cg::test::kSceneArea)).differing_pixels, 0)
      << "the view's pixels, not the panel's";
}

long strip_red(const cg::Image& image, const Area& a) {
  long n = 0;
  for (int y = a.y0; y < a.y1; ++y)
    for (int x = a.x0; x < a.x1; ++x) {
      const std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 4];
      n += p[0] > 150 && p[0] < 200 && p[1] < 40 && p[2] < 40;  // ui::StatusStrip's failed colour
    }
  return n;
}

TEST_F(PanelLayout, a_failed_reload_shows_a_red_strip_across_the_view_with_the_panel_hidden) {
  const std::string scene = copy_window_scene("planets");
  const std::string good = cg::test::read_text(scene);
  std::string broken = good;
  broken.replace(broken.find("type=\"directional\""), 18, "type=\"laser\"");
  cg::test::write_text(folder_ + "/broken.xml", broken);
  cg::test::write_text(folder_ + "/script.txt",
                       "advance 0\nscreenshot good.png\nwait-reload 20\nadvance 0\nscreenshot broken.png\nquit\n");
  const auto r = under_xvfb({"/bin/sh", "-c",
                             std::string("'") + CG_ENGINE_EXE + "' scene.xml --no-ui --script script.txt & pid=$!; " +
                                 "n=0; while [ ! -f good.png ] && [ $n -lt 600 ]; do sleep 0.05; n=$((n+1)); done; " +
                                 "cp broken.xml .scene.xml.new && mv .scene.xml.new scene.xml; wait $pid"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cg::Image good_shot = shot("good.png"), broken_shot = shot("broken.png");
  const Area top{0, 0, 900, 20}, below{0, 40, 900, 500};
  EXPECT_LT(strip_red(good_shot, top), 10);
  EXPECT_GT(strip_red(broken_shot, top), 900 * 10) << "a red strip across the view's top";
  EXPECT_EQ(cg::test::differing(good_shot, broken_shot, below), 0) << "the last good scene below it";
}

TEST_F(PanelLayout, the_scrubber_zooms_to_the_selections_period_and_steps_one_second) {
  std::string text = cg::test::read_text(copy_window_scene("planets"));
  // The sun turns every 3 s: the scene's cycle is 24 s, the planet's period 8 s.
  const std::string sun = "<model file=\"sphere.3d\"><color><diffuse R=\"220\"";
  text.replace(text.find("<models>\n                " + sun), 0, "<transform><rotate time=\"3\" x=\"0\" y=\"1\" z=\"0\" /></transform>\n");
  cg::test::write_text(folder_ + "/scene.xml", text);
  auto r = run_script("scene.xml",
                      "advance 0\nclick-panel group 2\nclick-panel selection's period\nclick-panel zoom in\n"
                      "click-panel zoom in\nclick-panel +1 s\nadvance 0\nscreenshot stepped.png\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("scrubber: 0 .. 8 s (the selection's period)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("scrubber: 0 .. 2 s (zoomed in)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("scrubber: 0 .. 0.5 s (zoomed in)"), std::string::npos) << r.out;
  // One second later by the clock, the same selection: the same view.
  r = run_script("scene.xml", "advance 0\nclick-panel group 2\nadvance 1\nscreenshot later.png\nquit\n", {}, "later.txt");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(cg::test::differing(shot("stepped.png"), shot("later.png"), cg::test::kSceneArea), 0)
      << "+1 s moved the scene one second on";
  r = run_script("scene.xml", "advance 0\nclick-panel group 2\nadvance 0\nscreenshot start.png\nquit\n", {}, "start.txt");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(cg::test::differing(shot("start.png"), shot("later.png"), cg::test::kSceneArea), 200) << "and one second shows";
}

}  // namespace
