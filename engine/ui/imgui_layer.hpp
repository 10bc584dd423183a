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
// Contract: construct and destroy with the window's GL context current; one at a time (ImGui's
// backends keep global state). Each drawn frame that shows the panel calls begin_frame(), builds
// widgets, then end_frame().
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
  int last_x_ = 0, last_y_ = 0;  // the pointer, for wheel events (which carry no position)
};

}  // namespace cg::ui
