#pragma once
// The viewer's commands as data: one table of each key, what it does, its name and its help line.
// Everything that shows or handles a key reads it: the key handler (viewer.cpp), the `h` text,
// the panel's labels and tooltips (ui/panel.cpp, whose control labels are the names that input
// scripts' `click-panel` takes) and docs/engine.md's key list (viewer_test checks it is the
// table's rendering, so the two cannot drift).
#include <optional>
#include <string>
#include <vector>

#include "render/options.hpp"
#include "view/input_event.hpp"

namespace cg::view {

// What a key does. The held ones (movement and turning) act while the key is down; the others
// act once, when it goes down.
enum class Action {
  kHelp, kQuit, kNextCamera, kSceneCamera, kZoomIn, kZoomOut,
  kForward, kBack, kLeft, kRight, kRise, kSink,          // held
  kTurnLeft, kTurnRight, kTurnUp, kTurnDown,             // held
  kToggle,                                               // the command's drawing switch
  kPause, kFaster, kSlower, kReverse, kScreenshot, kPanel, kFollow,
};
bool is_held(Action action);

struct KeyBinding {
  char key = 0;                             // the character (lower case; 27 is Esc) ...
  SpecialKey special = SpecialKey::kNone;   // ... or a special key (then key is 0)
  Action action = Action::kHelp;
};

struct Command {
  const char* keys;  // as docs/engine.md shows them ("`.` (or `>`) / `,` (or `<`)"); the
                     // terminal drops the backticks
  const char* help;  // what they do, one line (the same backtick rule)
  std::vector<KeyBinding> bindings;  // every key of the row; none for the mouse's rows
  // The panel's control for the command: its label, which click-panel takes and messages name
  // ("wireframe on"); nullptr where the panel has none of its own.
  const char* name = nullptr;
  const char* panel_text = nullptr;  // the control's text before its key, when not `name`
  bool render::RenderOptions::*option = nullptr;  // kToggle: the switch it flips
};

// Every command, in the order the help lists them.
const std::vector<Command>& commands();

// The command and binding a key runs, or nullptr.
struct Bound {
  const Command* command;
  Action action;
};
std::optional<Bound> bound_to(char key);
std::optional<Bound> bound_to(SpecialKey key);

// The command one of whose keys does `action` (the first such; not for kToggle, which every
// switch's key does).
const Command& command_for(Action action);
// A key as the panel and messages show it ("m", "space", "Esc", "F1"): this binding's, the
// command's first, or the first that does `action`.
std::string key_label(const KeyBinding& binding);
std::string key_label(const Command& command);
std::string key_label(Action action);

// The help line as the terminal and tooltips show it (without the backticks).
std::string plain_help(const Command& command);
// The text of the command's panel control: "wireframe (m)", "cull back faces (b)".
std::string panel_label(const Command& command);

// The commands that flip a drawing switch, in the table's order (the panel's View checkboxes).
std::vector<const Command*> switch_commands();
// The command that flips `option`.
const Command& switch_for(bool render::RenderOptions::*option);

// The keys, one a line, for the terminal (printed at start and on `h`).
std::string commands_text();
// The keys as docs/engine.md's Markdown table (header included, one row a line).
std::string commands_markdown();

}  // namespace cg::view
