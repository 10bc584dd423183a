#include "ui/panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "ui/panel_flow.hpp"
#include "view/commands.hpp"
#include "view/scene_outline.hpp"

namespace cg::ui {

namespace {

constexpr float kLabelWidth = 120.0f;  // what sliders leave for their label
const ImVec4 kErrorColour(1.0f, 0.45f, 0.4f, 1.0f);
const ImVec4 kWarningColour(1.0f, 0.8f, 0.35f, 1.0f);

}  // namespace

void Panel::remember(const std::string& label, bool box_at_left) {
  if (!ImGui::IsItemVisible()) return;
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  const float box = a.x + ImGui::GetFrameHeight() * 0.5f;
  const float label_start = a.x + ImGui::GetTreeNodeToLabelSpacing() + 4.0f;
  const float x = box_at_left ? std::min((a.x + b.x) * 0.5f, box) : std::min((a.x + b.x) * 0.5f, label_start);
  const float y = (a.y + b.y) * 0.5f;
  // A control scrolled past the window's edge is not on screen, whatever ImGui's clipping says.
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  if (x < 0.0f || y < 0.0f || x >= display.x || y >= display.y) return;
  controls_[label] = {static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))};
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

void Panel::sections(PanelInput& in) {
  ImGui::PushItemWidth(-kLabelWidth);
  if (!in.reload_error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
    ImGui::TextWrapped("The scene files do not load; showing the last good scene.\n%s", in.reload_error.c_str());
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

void Panel::scene_section(PanelInput& in) {
  const bool open = ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen);
  remember("Scene");
  if (!open) return;
  ImGui::TextWrapped("%s", in.scene.file.c_str());
  const view::Selection& s = in.viewer.selection();
  // Named as on the terminal, with the scene file's folders left out (the full text on hover).
  const std::string named = view::describe(in.scene, s);
  std::string shown = named;
  const auto slash = in.scene.file.find_last_of('/');
  const auto at = shown.rfind(in.scene.file);
  if (slash != std::string::npos && at != std::string::npos) shown.erase(at, slash + 1);
  ImGui::TextWrapped("selected: %s", shown.c_str());
  if (shown != named && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", named.c_str());
  if (!s.empty()) {
    same_line_if_fits(button_width("clear"));
    if (ImGui::SmallButton("clear")) select(in, {});
    remember("clear");
  }
  bool follow = in.viewer.following();
  ImGui::BeginDisabled(s.empty());
  const view::Command& follow_command = view::command_for(view::Action::kFollow);
  if (ImGui::Checkbox(view::panel_label(follow_command).c_str(), &follow)) in.viewer.set_following(follow);
  help_tooltip(follow_command);
  ImGui::EndDisabled();
  remember(follow_command.name, true);
  if (in.scene.groups.empty()) return;
  // The tree in a table: what each row is on the left, its line in a column of its own (with the
  // file's name too where it is not the scene file); the full file:line on hover.
  const std::string widest = ":" + std::to_string(std::max(1, in.scene.groups.back().where.line)) + "0";
  const float place_width = ImGui::CalcTextSize(widest.c_str()).x;
  if (!ImGui::BeginTable("##tree", 2, ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_NoSavedSettings)) return;
  ImGui::TableSetupColumn("group tree", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableSetupColumn("line", ImGuiTableColumnFlags_WidthFixed, place_width);
  ImGui::TableHeadersRow();
  const std::vector<std::vector<int>> children = view::group_children(in.scene);
  tree_file_ = in.scene.file;
  group_node(in, 0, children);
  ImGui::EndTable();
}

namespace {

// Starts a row of the tree table; returns what its first cell has to spare.
float tree_row() {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  return ImGui::GetContentRegionAvail().x;
}

// The row's place in the second column: `:13` in `scene_file`, `other.xml:13` elsewhere; the full
// place on hover.
void place_cell(const SourcePos& where, const std::string& scene_file) {
  ImGui::TableSetColumnIndex(1);
  const std::string text = where.file == scene_file ? ":" + std::to_string(where.line) : short_place(where);
  ImGui::TextDisabled("%s", text.c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", where.str().c_str());
}

// A tree row's label needs the arrow's room and its text.
float row_needs(const std::string& text) {
  return ImGui::GetTreeNodeToLabelSpacing() + ImGui::CalcTextSize(text.c_str()).x;
}

}  // namespace

void Panel::group_node(PanelInput& in, int group, const std::vector<std::vector<int>>& children) {
  const scene::Group& g = in.scene.groups[static_cast<std::size_t>(group)];
  const view::Selection& s = in.viewer.selection();
  ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_OpenOnDoubleClick |
                             ImGuiTreeNodeFlags_SpanAvailWidth;
  if (s.group == group && s.model < 0) flags |= ImGuiTreeNodeFlags_Selected;
  const std::string text = view::group_text(in.scene, group);
  const float avail = tree_row();  // before SetNextItemOpen: that is for the tree node itself
  if (group == 0) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  const bool holds_selection = !s.empty() && view::group_within(in.scene, s.group, group);
  if (reveal_ && holds_selection && !(s.group == group && s.model < 0)) ImGui::SetNextItemOpen(true);
  const bool open = ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<std::intptr_t>(group + 1)), flags, "%s",
                                      fitted(text, avail - ImGui::GetTreeNodeToLabelSpacing()).c_str());
  if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) select(in, {group, -1});
  if (reveal_ && s.group == group && s.model < 0) ImGui::SetScrollHereY(0.5f);
  remember("group " + std::to_string(group));
  whole_text_on_hover(text, row_needs(text), avail);
  place_cell(g.where, tree_file_);
  if (!open) return;

  for (const scene::Transform& t : g.transforms) {
    const std::string line = view::transform_text(t);
    const float room = tree_row();
    if (const auto* path = std::get_if<scene::TimedTranslate>(&t.op)) {
      const bool points_open = ImGui::TreeNode(&t, "%s", fitted(line, room - ImGui::GetTreeNodeToLabelSpacing()).c_str());
      whole_text_on_hover(line, row_needs(line), room);
      place_cell(t.where, tree_file_);
      if (points_open) {
        for (const glm::vec3& p : path->points) {
          tree_row();
          ImGui::BulletText("%s", view::point_text(p).c_str());
        }
        ImGui::TreePop();
      }
    } else {
      ImGui::BulletText("%s", fitted(line, room - ImGui::GetTreeNodeToLabelSpacing()).c_str());
      whole_text_on_hover(line, row_needs(line), room);
      place_cell(t.where, tree_file_);
    }
  }
  for (std::size_t m = 0; m < g.models.size(); ++m) {
    const scene::Model& model = g.models[m];
    const bool selected = s.group == group && s.model == static_cast<int>(m);
    ImGuiTreeNodeFlags model_flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_SpanAvailWidth;
    if (selected) model_flags |= ImGuiTreeNodeFlags_Selected;
    const std::string line = view::model_text(in.scene, model);
    const float room = tree_row();
    const bool model_open =
        ImGui::TreeNodeEx(&model, model_flags, "%s", fitted(line, room - ImGui::GetTreeNodeToLabelSpacing()).c_str());
    if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) select(in, {group, static_cast<int>(m)});
    if (reveal_ && selected) ImGui::SetScrollHereY(0.5f);
    remember("model " + std::to_string(group) + "." + std::to_string(m));
    whole_text_on_hover(line, row_needs(line), room);
    place_cell(model.where, tree_file_);
    if (model_open) {
      for (const std::string& detail : view::model_details(in.scene, model)) {
        tree_row();
        ImGui::TextWrapped("%s", detail.c_str());
      }
      ImGui::TreePop();
    }
  }
  for (int child : children[static_cast<std::size_t>(group)]) group_node(in, child, children);
  ImGui::TreePop();
}

