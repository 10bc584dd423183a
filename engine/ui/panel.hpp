#pragma once
// The viewer's panel: the scene's group tree, time, view switches, lights, statistics, the
// scene's warnings and, while the files on disk do not load, the error. It reads and edits the
// Viewer (and the lights of the Scene) directly, as the keys do; it owns no viewer state.
//
// Where it sits follows view::lay_out_panel (view/view_rect.hpp): a column at the window's left
// edge, resizable by dragging its right edge (the width is kept while the viewer runs, the panel
// hidden or not), with the 3D view beside it; in a window too narrow for both, a strip across the
// top whose `panel` button opens the panel over the view. It is opaque, as tall as the window
// beside it, and scrolls inside itself.
//
// Contract: draw() runs between ImGuiLayer::begin_frame() and end_frame(), once a frame; layout()
// is where the frame's view goes (ask it after draw(), which may change the width).
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "render/frame_stats.hpp"
#include "scene/scene.hpp"
#include "view/frame_times.hpp"
#include "view/selection.hpp"
#include "view/view_rect.hpp"
#include "view/viewer.hpp"

namespace cg::ui {

// What one frame of the panel shows; the references must stay valid during draw().
struct PanelInput {
  view::Viewer& viewer;
  scene::Scene& scene;
  const render::FrameStats& stats;        // the previous frame's drawing
  const view::FrameTimes& frame_times;
  const std::vector<std::string>& warnings;  // the scene's and the renderer's
  const std::string& reload_error;        // empty while the files on disk load
  double cycle = 0.0;                     // view::scene_cycle of the scene
};

class Panel {
 public:
  void draw(PanelInput& in);

  // The window's layout for a window of that size, the panel `shown` or not, at this panel's width.
  view::PanelLayout layout(int window_width, int window_height, bool shown) const;

  // The window pixel at the middle of the control labelled `label` as last drawn ("wireframe",
  // "orbit", "follow selection", a section's name, "group 3", "model 3.0", "light 1"), for
  // input scripts; nullopt when it was not on screen.
  std::optional<std::pair<int, int>> control_centre(const std::string& label) const;

 private:
  // Records where the last item was drawn; `box_at_left`: aim at its box (a checkbox or radio
  // button) rather than its middle; tree rows are aimed at their label, not their arrow.
  void remember(const std::string& label, bool box_at_left = false);
  void sections(PanelInput& in);
  // The narrow window's strip: its button folds and unfolds the panel.
  void strip(const view::PanelLayout& layout);
  void scrub_zoom(PanelInput& in);
  void scene_section(PanelInput& in);
  void group_node(PanelInput& in, int group, const std::vector<std::vector<int>>& children);
  void time_section(PanelInput& in);
  void view_section(PanelInput& in);
  void lights_section(PanelInput& in);
  void stats_section(PanelInput& in);
  void select(PanelInput& in, const view::Selection& selection);

  std::unordered_map<std::string, std::pair<int, int>> controls_;  // this frame's
  std::unordered_map<std::string, std::pair<int, int>> shown_;     // the last finished frame's
  view::Selection shown_selection_;  // a different viewer selection was made elsewhere: reveal it
  bool reveal_ = false;
  std::string tree_file_;  // the scene file, whose places the tree shows by line alone
  int width_ = view::kDefaultPanelWidth;  // the docked column's, as the user dragged it
  bool unfolded_ = false;                 // the narrow window's panel is open over the view
  double scrub_span_ = 0.0;               // the time scrubber's span in seconds; 0: the whole cycle
};

}  // namespace cg::ui
