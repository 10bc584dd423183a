#pragma once
// Where the 3D view and the panel sit in the window. The view is laid out in the part of the
// window the panel leaves, so nothing of the scene is ever drawn behind the panel; the scene's
// camera keeps its (vertical) field of view over the view's own aspect. Pure arithmetic, no GL,
// no ImGui: the window, picking and screenshots all ask the same layout.
//
// Rules (window pixels, top-left origin):
//  - panel hidden: the view is the whole window;
//  - a window at least kDockMinWindowWidth wide: the panel is a column at the left edge, of the
//    user's width (dragged at its right edge) clamped to [kMinPanelWidth, window - kMinViewWidth],
//    and the view is the rest of the window beside it;
//  - a narrower window: the panel folds to a strip kStripHeight tall across the window's top, and
//    the view is the rest below it; opening the strip shows the panel over the view (opaque), until
//    it is folded again.
namespace cg::view {

inline constexpr int kDockMinWindowWidth = 600;
inline constexpr int kMinPanelWidth = 220;
inline constexpr int kMinViewWidth = 280;
inline constexpr int kDefaultPanelWidth = 300;
inline constexpr int kStripHeight = 24;

// A rectangle of window pixels: [x, x + width) x [y, y + height); width, height >= 1.
struct ViewRect {
  int x = 0, y = 0, width = 1, height = 1;

  bool contains(int px, int py) const { return px >= x && py >= y && px < x + width && py < y + height; }
  bool operator==(const ViewRect&) const = default;
};

enum class PanelMode { kHidden, kDocked, kFolded };

struct PanelLayout {
  PanelMode mode = PanelMode::kHidden;
  ViewRect view;        // where the scene is drawn
  ViewRect panel;       // docked: the column; folded: the strip (the open panel hangs below it)
  int panel_width = 0;  // docked: the column's width; folded: the open panel's width
};

// The layout of a window_width x window_height window (each taken as at least 1) when the panel
// is `shown`, at the user's `panel_width`.
PanelLayout lay_out_panel(int window_width, int window_height, bool shown, int panel_width);

// The largest panel width the docked layout allows in a window this wide (kMinPanelWidth at least).
int max_panel_width(int window_width);

}  // namespace cg::view
