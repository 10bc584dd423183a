#include "view/viewer.hpp"

#include <cmath>
#include <utility>

namespace cg::view {

namespace {
constexpr float kTurnDegreesPerSecond = 90.0f;
constexpr float kDragDegreesPerPixel = 0.4f;
constexpr float kZoomPerWheelStep = 0.9f;
constexpr float kZoomPerSecond = 0.35f;  // orbit distance factor per second of w held
}  // namespace

const char* camera_mode_name(CameraMode mode) {
  switch (mode) {
    case CameraMode::kScene: return "scene";
    case CameraMode::kOrbit: return "orbit";
    case CameraMode::kFly: return "fly";
  }
  return "?";
}

const std::vector<KeyBinding>& key_bindings() {
  static const std::vector<KeyBinding> bindings = {
      {"h", "print these keys"},
      {"Esc, q", "quit"},
      {"c", "next camera: scene -> orbit -> fly"},
      {"0", "back to the scene's camera"},
      {"left drag", "orbit: turn around the look-at point; fly: look around"},
      {"wheel, + / -", "orbit: zoom in / out; fly: faster / slower"},
      {"w a s d", "orbit: zoom and turn; fly: move forward, left, back, right"},
      {"r / f", "fly: move up / down"},
      {"arrow keys", "turn (both cameras)"},
      {"m", "wireframe / filled"},
      {"x", "axes on / off"},
      {"k", "Catmull-Rom paths on / off"},
      {"b", "back-face culling on / off"},
      {"l", "lighting on / off"},
      {"t", "textures on / off"},
      {"u", "view-frustum culling on / off (the picture is the same; the title counts culled models)"},
      {"space", "pause / resume time"},
      {". / ,", "time twice as fast / half as fast"},
      {"v", "time forwards / backwards"},
      {"p", "save a PNG screenshot (screenshot-NNN.png in the working folder)"},
  };
  return bindings;
}

std::string key_bindings_text() {
  std::string out = "keys:\n";
  for (const KeyBinding& b : key_bindings()) {
    std::string keys = b.keys;
    keys.resize(16, ' ');
    out += "  " + keys + b.action + "\n";
  }
  return out;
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
      height_(height) {
  orbit_.reset(scene_camera_);
  fly_.reset(scene_camera_);
}

scene::Camera Viewer::camera() const {
  switch (mode_) {
    case CameraMode::kOrbit: return orbit_.camera();
    case CameraMode::kFly: return fly_.camera();
    case CameraMode::kScene: break;
  }
  return scene_camera_;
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
      if (e.button == MouseButton::kLeft) {
        dragging_ = e.down;
        last_x_ = e.x, last_y_ = e.y;
        if (e.down && mode_ == CameraMode::kScene) set_mode(CameraMode::kOrbit);
      }
      break;
    case InputEvent::Type::kMouseMove:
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

void Viewer::on_key(char key, bool down) {
  switch (key) {  // held keys: movement over time
    case 'w': forward_ = down; return;
    case 's': back_ = down; return;
    case 'a': left_ = down; return;
    case 'd': right_ = down; return;
    case 'r': rise_ = down; return;
    case 'f': sink_ = down; return;
    default: break;
  }
  if (!down) return;
  switch (key) {
    case 27:
    case 'q': quit_ = true; break;
    case 'h': help_ = true; break;
    case 'c':
      set_mode(mode_ == CameraMode::kScene ? CameraMode::kOrbit
               : mode_ == CameraMode::kOrbit ? CameraMode::kFly
                                             : CameraMode::kScene);
      break;
    case '0': set_mode(CameraMode::kScene); break;
    case '+':
    case '=': handle(InputEvent::wheel_event(+1)); break;
    case '-': handle(InputEvent::wheel_event(-1)); break;
    case 'm': toggle(options_.wireframe, "wireframe"); break;
    case 'x': toggle(options_.axes, "axes"); break;
    case 'k': toggle(options_.curves, "paths"); break;
    case 'b': toggle(options_.cull_back_faces, "back-face culling"); break;
    case 'l': toggle(options_.lighting, "lighting"); break;
    case 't': toggle(options_.textures, "textures"); break;
    case 'u': toggle(options_.frustum_culling, "frustum culling"); break;
    case ' ':
      clock_.toggle_pause();
      message_ = clock_.paused() ? "paused" : "running";
      break;
    case '.':
    case '>':
      clock_.faster();
      message_ = "time x" + std::to_string(clock_.speed());
      break;
    case ',':
    case '<':
      clock_.slower();
      message_ = "time x" + std::to_string(clock_.speed());
      break;
    case 'v':
      clock_.toggle_reverse();
      message_ = clock_.reversed() ? "time backwards" : "time forwards";
      break;
    case 'p': screenshot_ = true; break;
    default: break;
  }
}

void Viewer::on_special(SpecialKey key, bool down) {
  switch (key) {
    case SpecialKey::kLeft: turn_left_ = down; break;
    case SpecialKey::kRight: turn_right_ = down; break;
    case SpecialKey::kUp: turn_up_ = down; break;
    case SpecialKey::kDown: turn_down_ = down; break;
    case SpecialKey::kF1:
      if (down) help_ = true;
      break;
    default: break;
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
