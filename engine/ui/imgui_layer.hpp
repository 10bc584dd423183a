#pragma once
// The window's Dear ImGui context, driven through Dear ImGui's own GLUT platform backend and
// drawn with its OpenGL2 renderer backend (both compiled from libimgui-dev's sources).
//
// Input reaches ImGui as view::InputEvents, from GLUT's callbacks and from input scripts alike,
// so a script clicks the panel exactly as a person does. feed() says whether ImGui keeps an event
// from the viewer: mouse events while the pointer is over the panel or a panel control is held
// (ImGui's WantCaptureMouse), keys while a panel field is typed in (WantCaptureKeyboard).
// Releases always reach the viewer too, so a key or drag it saw start never sticks.
//
// ImGui 1.86 reads keys and buttons as state at each frame, so a press released before the next
// frame would never be seen (a quick click at a low frame rate, or a scripted key). A release
// that comes before ImGui has seen its press is therefore held back until after the next
// begin_frame().
//
// Contract: construct and destroy with the window's GL context current; one at a time (ImGui's
// backends keep global state). Each drawn frame that shows the panel calls begin_frame(), builds
// widgets, then end_frame().
#include <array>
#include <vector>

#include "view/input_event.hpp"

namespace cg::ui {

class ImGuiLayer {
 public:
  ImGuiLayer(int width, int height);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  // Hands `event` to ImGui; true when the viewer must not also get it.
  bool feed(const view::InputEvent& event);
  void begin_frame();
  // Draws the widgets built since begin_frame() over what is in the framebuffer.
  void end_frame();

 private:
  void press_key(int index, bool down);

  int last_x_ = 0, last_y_ = 0;  // the pointer, for wheel events (which carry no position)
  int cursor_ = -1;              // the GLUT cursor last set (-1: none yet)
  // Pressed since the last begin_frame(): ImGui has not seen these down yet.
  std::array<bool, 512> key_fresh_{};
  std::array<bool, 3> button_fresh_{};
  // Releases held back until ImGui has seen the press.
  std::vector<int> held_keys_;
  struct HeldButton {
    int glut_button, x, y;
  };
  std::vector<HeldButton> held_buttons_;
};

}  // namespace cg::ui
