#include "view/view_rect.hpp"

#include <algorithm>

namespace cg::view {

int max_panel_width(int window_width) { return std::max(kMinPanelWidth, window_width - kMinViewWidth); }

PanelLayout lay_out_panel(int window_width, int window_height, bool shown, int panel_width) {
  const int w = std::max(window_width, 1), h = std::max(window_height, 1);
  PanelLayout layout;
  layout.view = {0, 0, w, h};
  if (!shown) return layout;
  if (w >= kDockMinWindowWidth) {
    const int column = std::clamp(panel_width, kMinPanelWidth, max_panel_width(w));
    layout.mode = PanelMode::kDocked;
    layout.panel_width = column;
    layout.panel = {0, 0, column, h};
    layout.view = {column, 0, w - column, h};
    return layout;
  }
  const int strip = std::min(kStripHeight, h - 1);
  layout.mode = PanelMode::kFolded;
  layout.panel_width = std::clamp(panel_width, 1, w);
  layout.panel = {0, 0, w, std::max(strip, 1)};
  layout.view = {0, strip, w, std::max(h - strip, 1)};
  return layout;
}

}  // namespace cg::view
