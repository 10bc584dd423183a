// Where the view and the panel go in the window, and the time scrubber's zoom: pure arithmetic.
#include <gtest/gtest.h>

#include "view/time_window.hpp"
#include "view/view_rect.hpp"

namespace {

using cg::view::lay_out_panel;
using cg::view::PanelMode;
using cg::view::ViewRect;

TEST(PanelLayout, hidden_the_view_is_the_whole_window) {
  const auto l = lay_out_panel(900, 500, false, 300);
  EXPECT_EQ(l.mode, PanelMode::kHidden);
  EXPECT_EQ(l.view, (ViewRect{0, 0, 900, 500}));
}

TEST(PanelLayout, docked_the_view_sits_beside_the_column) {
  const auto l = lay_out_panel(900, 500, true, 300);
  EXPECT_EQ(l.mode, PanelMode::kDocked);
  EXPECT_EQ(l.panel, (ViewRect{0, 0, 300, 500}));
  EXPECT_EQ(l.view, (ViewRect{300, 0, 600, 500}));
}

TEST(PanelLayout, the_column_width_is_clamped_so_the_view_keeps_its_minimum) {
  EXPECT_EQ(lay_out_panel(900, 500, true, 10).panel_width, cg::view::kMinPanelWidth);
  EXPECT_EQ(lay_out_panel(900, 500, true, 5000).view.width, cg::view::kMinViewWidth);
  EXPECT_EQ(lay_out_panel(640, 480, true, 300).view, (ViewRect{300, 0, 340, 480}));
  EXPECT_EQ(lay_out_panel(600, 480, true, 400).view, (ViewRect{320, 0, 280, 480}));
}

TEST(PanelLayout, a_narrow_window_folds_the_panel_to_a_strip_above_the_view) {
  const auto l = lay_out_panel(512, 512, true, 300);
  EXPECT_EQ(l.mode, PanelMode::kFolded);
  EXPECT_EQ(l.panel, (ViewRect{0, 0, 512, cg::view::kStripHeight}));
  EXPECT_EQ(l.view, (ViewRect{0, cg::view::kStripHeight, 512, 512 - cg::view::kStripHeight}));
  EXPECT_EQ(lay_out_panel(599, 400, true, 300).mode, PanelMode::kFolded);
  EXPECT_EQ(lay_out_panel(480, 360, true, 900).panel_width, 480) << "the open panel fits the window";
}

TEST(PanelLayout, degenerate_windows_still_give_a_view) {
  for (int w : {0, 1, 2}) {
    for (int h : {0, 1, 2}) {
      const auto l = lay_out_panel(w, h, true, 300);
      EXPECT_GE(l.view.width, 1);
      EXPECT_GE(l.view.height, 1);
      EXPECT_LE(l.view.y + l.view.height, std::max(h, 1));
    }
  }
}

TEST(ViewRect, contains_is_half_open) {
  const ViewRect r{300, 0, 600, 500};
  EXPECT_TRUE(r.contains(300, 0));
  EXPECT_TRUE(r.contains(899, 499));
  EXPECT_FALSE(r.contains(299, 10));
  EXPECT_FALSE(r.contains(900, 10));
}

TEST(TimeSpan, spans_tile_time_from_zero) {
  EXPECT_DOUBLE_EQ(cg::view::span_holding(13.0, 8.0).start, 8.0);
  EXPECT_DOUBLE_EQ(cg::view::span_holding(16.0, 8.0).start, 16.0) << "a cycle's end starts the next lap";
  EXPECT_DOUBLE_EQ(cg::view::span_holding(-1.0, 8.0).start, -8.0);
  EXPECT_DOUBLE_EQ(cg::view::span_holding(5.3, 0.5).start, 5.0);
}

TEST(TimeSpan, zoom_steps_stay_within_their_bounds) {
  EXPECT_DOUBLE_EQ(cg::view::zoomed_in(8.0), 2.0);
  EXPECT_DOUBLE_EQ(cg::view::zoomed_in(0.5), cg::view::kMinScrubSpan);
  EXPECT_DOUBLE_EQ(cg::view::zoomed_out(2.0, 24.0), 8.0);
  EXPECT_DOUBLE_EQ(cg::view::zoomed_out(8.0, 24.0), 24.0);
}

TEST(TimeSpan, the_selections_period_is_the_nearest_timed_transform_above_it) {
  cg::scene::Scene s;
  cg::scene::Group root, moving, child;
  cg::scene::Transform spin;
  spin.op = cg::scene::TimedRotate{10.0, {0, 1, 0}};
  moving.parent = 0;
  moving.transforms.push_back(spin);
  child.parent = 1;
  child.models.push_back({});
  s.groups = {root, moving, child};
  EXPECT_DOUBLE_EQ(cg::view::selection_period(s, {2, 0}), 10.0) << "from its parent";
  EXPECT_DOUBLE_EQ(cg::view::selection_period(s, {1, -1}), 10.0);
  EXPECT_DOUBLE_EQ(cg::view::selection_period(s, {0, -1}), 0.0) << "nothing moves the root";
  EXPECT_DOUBLE_EQ(cg::view::selection_period(s, {}), 0.0);
  s.groups[1].transforms[0].op = cg::scene::TimedRotate{-4.0, {0, 1, 0}};
  EXPECT_DOUBLE_EQ(cg::view::selection_period(s, {2, 0}), 4.0) << "a period run backwards is as long";
}

}  // namespace
