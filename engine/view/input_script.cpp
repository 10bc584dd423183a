#include "view/input_script.hpp"

#include <sstream>

#include "cg/error.hpp"
#include "cg/text.hpp"
#include "output/output_names.hpp"

namespace cg::view {

namespace {

struct KeyName {
  bool special = false;
  char key = 0;
  SpecialKey special_key = SpecialKey::kNone;
};

bool parse_key(const std::string& word, KeyName& out) {
  static const std::pair<const char*, SpecialKey> specials[] = {
      {"left", SpecialKey::kLeft}, {"right", SpecialKey::kRight}, {"up", SpecialKey::kUp},
      {"down", SpecialKey::kDown}, {"f1", SpecialKey::kF1}, {"ctrl", SpecialKey::kCtrl},
      {"shift", SpecialKey::kShift}};
  for (const auto& [name, key] : specials)
    if (iequals(word, name)) return out = {true, 0, key}, true;
  if (iequals(word, "space")) return out = {false, ' ', SpecialKey::kNone}, true;
  if (iequals(word, "esc") || iequals(word, "escape")) return out = {false, 27, SpecialKey::kNone}, true;
  if (iequals(word, "enter") || iequals(word, "return")) return out = {false, 13, SpecialKey::kNone}, true;
  if (iequals(word, "backspace")) return out = {false, 8, SpecialKey::kNone}, true;
  if (iequals(word, "tab")) return out = {false, 9, SpecialKey::kNone}, true;
  if (word.size() == 1) {
    char c = word[0];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return out = {false, c, SpecialKey::kNone}, true;
  }
  return false;
}

InputEvent key_event(const KeyName& k, bool down) {
  return k.special ? InputEvent::special_event(k.special_key, down) : InputEvent::key_event(k.key, down);
}

ScriptStep frame_step(int line) {
  ScriptStep s;
  s.kind = ScriptStep::Kind::kAdvance, s.seconds = 0.0, s.line = line;
  return s;
}

ScriptStep event_step(const InputEvent& e, int line) {
  ScriptStep s;
  s.event = e, s.line = line;
  return s;
}

// One line of a script: its command, its arguments and where it stands, with the argument
// readers every step shares (each throws UserError at the line).
struct ScriptLine {
  std::string command;
  std::vector<std::string> args;
  SourcePos where;
  int line = 0;

