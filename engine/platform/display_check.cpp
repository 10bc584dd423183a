#include "platform/display_check.hpp"

#include <X11/Xlib.h>

namespace cg::platform {

bool display_available() {
  Display* display = XOpenDisplay(nullptr);
  if (!display) return false;
  XCloseDisplay(display);
  return true;
}

}  // namespace cg::platform
