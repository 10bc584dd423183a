#include "ui/panel.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "view/commands.hpp"
#include "view/scene_outline.hpp"

namespace cg::ui {

namespace {

constexpr float kPanelWidth = 340.0f;
constexpr float kLabelWidth = 120.0f;  // what sliders leave for their label
const ImVec4 kErrorColour(1.0f, 0.45f, 0.4f, 1.0f);
const ImVec4 kWarningColour(1.0f, 0.8f, 0.35f, 1.0f);

// "solar.xml:35": the place without the folders, which the tooltip shows in full.
std::string place(const SourcePos& where) {
  const auto slash = where.file.find_last_of('/');
  SourcePos shown{slash == std::string::npos ? where.file : where.file.substr(slash + 1), where.line};
  return shown.str();
}

void place_after(const SourcePos& where) {
  ImGui::SameLine();
  ImGui::TextDisabled("%s", place(where).c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", where.str().c_str());
}

// The command's help line (view/commands.hpp) as the tooltip of the control just drawn.
void help_tooltip(const view::Command& command) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", view::plain_help(command).c_str());
}

}  // namespace

void Panel::remember(const std::string& label, bool box_at_left) {
  if (!ImGui::IsItemVisible()) return;
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  const float box = a.x + ImGui::GetFrameHeight() * 0.5f;
  const float label_start = a.x + ImGui::GetTreeNodeToLabelSpacing() + 4.0f;
  const float x = box_at_left ? std::min((a.x + b.x) * 0.5f, box) : std::min((a.x + b.x) * 0.5f, label_start);
  controls_[label] = {static_cast<int>(std::lround(x)), static_cast<int>(std::lround((a.y + b.y) * 0.5f))};
}

std::optional<std::pair<int, int>> Panel::control_centre(const std::string& label) const {
  const auto it = shown_.find(label);
  if (it == shown_.end()) return std::nullopt;
  return it->second;
}

void Panel::select(PanelInput& in, const view::Selection& selection) {
  in.viewer.select(selection, view::describe(in.scene, selection));
  shown_selection_ = selection;  // made here: already in sight
}

void Panel::draw(PanelInput& in) {
  controls_.clear();
  if (!(in.viewer.selection() == shown_selection_)) {
    shown_selection_ = in.viewer.selection();
    reveal_ = !shown_selection_.empty();
  }
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Once);
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, std::max(120.0f, io.DisplaySize.y - 16)), ImGuiCond_Once);
  ImGui::SetNextWindowBgAlpha(0.88f);
  bool open = true;
  const std::string title = "Viewer (" + view::key_label(view::Action::kPanel) + " hides this panel)";
  if (ImGui::Begin(title.c_str(), &open)) {
    ImGui::PushItemWidth(-kLabelWidth);
    if (!in.reload_error.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
      ImGui::TextWrapped("The scene files do not load; showing the last good scene.\n%s",
                         in.reload_error.c_str());
      ImGui::PopStyleColor();
      remember("error");
      ImGui::Separator();
    }
    scene_section(in);
    time_section(in);
    view_section(in);
    lights_section(in);
    stats_section(in);
    const std::string header = "Load warnings (" + std::to_string(in.warnings.size()) + ")###warnings";
    const bool warnings_open = ImGui::CollapsingHeader(header.c_str());
    remember("Load warnings");
    if (warnings_open) {
      if (in.warnings.empty()) ImGui::TextDisabled("none");
      ImGui::PushStyleColor(ImGuiCol_Text, kWarningColour);
      for (const std::string& w : in.warnings) ImGui::TextWrapped("%s", w.c_str());
      ImGui::PopStyleColor();
    }
    ImGui::PopItemWidth();
  }
  ImGui::End();
  if (!open) {
    in.viewer.set_panel_visible(false);
    std::printf("panel off (%s shows it again)\n", view::key_label(view::Action::kPanel).c_str());
  }
  shown_ = controls_;
  reveal_ = false;
}

void Panel::scene_section(PanelInput& in) {
  const bool open = ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen);
  remember("Scene");
  if (!open) return;
  ImGui::TextWrapped("%s", in.scene.file.c_str());
  const view::Selection& s = in.viewer.selection();
  ImGui::Text("selected: %s", view::describe(in.scene, s).c_str());
  if (!s.empty()) {
    ImGui::SameLine();
    if (ImGui::SmallButton("clear")) select(in, {});
    remember("clear");
  }
  bool follow = in.viewer.following();
  const view::Command& follow_command = view::command_for(view::Action::kFollow);
  ImGui::BeginDisabled(s.empty());
  if (ImGui::Checkbox(view::panel_label(follow_command).c_str(), &follow)) in.viewer.set_following(follow);
  help_tooltip(follow_command);
  ImGui::EndDisabled();
  remember(follow_command.name, true);
  if (in.scene.groups.empty()) return;
  const std::vector<std::vector<int>> children = view::group_children(in.scene);
  group_node(in, 0, children);
}

