#include "ui/imgui_layer.hpp"

#include <GL/freeglut.h>
#include <imgui.h>
#include <imgui_impl_glut.h>
#include <imgui_impl_opengl2.h>

namespace cg::ui {

namespace {

int glut_button(view::MouseButton b) {
  switch (b) {
    case view::MouseButton::kLeft: return GLUT_LEFT_BUTTON;
    case view::MouseButton::kMiddle: return GLUT_MIDDLE_BUTTON;
    case view::MouseButton::kRight: return GLUT_RIGHT_BUTTON;
  }
  return GLUT_LEFT_BUTTON;
}

int glut_special(view::SpecialKey k) {
  switch (k) {
    case view::SpecialKey::kLeft: return GLUT_KEY_LEFT;
    case view::SpecialKey::kRight: return GLUT_KEY_RIGHT;
    case view::SpecialKey::kUp: return GLUT_KEY_UP;
    case view::SpecialKey::kDown: return GLUT_KEY_DOWN;
    case view::SpecialKey::kPageUp: return GLUT_KEY_PAGE_UP;
    case view::SpecialKey::kPageDown: return GLUT_KEY_PAGE_DOWN;
    case view::SpecialKey::kHome: return GLUT_KEY_HOME;
    case view::SpecialKey::kF1: return GLUT_KEY_F1;
    case view::SpecialKey::kCtrl: return GLUT_KEY_CTRL_L;
    case view::SpecialKey::kShift: return GLUT_KEY_SHIFT_L;
    case view::SpecialKey::kNone: break;
  }
  return -1;
}

// The same KeysDown layout as the backend's ImGui_ImplGLUT_KeyboardFunc (characters at their
// code, letters under both cases, special keys at 256 + GLUT's code). The backend's own key
// functions are not called because they ask GLUT for the modifier keys, which GLUT answers only
// inside its input callbacks, and scripted keys come from outside them.
void set_key(ImGuiIO& io, int index, bool down) {
  if (index >= 0 && index < static_cast<int>(IM_ARRAYSIZE(io.KeysDown))) io.KeysDown[index] = down;
}

// GLUT's nearest cursor to ImGui's.
int glut_cursor(ImGuiMouseCursor c) {
  switch (c) {
    case ImGuiMouseCursor_TextInput: return GLUT_CURSOR_TEXT;
    case ImGuiMouseCursor_ResizeEW: return GLUT_CURSOR_LEFT_RIGHT;
    case ImGuiMouseCursor_ResizeNS: return GLUT_CURSOR_UP_DOWN;
    case ImGuiMouseCursor_ResizeNWSE: return GLUT_CURSOR_BOTTOM_RIGHT_CORNER;
    case ImGuiMouseCursor_ResizeNESW: return GLUT_CURSOR_BOTTOM_LEFT_CORNER;
    case ImGuiMouseCursor_ResizeAll: return GLUT_CURSOR_CROSSHAIR;
    case ImGuiMouseCursor_Hand: return GLUT_CURSOR_INFO;
    case ImGuiMouseCursor_NotAllowed: return GLUT_CURSOR_DESTROY;
    default: return GLUT_CURSOR_INHERIT;
  }
}

int button_index(int glut_button) {
  return glut_button == GLUT_LEFT_BUTTON ? 0 : glut_button == GLUT_RIGHT_BUTTON ? 1 : 2;
}

}  // namespace

ImGuiLayer::ImGuiLayer(int width, int height) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini left in the user's folder
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  // Opaque: nothing of the scene shows through the panel or its tooltips (and nothing is blended
  // with what lies under them but ImGui's own frames).
  ImGuiStyle& style = ImGui::GetStyle();
  style.Colors[ImGuiCol_WindowBg].w = 1.0f;
  style.Colors[ImGuiCol_PopupBg].w = 1.0f;
  style.WindowRounding = 0.0f;
  ImGui_ImplGLUT_Init();
  ImGui_ImplOpenGL2_Init();
  // The panel's edge is dragged to resize it, which ImGui allows only where the backend shows
  // its mouse cursors: end_frame() does (GLUT's own backend does not).
  io.BackendFlags |= ImGuiBackendFlags_HasMouseCursors;
  ImGui_ImplGLUT_ReshapeFunc(width, height);
}

