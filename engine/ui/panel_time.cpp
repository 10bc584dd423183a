// The panel's Time section: play, direction, speed, and the scrubber over a span of scene time
// (the whole cycle, or zoomed: to the selection's period, or in and out), with steps of one
// frame and one second.
#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "ui/panel.hpp"
#include "ui/panel_flow.hpp"
#include "view/commands.hpp"
#include "view/time_window.hpp"

namespace cg::ui {

namespace {

// Says on stdout what the scrubber now spans (scripts and users see the zoom's effect).
void say_span(const view::TimeSpan& span, const char* what) {
  std::printf("scrubber: %g .. %g s (%s)\n", span.start, span.start + span.length, what);
}

}  // namespace

void Panel::scrub_zoom(PanelInput& in) {
  const double t = in.viewer.clock().time();
  const double span = scrub_span_ > 0.0 ? scrub_span_ : in.cycle;
  const double period = view::selection_period(in.scene, in.viewer.selection());
  const bool whole = scrub_span_ <= 0.0;

  ImGui::BeginDisabled(whole);
  if (ImGui::SmallButton("whole cycle")) {
    scrub_span_ = 0.0;
    say_span(view::span_holding(t, in.cycle), "the whole cycle");
  }
  ImGui::EndDisabled();
  remember("whole cycle");
  char label[64];
  std::snprintf(label, sizeof label, "selection's period (%g s)###selection's period", period);
  same_line_if_fits(button_width(label));
  ImGui::BeginDisabled(period <= 0.0);
  if (ImGui::SmallButton(period > 0.0 ? label : "selection's period###selection's period")) {
    scrub_span_ = period;
    say_span(view::span_holding(t, period), "the selection's period");
  }
  ImGui::EndDisabled();
  remember("selection's period");
  same_line_if_fits(button_width("zoom in"));
  ImGui::BeginDisabled(span <= view::kMinScrubSpan);
  if (ImGui::SmallButton("zoom in")) {
    scrub_span_ = view::zoomed_in(span);
    say_span(view::span_holding(t, scrub_span_), "zoomed in");
  }
  ImGui::EndDisabled();
  remember("zoom in");
  same_line_if_fits(button_width("zoom out"));
  ImGui::BeginDisabled(whole);
  if (ImGui::SmallButton("zoom out")) {
    scrub_span_ = view::zoomed_out(span, in.cycle);
    if (scrub_span_ >= in.cycle) scrub_span_ = 0.0;
    say_span(view::span_holding(t, scrub_span_ > 0.0 ? scrub_span_ : in.cycle), "zoomed out");
  }
  ImGui::EndDisabled();
  remember("zoom out");
}

void Panel::time_section(PanelInput& in) {
  const bool open = ImGui::CollapsingHeader("Time", ImGuiTreeNodeFlags_DefaultOpen);
  remember("Time");
  if (!open) return;
  view::SceneClock& clock = in.viewer.clock();
  bool playing = !clock.paused();
  const view::Command& pause = view::command_for(view::Action::kPause);
  if (ImGui::Checkbox(view::panel_label(pause).c_str(), &playing)) clock.set_paused(!playing);
  help_tooltip(pause);
  remember(pause.name, true);
  const view::Command& reverse = view::command_for(view::Action::kReverse);
  same_line_if_fits(toggle_width("forwards"));
  if (ImGui::RadioButton("forwards", !clock.reversed())) clock.set_reversed(false);
  help_tooltip(reverse);
  remember("forwards", true);
  const std::string backwards = view::panel_label(reverse);
  same_line_if_fits(toggle_width(backwards.c_str()));
  if (ImGui::RadioButton(backwards.c_str(), clock.reversed())) clock.set_reversed(true);
  help_tooltip(reverse);
  remember(reverse.name, true);
  int exponent = static_cast<int>(std::lround(std::log2(clock.speed())));
  char speed[32];
  std::snprintf(speed, sizeof speed, "x%g", clock.speed());
  const view::Command& speed_command = view::command_for(view::Action::kFaster);
  const std::string speed_label = std::string(speed_command.name) + " (" + view::key_label(view::Action::kFaster) +
                                  " " + view::key_label(view::Action::kSlower) + ")";
  if (ImGui::SliderInt(speed_label.c_str(), &exponent, -6, 6, speed)) clock.set_speed(std::ldexp(1.0, exponent));
  help_tooltip(speed_command);
  remember(speed_command.name);

  const double t = clock.time();
  if (in.cycle > 0.0) {
    if (scrub_span_ > in.cycle) scrub_span_ = 0.0;  // a reload shortened the cycle
    const double length = scrub_span_ > 0.0 ? scrub_span_ : in.cycle;
    const view::TimeSpan span = view::span_holding(t, length);
    float phase = static_cast<float>(t - span.start);
    const char* format = length < 10.0 ? "%.3f s" : "%.2f s";
    if (ImGui::SliderFloat(scrub_span_ > 0.0 ? "in span###scrub" : "in cycle###scrub", &phase, 0.0f,
                           static_cast<float>(length), format))
      clock.set_time(span.start + phase);
    remember("in cycle");
    const float pixels = std::max(1.0f, ImGui::GetItemRectSize().x - ImGui::GetStyle().GrabMinSize);
    ImGui::TextWrapped("span %g .. %g s, %.3g s a pixel (cycle %g s)", span.start, span.start + length,
                       length / pixels, in.cycle);
    scrub_zoom(in);
  }
  struct Step {
    const char* label;
    double seconds;
  };
  const Step steps[] = {{"-1 s", -1.0}, {"-1 frame", -view::kFrameStep}, {"+1 frame", view::kFrameStep}, {"+1 s", 1.0}};
  bool first = true;
  for (const Step& step : steps) {
    if (!first) same_line_if_fits(button_width(step.label));
    first = false;
    if (ImGui::SmallButton(step.label)) clock.set_time(clock.time() + step.seconds);
    remember(step.label);
  }
  char now[64];
  std::snprintf(now, sizeof now, in.cycle > 0.0 ? "t = %.3f s" : "t = %.3f s (nothing moves)", clock.time());
  ImGui::TextUnformatted(now);
  same_line_if_fits(button_width("t = 0"));
  if (ImGui::SmallButton("t = 0")) clock.set_time(0.0);
  remember("t = 0");
}

}  // namespace cg::ui
