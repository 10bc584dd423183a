#pragma once
// A strip across the top of the 3D view that says how the live reload stands, the panel shown or
// not: red with `file:line: message` while the files on disk do not load, then green `reloaded`
// for kRecoveredSeconds once they load again (and for at least kRecoveredFrames frames, so that
// the notice is drawn however slow the frames are).
//
// Contract: update() once a frame; when it says so, draw() between ImGuiLayer::begin_frame() and
// end_frame() (after the panel, so the strip lies over it where they meet).
#include <string>

#include "view/view_rect.hpp"

namespace cg::ui {

inline constexpr double kRecoveredSeconds = 2.0;
inline constexpr int kRecoveredFrames = 3;

class StatusStrip {
 public:
  // `error`: the reload's error now (empty while the files load); `now`: wall-clock seconds.
  // True when a strip is to be drawn this frame.
  bool update(const std::string& error, double now);
  void draw(const view::ViewRect& view) const;

 private:
  std::string error_;
  double recovered_at_ = -1e300;  // when the last failing reload was followed by a good one
  double now_ = 0.0;
  int recovered_frames_ = 0;  // frames still to show `reloaded` whatever the clock says
};

}  // namespace cg::ui
