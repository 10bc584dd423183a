#pragma once
// Small layout helpers that keep the panel's text whole at any width: items go on the same line
// only when they fit, and text that has to be cut shows its whole on hover.
//
// Contract: call between ImGui::Begin() and End() of the panel's window.
#include <string>

#include "cg/error.hpp"
#include "view/commands.hpp"

namespace cg::ui {

// SameLine() when an item `width` pixels wide still fits right of the last one; else a new line.
void same_line_if_fits(float width);
// The width a checkbox or radio button labelled `label` takes.
float toggle_width(const char* label);
// The width a (small) button labelled `label` takes.
float button_width(const char* label);
// "solar.xml:35": the place without its folders.
std::string short_place(const SourcePos& where);
// The place, dimmed, as the next item on the line (or the next line when it does not fit); the
// full place on hover.
void place_after(const SourcePos& where);
// `text` as it fits in `width` pixels: whole, or its longest start (cut at a UTF-8 character)
// followed by "...".
std::string fitted(const std::string& text, float width);
// After an item that showed `text`, needing `needed` pixels where it had `avail`:
// the whole text as a tooltip on hover when it did not fit.
void whole_text_on_hover(const std::string& text, float needed, float avail);
// The command's help line (view/commands.hpp) as the tooltip of the control just drawn.
void help_tooltip(const view::Command& command);

}  // namespace cg::ui
