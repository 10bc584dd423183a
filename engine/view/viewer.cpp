#include "view/viewer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace cg::view {

namespace {
constexpr float kTurnDegreesPerSecond = 90.0f;
constexpr float kDragDegreesPerPixel = 0.4f;
constexpr float kZoomPerWheelStep = 0.9f;
constexpr float kZoomPerSecond = 0.35f;  // orbit distance factor per second of w held
constexpr int kClickSlop = 3;  // pixels a held button may move and still be a click

bool same_camera(const scene::Camera& a, const scene::Camera& b) {
  return a.position == b.position && a.look_at == b.look_at && a.up == b.up &&
         a.fov_degrees == b.fov_degrees && a.near_plane == b.near_plane && a.far_plane == b.far_plane &&
         a.from_file == b.from_file;
}
}  // namespace

const char* camera_mode_name(CameraMode mode) {
  switch (mode) {
    case CameraMode::kScene: return "scene";
    case CameraMode::kOrbit: return "orbit";
    case CameraMode::kFly: return "fly";
  }
  return "?";
}

render::RenderOptions initial_window_options(const render::RenderOptions& from_command_line) {
  render::RenderOptions o = from_command_line;
  o.axes = true;
  o.curves = true;
  return o;
}

Viewer::Viewer(const scene::Camera& scene_camera, const render::RenderOptions& options,
               double start_time, int width, int height)
    : scene_camera_(scene_camera), options_(options), clock_(start_time), width_(width),
      height_(height), fov_(std::clamp(scene_camera.fov_degrees, kMinFov, kMaxFov)) {
  orbit_.reset(scene_camera_);
  fly_.reset(scene_camera_);
}

scene::Camera Viewer::camera() const {
  scene::Camera c = scene_camera_;
  if (mode_ == CameraMode::kOrbit) c = orbit_.camera();
  if (mode_ == CameraMode::kFly) c = fly_.camera();
  c.fov_degrees = fov_;
  return c;
}

void Viewer::set_fov(float degrees) { fov_ = std::clamp(degrees, kMinFov, kMaxFov); }

void Viewer::select(const Selection& selection, const std::string& what) {
  selection_ = selection;
  message_ = selection.empty() ? std::string("selection cleared") : "selected " + what;
  if (selection.empty()) following_ = false;
}

void Viewer::keep_selection(const Selection& selection) {
  selection_ = selection;
  if (selection.empty()) following_ = false;
}

void Viewer::set_following(bool on) {
  if (on == following_) return;
  if (on && selection_.empty()) {
    message_ = "follow: nothing selected (click a model first)";
    return;
  }
  if (on && mode_ != CameraMode::kOrbit) set_mode(CameraMode::kOrbit);
  following_ = on;
  message_ = on ? "follow on" : "follow off";
}

void Viewer::track(const std::optional<glm::vec3>& centre) {
  if (!following_) return;
  if (!centre) {
    following_ = false;
    message_ = "follow off (the selection is not drawn)";
    return;
  }
  orbit_.set_target(*centre);
}

void Viewer::scene_reloaded(const scene::Camera& camera) {
  if (!camera.from_file && !scene_camera_.from_file) return;  // keep the framing already shown
  if (same_camera(camera, scene_camera_)) return;
  scene_camera_ = camera;
  fov_ = std::clamp(camera.fov_degrees, kMinFov, kMaxFov);
}

void Viewer::set_mode(CameraMode mode) {
  // Each camera takes over from where the view is now, so switching never jumps.
  const scene::Camera now = camera();
  if (mode == CameraMode::kOrbit && mode_ != CameraMode::kOrbit) {
    scene::Camera c = now;
    if (mode_ == CameraMode::kFly) c.look_at = scene_camera_.look_at;
    orbit_.reset(c);
  }
  if (mode == CameraMode::kFly && mode_ != CameraMode::kFly) fly_.reset(now);
  if (mode == CameraMode::kScene) {
    orbit_.reset(scene_camera_);
    fly_.reset(scene_camera_);
  }
  if (mode != CameraMode::kOrbit) following_ = false;
  mode_ = mode;
  message_ = std::string("camera: ") + camera_mode_name(mode);
}

void Viewer::toggle(bool& flag, const char* name) {
  flag = !flag;
  message_ = std::string(name) + (flag ? " on" : " off");
}

void Viewer::handle(const InputEvent& e) {
  switch (e.type) {
    case InputEvent::Type::kKey: on_key(e.key, e.down); break;
    case InputEvent::Type::kSpecial: on_special(e.special, e.down); break;
    case InputEvent::Type::kMouseButton:
      if (e.button == MouseButton::kLeft) on_left_button(e);
      break;
    case InputEvent::Type::kMouseMove:
      if (dragging_ && !drag_moved_ &&
          std::abs(e.x - press_x_) + std::abs(e.y - press_y_) > kClickSlop) {
        drag_moved_ = true;  // a drag in the scene camera takes over with the orbit camera
        if (mode_ == CameraMode::kScene) set_mode(CameraMode::kOrbit);
      }
      if (dragging_ && !drag_moved_) break;  // still a click: the view holds still
      if (dragging_) {
        const float dx = static_cast<float>(e.x - last_x_), dy = static_cast<float>(e.y - last_y_);
        if (mode_ == CameraMode::kFly) fly_.turn(-dx * kDragDegreesPerPixel, -dy * kDragDegreesPerPixel);
        else orbit_.turn(-dx * kDragDegreesPerPixel, dy * kDragDegreesPerPixel);
      }
      last_x_ = e.x, last_y_ = e.y;
      break;
    case InputEvent::Type::kWheel:
      if (mode_ == CameraMode::kScene) set_mode(CameraMode::kOrbit);
      if (mode_ == CameraMode::kFly) fly_.scale_speed(e.wheel > 0 ? 1.25f : 0.8f);
      else orbit_.zoom(e.wheel > 0 ? kZoomPerWheelStep : 1.0f / kZoomPerWheelStep);
      break;
    case InputEvent::Type::kResize:
      width_ = e.width > 0 ? e.width : 1;
      height_ = e.height > 0 ? e.height : 1;
      break;
  }
}

