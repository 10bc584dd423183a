#pragma once
// Input scripts: a text file of steps the window replays through its event queue instead of
// waiting for a person (docs/engine.md lists the commands). While a script runs, the scene clock
// moves only by its `advance` steps, so what it shows is deterministic.
#include <string>
#include <vector>

#include "view/input_event.hpp"

namespace cg::view {

struct ScriptStep {
  enum class Kind { kEvent, kAdvance, kScreenshot, kQuit };
  Kind kind = Kind::kEvent;
  InputEvent event;      // kEvent
  double seconds = 0.0;  // kAdvance: wall-clock seconds to simulate
  std::string path;      // kScreenshot: PNG file to write
  int line = 0;
};

// Throws UserError `name:line: ...` for an unknown command or a bad argument.
std::vector<ScriptStep> parse_input_script(const std::string& text, const std::string& name);

}  // namespace cg::view
