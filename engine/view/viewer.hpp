#pragma once
// The interactive viewer's state and its reaction to input: cameras, drawing toggles, the scene
// clock. No GL and no GLUT: the window feeds it events and asks it what to draw, and the tests
// do the same without a window.
#include <string>
#include <utility>
#include <vector>

#include "render/options.hpp"
#include "scene/scene.hpp"
#include "view/fly_camera.hpp"
#include "view/input_event.hpp"
#include "view/orbit_camera.hpp"
#include "view/scene_clock.hpp"

namespace cg::view {

enum class CameraMode { kScene, kOrbit, kFly };
const char* camera_mode_name(CameraMode mode);

struct KeyBinding {
  const char* keys;
  const char* action;
};
const std::vector<KeyBinding>& key_bindings();
// Every binding, one a line, for the terminal (printed at start and on 'h').
std::string key_bindings_text();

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

  // Requests the platform carries out; each take_*() returns true once per request.
  bool quit_requested() const { return quit_; }
  bool take_screenshot_request() { return std::exchange(screenshot_, false); }
  bool take_help_request() { return std::exchange(help_, false); }
  // What changed last ("wireframe on", "camera: orbit", ...), for the terminal; empty if nothing.
  std::string take_message() { return std::exchange(message_, std::string()); }

 private:
  void on_key(char key, bool down);
  void on_special(SpecialKey key, bool down);
  void set_mode(CameraMode mode);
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
  int last_x_ = 0, last_y_ = 0;

  bool quit_ = false, screenshot_ = false, help_ = false;
  std::string message_;
};

}  // namespace cg::view