void Viewer::on_left_button(const InputEvent& e) {
  if (e.down) {
    dragging_ = true;
    drag_moved_ = false;
    press_x_ = last_x_ = e.x;
    press_y_ = last_y_ = e.y;
    return;
  }
  if (dragging_ && !drag_moved_) pick_request_ = std::make_pair(press_x_, press_y_);
  dragging_ = drag_moved_ = false;
  last_x_ = e.x, last_y_ = e.y;
}

void Viewer::on_key(char key, bool down) {
  if (const auto bound = bound_to(key)) run(*bound, down);
}

void Viewer::on_special(SpecialKey key, bool down) {
  if (const auto bound = bound_to(key)) run(*bound, down);
}

bool& Viewer::held(Action action) {
  switch (action) {
    case Action::kForward: return forward_;
    case Action::kBack: return back_;
    case Action::kLeft: return left_;
    case Action::kRight: return right_;
    case Action::kRise: return rise_;
    case Action::kSink: return sink_;
    case Action::kTurnLeft: return turn_left_;
    case Action::kTurnRight: return turn_right_;
    case Action::kTurnUp: return turn_up_;
    default: return turn_down_;  // kTurnDown: callers pass only held actions (is_held)
  }
}

void Viewer::run(const Bound& bound, bool down) {
  if (is_held(bound.action)) {
    held(bound.action) = down;  // movement over time (update())
    return;
  }
  if (!down) return;
  switch (bound.action) {
    case Action::kQuit: quit_ = true; break;
    case Action::kHelp: help_ = true; break;
    case Action::kNextCamera:
      set_mode(mode_ == CameraMode::kScene ? CameraMode::kOrbit
               : mode_ == CameraMode::kOrbit ? CameraMode::kFly
                                             : CameraMode::kScene);
      break;
    case Action::kSceneCamera: set_mode(CameraMode::kScene); break;
    case Action::kZoomIn: handle(InputEvent::wheel_event(+1)); break;
    case Action::kZoomOut: handle(InputEvent::wheel_event(-1)); break;
    case Action::kToggle: toggle(options_.*bound.command->option, bound.command->name); break;
    case Action::kPause:
      clock_.toggle_pause();
      message_ = clock_.paused() ? "paused" : "running";
      break;
    case Action::kFaster:
      clock_.faster();
      message_ = "time x" + std::to_string(clock_.speed());
      break;
    case Action::kSlower:
      clock_.slower();
      message_ = "time x" + std::to_string(clock_.speed());
      break;
    case Action::kReverse:
      clock_.toggle_reverse();
      message_ = clock_.reversed() ? "time backwards" : "time forwards";
      break;
    case Action::kScreenshot: screenshot_ = true; break;
    case Action::kPanel:
      panel_visible_ = !panel_visible_;
      message_ = panel_visible_ ? "panel on" : "panel off";
      break;
    case Action::kFollow: set_following(!following_); break;
    default: break;  // the held actions, above
  }
}

void Viewer::update(double real_seconds) {
  clock_.advance(real_seconds);
  const auto dt = static_cast<float>(real_seconds);
  const float yaw = (turn_left_ ? 1.0f : 0.0f) - (turn_right_ ? 1.0f : 0.0f);
  const float pitch = (turn_up_ ? 1.0f : 0.0f) - (turn_down_ ? 1.0f : 0.0f);
  const float fwd = (forward_ ? 1.0f : 0.0f) - (back_ ? 1.0f : 0.0f);
  const float side = (right_ ? 1.0f : 0.0f) - (left_ ? 1.0f : 0.0f);
  const float lift = (rise_ ? 1.0f : 0.0f) - (sink_ ? 1.0f : 0.0f);
  const bool moving = yaw != 0 || pitch != 0 || fwd != 0 || side != 0 || lift != 0;
  if (moving && mode_ == CameraMode::kScene) set_mode(CameraMode::kOrbit);
  if (mode_ == CameraMode::kFly) {
    fly_.turn(yaw * kTurnDegreesPerSecond * dt, pitch * kTurnDegreesPerSecond * dt);
    fly_.move(fwd, side, lift, real_seconds);
  } else if (mode_ == CameraMode::kOrbit) {
    orbit_.turn((yaw - side) * kTurnDegreesPerSecond * dt, -pitch * kTurnDegreesPerSecond * dt);
    if (fwd != 0) orbit_.zoom(std::pow(kZoomPerSecond, fwd * dt));
  }
}

}  // namespace cg::view
