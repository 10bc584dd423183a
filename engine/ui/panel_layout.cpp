// The panel's window: where it sits (view::lay_out_panel), its width as the user drags it, and
// the narrow window's strip. The sections themselves are in panel.cpp.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/panel.hpp"
#include "view/commands.hpp"

namespace cg::ui {

namespace {

// "Viewer (u hides this panel)", with the panel command's key (view/commands.hpp).
const std::string& title() {
  static const std::string text = "Viewer (" + view::key_label(view::Action::kPanel) + " hides this panel)";
  return text;
}
// Placed and sized by the layout every frame; never moved, collapsed or saved by ImGui, and never
// raised over the status strip.
constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                         ImGuiWindowFlags_NoSavedSettings |
                                         ImGuiWindowFlags_NoBringToFrontOnFocus;

}  // namespace

view::PanelLayout Panel::layout(int window_width, int window_height, bool shown) const {
  return view::lay_out_panel(window_width, window_height, shown, width_);
}

void Panel::strip(const view::PanelLayout& layout) {
  const view::ViewRect& r = layout.panel;
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(r.x), static_cast<float>(r.y)), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(r.width), static_cast<float>(r.height)), ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(4.0f, 4.0f));
  ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(4.0f, 1.0f));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1.0f, 1.0f));  // exactly the strip, not ImGui's 32 px
  ImGui::Begin("##strip", nullptr, kPanelFlags | ImGuiWindowFlags_NoDecoration);
  if (ImGui::SmallButton(unfolded_ ? "panel <<" : "panel >>")) unfolded_ = !unfolded_;
  remember("panel");
  ImGui::SameLine();
  if (unfolded_) {
    ImGui::TextDisabled("(fold it to see the whole view)");
  } else {
    ImGui::TextDisabled("(the window is narrow: %s hides it)", view::key_label(view::Action::kPanel).c_str());
  }
  ImGui::End();
  ImGui::PopStyleVar(3);
}

void Panel::draw(PanelInput& in) {
  controls_.clear();
  if (!(in.viewer.selection() == shown_selection_)) {
    shown_selection_ = in.viewer.selection();
    reveal_ = !shown_selection_.empty();
  }
  const ImGuiIO& io = ImGui::GetIO();
  const int window_width = static_cast<int>(io.DisplaySize.x), window_height = static_cast<int>(io.DisplaySize.y);
  const view::PanelLayout at = layout(window_width, window_height, true);
  bool open = true;
  if (at.mode == view::PanelMode::kDocked) {
    const auto h = static_cast<float>(window_height);
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(static_cast<float>(at.panel_width), h), ImGuiCond_Always);
    // Only the width can be dragged, within what leaves the view its minimum.
    ImGui::SetNextWindowSizeConstraints(ImVec2(static_cast<float>(view::kMinPanelWidth), h),
                                        ImVec2(static_cast<float>(view::max_panel_width(window_width)), h));
    const bool visible = ImGui::Begin(title().c_str(), &open, kPanelFlags);
    // A width other than the one set is the user's drag this frame; a width only clamped by a
    // small window is not stored, so the user's comes back when the window grows again.
    const int now = static_cast<int>(std::lround(ImGui::GetWindowWidth()));
    if (now != at.panel_width) width_ = now;
    if (visible) sections(in);
    ImGui::End();
  } else {
    strip(at);
    if (unfolded_) {
      const view::ViewRect& below = at.view;
      ImGui::SetNextWindowPos(ImVec2(0.0f, static_cast<float>(below.y)), ImGuiCond_Always);
      ImGui::SetNextWindowSize(ImVec2(static_cast<float>(at.panel_width), static_cast<float>(below.height)),
                               ImGuiCond_Always);
      if (ImGui::Begin(title().c_str(), &open, kPanelFlags | ImGuiWindowFlags_NoResize)) sections(in);
      ImGui::End();
    }
  }
  if (!open) {
    in.viewer.set_panel_visible(false);
    std::printf("panel off (%s shows it again)\n", view::key_label(view::Action::kPanel).c_str());
  }
  shown_ = controls_;
  reveal_ = false;
}

}  // namespace cg::ui
