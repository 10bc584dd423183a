#pragma once
// Input as plain data. The GLUT window and the input-script player both turn what happens into
// these events and hand them to the Viewer, which is why viewer logic is testable without a window.
namespace cg::view {

// kCtrl and kShift: the modifier keys themselves, pressed and released (freeglut reports them
// as special keys); the viewer ignores them, the panel needs them (Ctrl+click types a value).
enum class SpecialKey { kNone, kLeft, kRight, kUp, kDown, kPageUp, kPageDown, kHome, kF1, kCtrl, kShift };
enum class MouseButton { kLeft, kMiddle, kRight };

struct InputEvent {
  enum class Type { kKey, kSpecial, kMouseButton, kMouseMove, kWheel, kResize };
  Type type = Type::kKey;
  bool down = true;          // kKey, kSpecial, kMouseButton
  char key = 0;              // kKey: the character, lower-cased letters
  SpecialKey special = SpecialKey::kNone;
  MouseButton button = MouseButton::kLeft;
  int x = 0, y = 0;          // kMouseButton, kMouseMove: window pixels, top-left origin
  int wheel = 0;             // kWheel: +1 away from the user (zoom in), -1 towards
  int width = 0, height = 0; // kResize

  static InputEvent key_event(char k, bool down) {
    InputEvent e;
    e.type = Type::kKey, e.key = k, e.down = down;
    return e;
  }
  static InputEvent special_event(SpecialKey k, bool down) {
    InputEvent e;
    e.type = Type::kSpecial, e.special = k, e.down = down;
    return e;
  }
  static InputEvent mouse_button(MouseButton b, bool down, int x, int y) {
    InputEvent e;
    e.type = Type::kMouseButton, e.button = b, e.down = down, e.x = x, e.y = y;
    return e;
  }
  static InputEvent mouse_move(int x, int y) {
    InputEvent e;
    e.type = Type::kMouseMove, e.x = x, e.y = y;
    return e;
  }
  static InputEvent wheel_event(int steps) {
    InputEvent e;
    e.type = Type::kWheel, e.wheel = steps;
    return e;
  }
  static InputEvent resize(int w, int h) {
    InputEvent e;
    e.type = Type::kResize, e.width = w, e.height = h;
    return e;
  }
};

}  // namespace cg::view