  void need(std::size_t n, const char* shape) const {
    if (args.size() != n) throw UserError(where, command + " takes " + shape);
  }
  double number(std::size_t i) const {
    auto v = parse_double(args[i]);
    if (!v) throw UserError(where, "expected a number, got " + quoted(args[i]));
    return *v;
  }
  int integer(std::size_t i) const {
    auto v = parse_int(args[i]);
    if (!v || *v < -100000 || *v > 100000)
      throw UserError(where, "expected a pixel coordinate, got " + quoted(args[i]));
    return static_cast<int>(*v);
  }
  ScriptStep step(ScriptStep::Kind kind) const {
    ScriptStep s;
    s.kind = kind, s.line = line;
    return s;
  }
};

using Steps = std::vector<ScriptStep>;

// key, press, release: a key down and up, down, or up.
void key_steps(const ScriptLine& l, Steps& steps) {
  l.need(1, "one key name (a letter or digit, space, esc, enter, backspace, tab, left, right, up, "
            "down, f1, ctrl, shift)");
  KeyName k;
  if (!parse_key(l.args[0], k)) throw UserError(l.where, "unknown key " + quoted(l.args[0]));
  if (l.command != "release") steps.push_back(event_step(key_event(k, true), l.line));
  if (l.command != "press") steps.push_back(event_step(key_event(k, false), l.line));
}

void move_steps(const ScriptLine& l, Steps& steps) {
  l.need(2, "x y");
  steps.push_back(event_step(InputEvent::mouse_move(l.integer(0), l.integer(1)), l.line));
}

void click_line_steps(const ScriptLine& l, Steps& steps) {
  l.need(2, "x y");
  for (const ScriptStep& s : click_steps(l.integer(0), l.integer(1), l.line)) steps.push_back(s);
}

void drag_steps(const ScriptLine& l, Steps& steps) {
  l.need(4, "x0 y0 x1 y1");
  const int x0 = l.integer(0), y0 = l.integer(1), x1 = l.integer(2), y1 = l.integer(3);
  // The pointer gets there first, a frame before the button goes down, as a hand's does: the
  // panel decides whether it keeps a press from where the pointer was at the last frame. A
  // frame between each step, so the panel sees the press where it was (its edge, a slider).
  steps.push_back(event_step(InputEvent::mouse_move(x0, y0), l.line));
  steps.push_back(frame_step(l.line));
  steps.push_back(event_step(InputEvent::mouse_button(MouseButton::kLeft, true, x0, y0), l.line));
  steps.push_back(frame_step(l.line));
  steps.push_back(event_step(InputEvent::mouse_move(x1, y1), l.line));
  steps.push_back(frame_step(l.line));
  steps.push_back(event_step(InputEvent::mouse_button(MouseButton::kLeft, false, x1, y1), l.line));
}

void wheel_steps(const ScriptLine& l, Steps& steps) {
  l.need(1, "a step count (+ zooms in)");
  const int count = l.integer(0);
  if (count < -kMaxWheelSteps || count > kMaxWheelSteps)
    throw UserError(l.where, "wheel needs a step count in -" + std::to_string(kMaxWheelSteps) + ".." +
                                 std::to_string(kMaxWheelSteps) + ", got " + quoted(l.args[0]));
  for (int i = 0; i < (count < 0 ? -count : count); ++i)
    steps.push_back(event_step(InputEvent::wheel_event(count > 0 ? 1 : -1), l.line));
}

void resize_steps(const ScriptLine& l, Steps& steps) {
  l.need(2, "width height");
  const int w = l.integer(0), h = l.integer(1);
  // 0 is what a minimised window reports.
  if (w < 0 || h < 0 || w > kMaxScriptWindowSide || h > kMaxScriptWindowSide)
    throw UserError(l.where, "resize needs a width and height in 0.." + std::to_string(kMaxScriptWindowSide) +
                                 ", got " + quoted(l.args[0]) + " " + quoted(l.args[1]));
  steps.push_back(event_step(InputEvent::resize(w, h), l.line));
}

void advance_steps(const ScriptLine& l, Steps& steps) {
  l.need(1, "seconds");
  ScriptStep s = l.step(ScriptStep::Kind::kAdvance);
  s.seconds = l.number(0);
  if (s.seconds < 0 || s.seconds > 1e6) throw UserError(l.where, "advance needs seconds in [0, 1e6]");
  steps.push_back(s);
}

void screenshot_steps(const ScriptLine& l, Steps& steps) {
  l.need(1, "a PNG file name");
  const engine::OutputFormat* format = engine::output_format_of(l.args[0]);
  if (!(format && format->extension == ".png") && !engine::written_in_place(l.args[0]))
    throw UserError(l.where, "screenshot needs a file name ending in .png, got " + quoted(l.args[0]));
  ScriptStep s = l.step(ScriptStep::Kind::kScreenshot);
  s.path = l.args[0];
  steps.push_back(s);
}

void click_panel_steps(const ScriptLine& l, Steps& steps) {
  if (l.args.empty()) throw UserError(l.where, "click-panel takes the label of a panel control");
  ScriptStep s = l.step(ScriptStep::Kind::kClickPanel);
  for (const std::string& w : l.args) s.label += (s.label.empty() ? "" : " ") + w;
  steps.push_back(s);
}

void wait_reload_steps(const ScriptLine& l, Steps& steps) {
  l.need(1, "the most seconds to wait");
  ScriptStep s = l.step(ScriptStep::Kind::kWaitReload);
  s.seconds = l.number(0);
  if (s.seconds <= 0 || s.seconds > 3600) throw UserError(l.where, "wait-reload needs seconds in (0, 3600]");
  steps.push_back(s);
}

void quit_steps(const ScriptLine& l, Steps& steps) {
  l.need(0, "no arguments");
  steps.push_back(l.step(ScriptStep::Kind::kQuit));
}

// Every command a script line may start with, in the order the unknown-command message lists them.
struct ScriptCommand {
  const char* name;
  void (*append)(const ScriptLine&, Steps&);
};
constexpr ScriptCommand kScriptCommands[] = {
    {"key", key_steps},
    {"press", key_steps},
    {"release", key_steps},
    {"move", move_steps},
    {"click", click_line_steps},
    {"drag", drag_steps},
    {"wheel", wheel_steps},
    {"resize", resize_steps},
    {"advance", advance_steps},
    {"screenshot", screenshot_steps},
    {"click-panel", click_panel_steps},
    {"wait-reload", wait_reload_steps},
    {"quit", quit_steps},
};

const ScriptCommand& script_command(const ScriptLine& l) {
  for (const ScriptCommand& c : kScriptCommands)
    if (l.command == c.name) return c;
  std::string known;
  for (const ScriptCommand& c : kScriptCommands) known += (known.empty() ? "" : ", ") + std::string(c.name);
  throw UserError(l.where, "unknown script command " + quoted(l.command) + " (" + known + ")");
}

// The line's words without its comment; false for a line with none.
bool split_line(const std::string& raw, ScriptLine& out) {
  std::istringstream words(std::string(trim(raw.substr(0, raw.find('#')))));
  if (!(words >> out.command)) return false;
  out.args.clear();
  for (std::string w; words >> w;) out.args.push_back(w);
  return true;
}

}  // namespace

std::vector<ScriptStep> click_steps(int x, int y, int line) {
  return {event_step(InputEvent::mouse_move(x, y), line), frame_step(line),
          event_step(InputEvent::mouse_button(MouseButton::kLeft, true, x, y), line), frame_step(line),
          event_step(InputEvent::mouse_button(MouseButton::kLeft, false, x, y), line), frame_step(line),
          frame_step(line)};
}

std::vector<ScriptStep> parse_input_script(const std::string& text, const std::string& name) {
  std::vector<ScriptStep> steps;
  std::istringstream in(text);
  std::string raw;
  ScriptLine l;
  while (std::getline(in, raw)) {
    ++l.line;
    if (!split_line(raw, l)) continue;
    l.where = SourcePos{name, l.line};
    if (steps.size() >= kMaxScriptSteps)
      throw UserError(l.where, "the script has more than " + grouped(kMaxScriptSteps) + " steps");
    script_command(l).append(l, steps);
  }
  return steps;
}

}  // namespace cg::view