void Panel::group_node(PanelInput& in, int group, const std::vector<std::vector<int>>& children) {
  const scene::Group& g = in.scene.groups[static_cast<std::size_t>(group)];
  const view::Selection& s = in.viewer.selection();
  ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_OpenOnDoubleClick |
                             ImGuiTreeNodeFlags_SpanAvailWidth;
  if (s.group == group && s.model < 0) flags |= ImGuiTreeNodeFlags_Selected;
  if (group == 0) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  const bool holds_selection = !s.empty() && view::group_within(in.scene, s.group, group);
  if (reveal_ && holds_selection && !(s.group == group && s.model < 0)) ImGui::SetNextItemOpen(true);
  const bool open = ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<std::intptr_t>(group + 1)),
                                      flags, "%s", view::group_text(in.scene, group).c_str());
  if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) select(in, {group, -1});
  if (reveal_ && s.group == group && s.model < 0) ImGui::SetScrollHereY(0.5f);
  remember("group " + std::to_string(group));
  place_after(g.where);
  if (!open) return;

  for (const scene::Transform& t : g.transforms) {
    const std::string text = view::transform_text(t);
    if (const auto* path = std::get_if<scene::TimedTranslate>(&t.op)) {
      const bool points_open = ImGui::TreeNode(&t, "%s", text.c_str());
      place_after(t.where);
      if (points_open) {
        for (const glm::vec3& p : path->points) ImGui::BulletText("%s", view::point_text(p).c_str());
        ImGui::TreePop();
      }
    } else {
      ImGui::BulletText("%s", text.c_str());
      place_after(t.where);
    }
  }
  for (std::size_t m = 0; m < g.models.size(); ++m) {
    const scene::Model& model = g.models[m];
    const bool selected = s.group == group && s.model == static_cast<int>(m);
    ImGuiTreeNodeFlags model_flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_SpanAvailWidth;
    if (selected) model_flags |= ImGuiTreeNodeFlags_Selected;
    const bool model_open = ImGui::TreeNodeEx(&model, model_flags, "%s", view::model_text(in.scene, model).c_str());
    if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) select(in, {group, static_cast<int>(m)});
    if (reveal_ && selected) ImGui::SetScrollHereY(0.5f);
    remember("model " + std::to_string(group) + "." + std::to_string(m));
    place_after(model.where);
    if (model_open) {
      for (const std::string& line : view::model_details(in.scene, model)) ImGui::TextWrapped("%s", line.c_str());
      ImGui::TreePop();
    }
  }
  for (int child : children[static_cast<std::size_t>(group)]) group_node(in, child, children);
  ImGui::TreePop();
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
  ImGui::SameLine(kPanelWidth * 0.35f);
  const view::Command& reverse = view::command_for(view::Action::kReverse);
  if (ImGui::RadioButton("forwards", !clock.reversed())) clock.set_reversed(false);
  help_tooltip(reverse);
  remember("forwards", true);
  ImGui::SameLine();
  if (ImGui::RadioButton(view::panel_label(reverse).c_str(), clock.reversed())) clock.set_reversed(true);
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
  if (in.cycle > 0.0) {
    const double t = clock.time();
    const double lap = std::floor(t / in.cycle);
    float phase = static_cast<float>(t - lap * in.cycle);
    if (ImGui::SliderFloat("in cycle", &phase, 0.0f, static_cast<float>(in.cycle), "%.2f s"))
      clock.set_time(lap * in.cycle + phase);
    remember("in cycle");
    ImGui::Text("t = %.3f s (cycle %g s)", t, in.cycle);
  } else {
    ImGui::Text("t = %.3f s (nothing in the scene moves)", clock.time());
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("t = 0")) clock.set_time(0.0);
  remember("t = 0");
}

