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
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    const auto hash = raw.find('#');
    std::istringstream words(std::string(trim(raw.substr(0, hash))));
    std::string command;
    if (!(words >> command)) continue;
    std::vector<std::string> args;
    for (std::string w; words >> w;) args.push_back(w);
    const SourcePos where{name, line};
    auto need = [&](std::size_t n, const char* shape) {
      if (args.size() != n) throw UserError(where, command + " takes " + shape);
    };
    auto number = [&](const std::string& s) {
      auto v = parse_double(s);
      if (!v) throw UserError(where, "expected a number, got " + quoted(s));
      return *v;
    };
    auto integer = [&](const std::string& s) {
      auto v = parse_int(s);
      if (!v || *v < -100000 || *v > 100000) throw UserError(where, "expected a pixel coordinate, got " + quoted(s));
      return static_cast<int>(*v);
    };
    auto push_event = [&](const InputEvent& e) {
      ScriptStep s;
      s.event = e, s.line = line;
      steps.push_back(s);
    };
    if (steps.size() >= kMaxScriptSteps)
      throw UserError(where, "the script has more than " + grouped(kMaxScriptSteps) + " steps");
    if (command == "key" || command == "press" || command == "release") {
      need(1, "one key name (a letter or digit, space, esc, enter, backspace, tab, left, right, up, "
              "down, f1, ctrl, shift)");
      KeyName k;
      if (!parse_key(args[0], k)) throw UserError(where, "unknown key " + quoted(args[0]));
      if (command != "release") push_event(key_event(k, true));
      if (command != "press") push_event(key_event(k, false));
    } else if (command == "drag") {
      need(4, "x0 y0 x1 y1");
      const int x0 = integer(args[0]), y0 = integer(args[1]), x1 = integer(args[2]), y1 = integer(args[3]);
      // The pointer gets there first, a frame before the button goes down, as a hand's does: the
      // panel decides whether it keeps a press from where the pointer was at the last frame. A
      // frame between each step, so the panel sees the press where it was (its edge, a slider).
      push_event(InputEvent::mouse_move(x0, y0));
      steps.push_back(frame_step(line));
      push_event(InputEvent::mouse_button(MouseButton::kLeft, true, x0, y0));
      steps.push_back(frame_step(line));
      push_event(InputEvent::mouse_move(x1, y1));
      steps.push_back(frame_step(line));
      push_event(InputEvent::mouse_button(MouseButton::kLeft, false, x1, y1));
    } else if (command == "move") {
      need(2, "x y");
      push_event(InputEvent::mouse_move(integer(args[0]), integer(args[1])));
    } else if (command == "click") {
      need(2, "x y");
      for (const ScriptStep& s : click_steps(integer(args[0]), integer(args[1]), line)) steps.push_back(s);
    } else if (command == "click-panel") {
      if (args.empty()) throw UserError(where, "click-panel takes the label of a panel control");
      ScriptStep s;
      s.kind = ScriptStep::Kind::kClickPanel, s.line = line;
      for (const std::string& w : args) s.label += (s.label.empty() ? "" : " ") + w;
      steps.push_back(s);
    } else if (command == "wait-reload") {
      need(1, "the most seconds to wait");
      ScriptStep s;
      s.kind = ScriptStep::Kind::kWaitReload, s.seconds = number(args[0]), s.line = line;
      if (s.seconds <= 0 || s.seconds > 3600) throw UserError(where, "wait-reload needs seconds in (0, 3600]");
      steps.push_back(s);
    } else if (command == "wheel") {
      need(1, "a step count (+ zooms in)");
      const int steps_count = integer(args[0]);
      if (steps_count < -kMaxWheelSteps || steps_count > kMaxWheelSteps)
        throw UserError(where, "wheel needs a step count in -" + std::to_string(kMaxWheelSteps) + ".." +
                                   std::to_string(kMaxWheelSteps) + ", got " + quoted(args[0]));
      for (int i = 0; i < (steps_count < 0 ? -steps_count : steps_count); ++i)
        push_event(InputEvent::wheel_event(steps_count > 0 ? 1 : -1));
    } else if (command == "resize") {
      need(2, "width height");
      const int w = integer(args[0]), h = integer(args[1]);
      // 0 is what a minimised window reports.
      if (w < 0 || h < 0 || w > kMaxScriptWindowSide || h > kMaxScriptWindowSide)
        throw UserError(where, "resize needs a width and height in 0.." + std::to_string(kMaxScriptWindowSide) +
                                   ", got " + quoted(args[0]) + " " + quoted(args[1]));
      push_event(InputEvent::resize(w, h));
    } else if (command == "advance") {
      need(1, "seconds");
      ScriptStep s;
      s.kind = ScriptStep::Kind::kAdvance, s.seconds = number(args[0]), s.line = line;
      if (s.seconds < 0 || s.seconds > 1e6) throw UserError(where, "advance needs seconds in [0, 1e6]");
      steps.push_back(s);
    } else if (command == "screenshot") {
      need(1, "a PNG file name");
      const engine::OutputFormat* format = engine::output_format_of(args[0]);
      if (!(format && format->extension == ".png") && !engine::written_in_place(args[0]))
        throw UserError(where, "screenshot needs a file name ending in .png, got " + quoted(args[0]));
      ScriptStep s;
      s.kind = ScriptStep::Kind::kScreenshot, s.path = args[0], s.line = line;
      steps.push_back(s);
    } else if (command == "quit") {
      need(0, "no arguments");
      ScriptStep s;
      s.kind = ScriptStep::Kind::kQuit, s.line = line;
      steps.push_back(s);
    } else {
      throw UserError(where, "unknown script command " + quoted(command) +
                                 " (key, press, release, move, click, drag, wheel, resize, advance, screenshot, "
                                 "click-panel, wait-reload, quit)");
    }
  }
  return steps;
}

}  // namespace cg::view