void Panel::view_section(PanelInput& in) {
  const bool open = ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen);
  remember("View");
  if (!open) return;
  render::RenderOptions o = in.viewer.options();
  // As many switches a row as fit whole, in columns as wide as the widest.
  float widest = 0.0f;
  for (const view::Command* c : view::switch_commands()) widest = std::max(widest, toggle_width(view::panel_label(*c).c_str()));
  const float column = widest + ImGui::GetStyle().ItemSpacing.x;
  const int per_row = std::max(1, static_cast<int>((ImGui::GetContentRegionAvail().x + ImGui::GetStyle().ItemSpacing.x) / column));
  int index = 0;
  for (const view::Command* c : view::switch_commands()) {
    if (index % per_row != 0) ImGui::SameLine(static_cast<float>(index % per_row) * column + ImGui::GetStyle().WindowPadding.x);
    ++index;
    ImGui::Checkbox(view::panel_label(*c).c_str(), &(o.*c->option));
    help_tooltip(*c);
    remember(c->name, true);
  }
  if (!(o == in.viewer.options())) in.viewer.set_options(o);

  ImGui::Text("camera (%s, %s):", view::key_label(view::Action::kNextCamera).c_str(),
              view::key_label(view::Action::kSceneCamera).c_str());
  const view::CameraMode modes[] = {view::CameraMode::kScene, view::CameraMode::kOrbit, view::CameraMode::kFly};
  for (view::CameraMode m : modes) {
    same_line_if_fits(toggle_width(view::camera_mode_name(m)));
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
    same_line_if_fits(toggle_width("specular"));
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
  ImGui::TextWrapped("%.1f fps, %.2f ms a frame (slowest %.2f)", fps, fps > 0 ? 1000.0 / fps : 0.0,
              times.max_milliseconds());
  std::array<float, view::FrameTimes::kCapacity> ms{};
  const std::size_t n = times.milliseconds(ms);
  ImGui::SetNextItemWidth(-1.0f);  // the whole width (1.86's PlotLines takes no negative size)
  ImGui::PlotLines("##frame times", ms.data(), static_cast<int>(n), 0, "frame time (ms)", 0.0f,
                   static_cast<float>(std::max(1.0, times.max_milliseconds() * 1.1)), ImVec2(0.0f, 48.0f));
  ImGui::TextWrapped("%zu triangles in %zu draw calls", in.stats.triangles, in.stats.draw_calls);
  ImGui::TextWrapped("%zu models drawn, %zu culled", in.stats.models_drawn, in.stats.models_culled);
}

}  // namespace cg::ui