void Panel::view_section(PanelInput& in) {
  const bool open = ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen);
  remember("View");
  if (!open) return;
  render::RenderOptions o = in.viewer.options();
  int column = 0;
  for (const view::Command* c : view::switch_commands()) {
    if (column++ % 2 == 1) ImGui::SameLine(kPanelWidth * 0.5f);
    ImGui::Checkbox(view::panel_label(*c).c_str(), &(o.*c->option));
    help_tooltip(*c);
    remember(c->name, true);
  }
  if (!(o == in.viewer.options())) in.viewer.set_options(o);

  ImGui::Text("camera (%s, %s):", view::key_label(view::Action::kNextCamera).c_str(),
              view::key_label(view::Action::kSceneCamera).c_str());
  const view::CameraMode modes[] = {view::CameraMode::kScene, view::CameraMode::kOrbit, view::CameraMode::kFly};
  for (view::CameraMode m : modes) {
    ImGui::SameLine();
    if (ImGui::RadioButton(view::camera_mode_name(m), in.viewer.mode() == m) && in.viewer.mode() != m)
      in.viewer.set_mode(m);
    remember(view::camera_mode_name(m), true);
  }
  float fov = in.viewer.fov();
  if (ImGui::SliderFloat("field of view", &fov, view::Viewer::kMinFov, view::Viewer::kMaxFov, "%.0f deg"))
    in.viewer.set_fov(fov);
  remember("field of view");
}

void Panel::lights_section(PanelInput& in) {
  const bool open = ImGui::CollapsingHeader("Lights", in.scene.lights.empty() ? 0 : ImGuiTreeNodeFlags_DefaultOpen);
  remember("Lights");
  if (!open) return;
  if (in.scene.lights.empty()) {
    ImGui::TextDisabled("none: the scene is drawn unlit");
    return;
  }
  if (!in.viewer.options().lighting)
    ImGui::TextDisabled("lighting is off (%s)",
                        view::key_label(view::switch_for(&render::RenderOptions::lighting)).c_str());
  render::RenderOptions o = in.viewer.options();
  for (std::size_t i = 0; i < in.scene.lights.size(); ++i) {
    scene::Light& light = in.scene.lights[i];
    ImGui::PushID(static_cast<int>(i));
    const std::uint32_t bit = i < 32 ? (1u << i) : 0u;
    bool on = (o.lights_off & bit) == 0;
    const std::string label = "light " + std::to_string(i) + ": " + view::light_type_name(light.type);
    if (ImGui::Checkbox(label.c_str(), &on) && bit) o.lights_off = on ? (o.lights_off & ~bit) : (o.lights_off | bit);
    remember("light " + std::to_string(i), true);
    place_after(light.where);
    if (light.type != scene::LightType::kDirectional) ImGui::DragFloat3("position", &light.position.x, 0.1f);
    if (light.type != scene::LightType::kPoint)
      ImGui::DragFloat3(light.type == scene::LightType::kSpot ? "direction" : "towards", &light.direction.x, 0.02f);
    if (light.type == scene::LightType::kSpot)
      ImGui::SliderFloat("cutoff", &light.cutoff_degrees, 0.5f, 90.0f, "%.1f deg");
    ImGui::ColorEdit3("diffuse", &light.diffuse.x, ImGuiColorEditFlags_NoInputs);
    ImGui::SameLine();
    ImGui::ColorEdit3("specular", &light.specular.x, ImGuiColorEditFlags_NoInputs);
    ImGui::PopID();
  }
  if (!(o == in.viewer.options())) in.viewer.set_options(o);
}

void Panel::stats_section(PanelInput& in) {
  const bool open = ImGui::CollapsingHeader("Stats", ImGuiTreeNodeFlags_DefaultOpen);
  remember("Stats");
  if (!open) return;
  const view::FrameTimes& times = in.frame_times;
  const double fps = times.fps();
  ImGui::Text("%.1f fps, %.2f ms a frame (slowest %.2f)", fps, fps > 0 ? 1000.0 / fps : 0.0,
              times.max_milliseconds());
  std::array<float, view::FrameTimes::kCapacity> ms{};
  const std::size_t n = times.milliseconds(ms);
  ImGui::SetNextItemWidth(-1.0f);  // the whole width (1.86's PlotLines takes no negative size)
  ImGui::PlotLines("##frame times", ms.data(), static_cast<int>(n), 0, "frame time (ms)", 0.0f,
                   static_cast<float>(std::max(1.0, times.max_milliseconds() * 1.1)), ImVec2(0.0f, 48.0f));
  ImGui::Text("%zu triangles in %zu draw calls", in.stats.triangles, in.stats.draw_calls);
  ImGui::Text("%zu models drawn, %zu culled", in.stats.models_drawn, in.stats.models_culled);
}

}  // namespace cg::ui
