#include "ui/panel_flow.hpp"

#include <imgui.h>

namespace cg::ui {

void same_line_if_fits(float width) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (ImGui::GetItemRectMax().x + style.ItemSpacing.x + width <= right) ImGui::SameLine();
}

float toggle_width(const char* label) {
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
         ImGui::CalcTextSize(label, nullptr, true).x;
}

float button_width(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + ImGui::GetStyle().FramePadding.x * 2.0f;
}

std::string short_place(const SourcePos& where) {
  const auto slash = where.file.find_last_of('/');
  SourcePos shown{slash == std::string::npos ? where.file : where.file.substr(slash + 1), where.line};
  return shown.str();
}

void place_after(const SourcePos& where) {
  const std::string text = short_place(where);
  same_line_if_fits(ImGui::CalcTextSize(text.c_str()).x);
  ImGui::TextDisabled("%s", text.c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", where.str().c_str());
}

std::string fitted(const std::string& text, float width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
  const float dots = ImGui::CalcTextSize("...").x;
  // The longest start that fits with the dots: text widths grow with length, so bisect.
  std::size_t lo = 0, hi = text.size();
  while (lo < hi) {
    const std::size_t mid = (lo + hi + 1) / 2;
    if (ImGui::CalcTextSize(text.c_str(), text.c_str() + mid).x + dots <= width) lo = mid;
    else hi = mid - 1;
  }
  while (lo > 0 && (static_cast<unsigned char>(text[lo]) & 0xC0) == 0x80) --lo;  // not inside a character
  return text.substr(0, lo) + "...";
}

void whole_text_on_hover(const std::string& text, float needed, float avail) {
  if (needed > avail && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text.c_str());
}

void help_tooltip(const view::Command& command) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", view::plain_help(command).c_str());
}

}  // namespace cg::ui
