#include "ui/status_strip.hpp"

#include <imgui.h>

namespace cg::ui {

namespace {
const ImVec4 kFailedColour(0.70f, 0.08f, 0.06f, 1.0f);
const ImVec4 kRecoveredColour(0.10f, 0.45f, 0.15f, 1.0f);
}  // namespace

bool StatusStrip::update(const std::string& error, double now) {
  if (!error_.empty() && error.empty()) recovered_at_ = now, recovered_frames_ = kRecoveredFrames;
  error_ = error;
  now_ = now;
  const bool recovered = recovered_frames_ > 0 || now_ - recovered_at_ < kRecoveredSeconds;
  if (recovered_frames_ > 0) --recovered_frames_;
  return !error_.empty() || recovered;
}

void StatusStrip::draw(const view::ViewRect& view) const {
  const bool failed = !error_.empty();
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(view.x), static_cast<float>(view.y)), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(view.width), 0.0f), ImGuiCond_Always);  // as tall as its text
  ImGui::PushStyleColor(ImGuiCol_WindowBg, failed ? kFailedColour : kRecoveredColour);
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 1.0f, 1.0f, 1.0f));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6.0f, 3.0f));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1.0f, 1.0f));  // as tall as its text, not 32 px
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                 ImGuiWindowFlags_NoNav;
  ImGui::Begin("##reload status", nullptr, flags);
  if (failed) ImGui::TextWrapped("%s", error_.c_str());
  else ImGui::TextUnformatted("reloaded");
  ImGui::End();
  ImGui::PopStyleVar(3);
  ImGui::PopStyleColor(2);
}

}  // namespace cg::ui
