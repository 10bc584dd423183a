#pragma once
// Input scripts: a text file of steps the window replays through its event queue instead of
// waiting for a person (docs/engine.md lists the commands). While a script runs, the scene clock
// moves only by its `advance` steps, so what it shows is deterministic.
#include <string>
#include <vector>

#include "view/input_event.hpp"

namespace cg::view {

struct ScriptStep {
  enum class Kind { kEvent, kAdvance, kScreenshot, kQuit, kClickPanel, kWaitReload };
  Kind kind = Kind::kEvent;
  InputEvent event;      // kEvent
  double seconds = 0.0;  // kAdvance: wall-clock seconds to simulate; kWaitReload: the most to wait
  std::string path;      // kScreenshot: PNG file to write
  std::string label;     // kClickPanel: the panel control to click
  int line = 0;
};

// Throws UserError `name:line: ...` for an unknown command or a bad argument.
std::vector<ScriptStep> parse_input_script(const std::string& text, const std::string& name);

// A left click at window pixel (x, y) as a person makes it, one frame apart: the pointer moves
// there, a frame is drawn (so the panel knows what is under the pointer), the button goes down,
// a frame, the button comes up, two frames (the panel lets go of the keyboard a frame after the
// button: ImGui decides what it keeps at the start of each frame).
std::vector<ScriptStep> click_steps(int x, int y, int line);

}  // namespace cg::view
