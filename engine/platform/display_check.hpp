#pragma once
namespace cg::platform {
// True when an X display named by $DISPLAY can be opened (the window can appear).
bool display_available();
}  // namespace cg::platform