ImGuiLayer::~ImGuiLayer() {
  ImGui_ImplOpenGL2_Shutdown();
  ImGui_ImplGLUT_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiLayer::press_key(int index, bool down) {
  if (index < 0 || index >= static_cast<int>(key_fresh_.size())) return;
  if (down) key_fresh_[static_cast<std::size_t>(index)] = true;
  if (!down && key_fresh_[static_cast<std::size_t>(index)]) held_keys_.push_back(index);
  else set_key(ImGui::GetIO(), index, down);
}

bool ImGuiLayer::feed(const view::InputEvent& e) {
  ImGuiIO& io = ImGui::GetIO();
  // Decided on what ImGui saw in its last frame (the pointer over the panel, a control held).
  const bool mouse = io.WantCaptureMouse, keyboard = io.WantCaptureKeyboard;
  switch (e.type) {
    case view::InputEvent::Type::kResize:
      ImGui_ImplGLUT_ReshapeFunc(e.width > 0 ? e.width : 1, e.height > 0 ? e.height : 1);
      return false;
    case view::InputEvent::Type::kMouseMove:
      last_x_ = e.x, last_y_ = e.y;
      ImGui_ImplGLUT_MotionFunc(e.x, e.y);
      return mouse;
    case view::InputEvent::Type::kMouseButton: {
      last_x_ = e.x, last_y_ = e.y;
      const int button = glut_button(e.button);
      bool& fresh = button_fresh_[static_cast<std::size_t>(button_index(button))];
      if (e.down) fresh = true;
      if (!e.down && fresh) held_buttons_.push_back({button, e.x, e.y});
      else ImGui_ImplGLUT_MouseFunc(button, e.down ? GLUT_DOWN : GLUT_UP, e.x, e.y);
      return e.down && mouse;
    }
    case view::InputEvent::Type::kWheel:
      ImGui_ImplGLUT_MouseWheelFunc(0, e.wheel, last_x_, last_y_);
      return mouse;
    case view::InputEvent::Type::kKey: {
      const auto c = static_cast<unsigned char>(e.key);
      if (e.down && c >= 32) io.AddInputCharacter(c);
      press_key(c, e.down);
      if (c >= 'a' && c <= 'z') press_key(c - 'a' + 'A', e.down);
      return e.down && keyboard;
    }
    case view::InputEvent::Type::kSpecial: {
      const int k = glut_special(e.special);
      if (k >= 0) press_key(256 + k, e.down);
      if (e.special == view::SpecialKey::kCtrl) io.KeyCtrl = e.down;
      if (e.special == view::SpecialKey::kShift) io.KeyShift = e.down;
      return e.down && keyboard;
    }
  }
  return false;
}

void ImGuiLayer::begin_frame() {
  ImGui_ImplOpenGL2_NewFrame();
  ImGui_ImplGLUT_NewFrame();  // also ImGui::NewFrame(): it has now seen every press so far
  key_fresh_.fill(false);
  button_fresh_.fill(false);
  for (int key : held_keys_) set_key(ImGui::GetIO(), key, false);
  for (const HeldButton& b : held_buttons_) ImGui_ImplGLUT_MouseFunc(b.glut_button, GLUT_UP, b.x, b.y);
  held_keys_.clear();
  held_buttons_.clear();
}

void ImGuiLayer::end_frame() {
  ImGui::Render();
  ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
  const int cursor = glut_cursor(ImGui::GetMouseCursor());
  if (cursor != cursor_) glutSetCursor(cursor_ = cursor);
}

}  // namespace cg::ui
