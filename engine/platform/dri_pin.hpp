#pragma once
namespace cg::platform {
// Mesa unloads its DRI driver when a display is terminated (EGL) or closed (GLX), and with it
// the globals that still point at a few driver allocations, which LeakSanitizer then reports as
// leaks it cannot even name. Call after a context is made: every loaded DRI driver is pinned
// (RTLD_NODELETE) so it stays mapped until the process ends. Harmless without sanitizers.
void pin_dri_drivers();
}  // namespace cg::platform
