#include "view/commands.hpp"

#include <algorithm>
#include <stdexcept>

namespace cg::view {

namespace {

using render::RenderOptions;

KeyBinding key(char k, Action a) { return {k, SpecialKey::kNone, a}; }
KeyBinding special(SpecialKey k, Action a) { return {0, k, a}; }

// A drawing switch: one key flips `option`; the panel's checkbox is `name` (or `panel_text`).
Command toggle(const char* keys, char k, const char* help, const char* name, bool RenderOptions::*option,
               const char* panel_text = nullptr) {
  return {keys, help, {key(k, Action::kToggle)}, name, panel_text, option};
}

std::vector<Command> make_table() {
  return {
      {"`h`, F1", "print the keys", {key('h', Action::kHelp), special(SpecialKey::kF1, Action::kHelp)}},
      {"`Esc`, `q`", "quit", {key(27, Action::kQuit), key('q', Action::kQuit)}},
      {"`c`", "next camera: scene -> orbit -> fly", {key('c', Action::kNextCamera)}},
      {"`0`", "back to the scene's camera", {key('0', Action::kSceneCamera)}},
      {"left drag",
       "orbit: turn around the look-at point; fly: look around (a drag in the scene camera switches to orbit)",
       {}},
      {"wheel, `+` (or `=`) / `-`",
       "orbit: zoom in / out; fly: faster / slower",
       {key('+', Action::kZoomIn), key('=', Action::kZoomIn), key('-', Action::kZoomOut)}},
      {"`w a s d`",
       "orbit: zoom in, turn, zoom out, turn; fly: forward, left, back, right",
       {key('w', Action::kForward), key('a', Action::kLeft), key('s', Action::kBack), key('d', Action::kRight)}},
      {"`r` / `f`", "fly: up / down", {key('r', Action::kRise), key('f', Action::kSink)}},
      {"arrow keys",
       "turn (both cameras), 90 degrees a second",
       {special(SpecialKey::kLeft, Action::kTurnLeft), special(SpecialKey::kRight, Action::kTurnRight),
        special(SpecialKey::kUp, Action::kTurnUp), special(SpecialKey::kDown, Action::kTurnDown)}},
      toggle("`m`", 'm', "wireframe / filled", "wireframe", &RenderOptions::wireframe),
      toggle("`x`", 'x', "axes on / off", "axes", &RenderOptions::axes),
      toggle("`k`", 'k', "Catmull-Rom paths on / off", "paths", &RenderOptions::curves),
      toggle("`b`", 'b', "back-face culling on / off", "back-face culling", &RenderOptions::cull_back_faces,
             "cull back faces"),
      toggle("`l`", 'l', "lighting on / off", "lighting", &RenderOptions::lighting),
      toggle("`t`", 't', "textures on / off", "textures", &RenderOptions::textures),
      toggle("`g`", 'g',
             "view-frustum culling on / off (on at start; the picture is the same, the title counts culled models)",
             "frustum culling", &RenderOptions::frustum_culling),
      {"space", "pause / resume the scene clock", {key(' ', Action::kPause)}, "play"},
      {"`.` (or `>`) / `,` (or `<`)",
       "clock twice as fast / half as fast (1/64 to 64)",
       {key('.', Action::kFaster), key('>', Action::kFaster), key(',', Action::kSlower), key('<', Action::kSlower)},
       "speed"},
      {"`v`", "clock forwards / backwards", {key('v', Action::kReverse)}, "backwards"},
      {"`p`",
       "save `screenshot-NNN.png` in the working folder: the 3D view alone, at the view's size (not "
       "the panel; the terminal says so)",
       {key('p', Action::kScreenshot)}},
      {"`u`", "the panel on / off", {key('u', Action::kPanel)}},
      {"left click", "select the model under the cursor (on empty space: clear the selection)", {}},
      {"`o`", "follow the selection with the orbit camera on / off", {key('o', Action::kFollow)}, "follow selection"},
  };
}

template <typename Match>
std::optional<Bound> find_binding(Match match) {
  for (const Command& c : commands())
    for (const KeyBinding& b : c.bindings)
      if (match(b)) return Bound{&c, b.action};
  return std::nullopt;
}

std::string without_backticks(const char* text) {
  std::string out(text);
  out.erase(std::remove(out.begin(), out.end(), '`'), out.end());
  return out;
}

}  // namespace

bool is_held(Action a) {
  switch (a) {
    case Action::kForward: case Action::kBack: case Action::kLeft: case Action::kRight:
    case Action::kRise: case Action::kSink:
    case Action::kTurnLeft: case Action::kTurnRight: case Action::kTurnUp: case Action::kTurnDown:
      return true;
    default: return false;
  }
}

const std::vector<Command>& commands() {
  static const std::vector<Command> table = make_table();
  return table;
}

std::optional<Bound> bound_to(char k) {
  return find_binding([k](const KeyBinding& b) { return b.special == SpecialKey::kNone && b.key == k; });
}

std::optional<Bound> bound_to(SpecialKey k) {
  return find_binding([k](const KeyBinding& b) { return b.special != SpecialKey::kNone && b.special == k; });
}

const Command& command_for(Action action) {
  const auto found = find_binding([action](const KeyBinding& b) { return b.action == action; });
  if (!found) throw std::logic_error("no command does this action");
  return *found->command;
}

std::string key_label(const KeyBinding& b) {
  if (b.special == SpecialKey::kF1) return "F1";
  if (b.key == ' ') return "space";
  if (b.key == 27) return "Esc";
  return std::string(1, b.key);
}

std::string key_label(const Command& command) { return key_label(command.bindings.at(0)); }

std::string key_label(Action action) {
  for (const KeyBinding& b : command_for(action).bindings)
    if (b.action == action) return key_label(b);
  return "?";
}

std::string plain_help(const Command& command) { return without_backticks(command.help); }

std::string panel_label(const Command& command) {
  return std::string(command.panel_text ? command.panel_text : command.name) + " (" + key_label(command) + ")";
}

std::vector<const Command*> switch_commands() {
  std::vector<const Command*> out;
  for (const Command& c : commands())
    if (c.option) out.push_back(&c);
  return out;
}

const Command& switch_for(bool RenderOptions::*option) {
  for (const Command& c : commands())
    if (c.option == option) return c;
  throw std::logic_error("no command flips this switch");
}

std::string commands_text() {
  std::size_t column = 0;
  for (const Command& c : commands()) column = std::max(column, without_backticks(c.keys).size());
  std::string out = "keys:\n";
  for (const Command& c : commands()) {
    const std::string keys = without_backticks(c.keys);
    out += "  " + keys + std::string(column + 2 - keys.size(), ' ') + without_backticks(c.help) + "\n";
  }
  return out;
}

std::string commands_markdown() {
  std::string out = "| keys | action |\n|---|---|\n";
  for (const Command& c : commands()) out += std::string("| ") + c.keys + " | " + c.help + " |\n";
  return out;
}

}  // namespace cg::view
