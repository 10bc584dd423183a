#pragma once
// Input scripts: a text file of steps the window replays through its event queue instead of
// waiting for a person (docs/engine.md lists the commands). While a script runs, the scene clock
// moves only by its `advance` steps, so what it shows is deterministic.
#include <cstddef>
#include <cstdint>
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

// Limits that keep a script from asking for what no window can give: its file's size, its steps
// in all (a `wheel N` is N steps), a `wheel`'s steps, and a `resize`'s sides (as headless
// rendering's: a screenshot of the window is read back whole).
inline constexpr std::uint64_t kMaxScriptFileBytes = std::uint64_t{1} << 20;
inline constexpr std::size_t kMaxScriptSteps = 1'000'000;
inline constexpr int kMaxWheelSteps = 1000;
inline constexpr int kMaxScriptWindowSide = 8192;

// Throws UserError `name:line: ...` for an unknown command, a bad argument, a `screenshot` name
// that is not FILE.png (or an existing device or FIFO), or a script past the limits above.
std::vector<ScriptStep> parse_input_script(const std::string& text, const std::string& name);

// A left click at window pixel (x, y) as a person makes it, one frame apart: the pointer moves
// there, a frame is drawn (so the panel knows what is under the pointer), the button goes down,
// a frame, the button comes up, two frames (the panel lets go of the keyboard a frame after the
// button: ImGui decides what it keeps at the start of each frame).
std::vector<ScriptStep> click_steps(int x, int y, int line);

}  // namespace cg::view
