#pragma once
// The interactive viewer's state and its reaction to input: cameras, drawing toggles, the scene
// clock. No GL and no GLUT: the window feeds it events and asks it what to draw, and the tests
// do the same without a window.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "render/options.hpp"
#include "view/commands.hpp"
#include "scene/scene.hpp"
#include "view/fly_camera.hpp"
#include "view/input_event.hpp"
#include "view/orbit_camera.hpp"
#include "view/scene_clock.hpp"
#include "view/selection.hpp"

namespace cg::view {

enum class CameraMode { kScene, kOrbit, kFly };
const char* camera_mode_name(CameraMode mode);

// The window's drawing switches at start: those asked for on the command line, with the axes and
// the Catmull-Rom paths on, as the course's engines show them.
render::RenderOptions initial_window_options(const render::RenderOptions& from_command_line);

class Viewer {
 public:
  Viewer(const scene::Camera& scene_camera, const render::RenderOptions& options,
         double start_time, int width, int height);

  void handle(const InputEvent& event);
  // Advances the clock and applies held movement keys over `real_seconds` of wall time.
  void update(double real_seconds);

  scene::Camera camera() const;
  CameraMode mode() const { return mode_; }
  const render::RenderOptions& options() const { return options_; }
  const SceneClock& clock() const { return clock_; }
  int width() const { return width_; }
  int height() const { return height_; }

  // What the panel edits directly (the keys above do the same through handle()).
  void set_mode(CameraMode mode);
  void set_options(const render::RenderOptions& options) { options_ = options; }
  SceneClock& clock() { return clock_; }
  // The field of view of every camera, in degrees, kept in [kMinFov, kMaxFov].
  static constexpr float kMinFov = 5.0f, kMaxFov = 150.0f;
  float fov() const { return fov_; }
  void set_fov(float degrees);
  // The ImGui panel (window only; 'u' flips it).
  bool panel_visible() const { return panel_visible_; }
  void set_panel_visible(bool visible) { panel_visible_ = visible; }

  // Selection: a left click that does not drag asks the platform to pick what is drawn under the
  // cursor (take_pick_request), which answers with select(). An empty selection ends follow.
  const Selection& selection() const { return selection_; }
  // `what` names the selection for the terminal ("model planet.3d (solar.xml:40)").
  void select(const Selection& selection, const std::string& what);
  // The same without a message (a selection carried over a reload).
  void keep_selection(const Selection& selection);
  std::optional<std::pair<int, int>> take_pick_request() { return std::exchange(pick_request_, std::nullopt); }

  // Follow: the orbit camera keeps the selection's centre at the middle of the view, keeping its
  // distance and heading; the platform calls track() with that centre every frame. Turning it on
  // switches to the orbit camera (without a jump); leaving the orbit camera turns it off, and
  // turning it off leaves the view where it is.
  bool following() const { return following_; }
  void set_following(bool on);
  void track(const std::optional<glm::vec3>& centre);

  // The scene file was loaded again: its camera replaces the scene camera when the file's
  // <camera> changed (a camera the loader framed is kept); every other state stays.
  void scene_reloaded(const scene::Camera& camera);

  // Requests the platform carries out; each take_*() returns true once per request.
  bool quit_requested() const { return quit_; }
  bool take_screenshot_request() { return std::exchange(screenshot_, false); }
  bool take_help_request() { return std::exchange(help_, false); }
  // What changed last ("wireframe on", "camera: orbit", ...), for the terminal; empty if nothing.
  std::string take_message() { return std::exchange(message_, std::string()); }

 private:
  // Keys do what view/commands.hpp's table binds them to.
  void on_key(char key, bool down);
  void on_special(SpecialKey key, bool down);
  void run(const Bound& bound, bool down);
  bool& held(Action action);  // the flag of a held action
  void on_left_button(const InputEvent& e);
  void toggle(bool& flag, const char* name);

  scene::Camera scene_camera_;
  render::RenderOptions options_;
  SceneClock clock_;
  CameraMode mode_ = CameraMode::kScene;
  OrbitCamera orbit_;
  FlyCamera fly_;
  int width_, height_;

  // Held keys, for movement per second.
  bool forward_ = false, back_ = false, left_ = false, right_ = false, rise_ = false, sink_ = false;
  bool turn_left_ = false, turn_right_ = false, turn_up_ = false, turn_down_ = false;
  bool dragging_ = false;
  bool drag_moved_ = false;  // the held button moved past kClickSlop: a drag, not a click
  int press_x_ = 0, press_y_ = 0;
  int last_x_ = 0, last_y_ = 0;

  float fov_;
  bool panel_visible_ = true;
  Selection selection_;
  bool following_ = false;
  std::optional<std::pair<int, int>> pick_request_;

  bool quit_ = false, screenshot_ = false, help_ = false;
  std::string message_;
};

}  // namespace cg::view
