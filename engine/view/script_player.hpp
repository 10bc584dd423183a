#pragma once
// Replays an input script in the window, frame by frame. The player holds no GL: the window is
// its Host, and the tests drive it with a fake one.
//
// Contract: run() is called once per drawn frame; it carries out steps until one needs a frame
// drawn (advance, screenshot, the frames inside a click, a wait-reload still waiting) and says
// what to do with that frame. Events go to Host::dispatch in script order.
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "view/input_script.hpp"

namespace cg::view {

class ScriptPlayer {
 public:
  class Host {
   public:
    virtual ~Host() = default;
    // An input event, as if the user had made it (the panel first, then the viewer).
    virtual void dispatch(const InputEvent& event) = 0;
    // Let `seconds` of wall time pass for the viewer (clock and held keys).
    virtual void advance(double seconds) = 0;
    // The window pixel at the middle of the panel control labelled `label` as last drawn.
    virtual std::optional<std::pair<int, int>> panel_control(const std::string& label) const = 0;
    // Reloads that changed what the window shows (view::LiveReload::outcomes), and whether one
    // is waiting to run.
    virtual int reload_outcomes() const = 0;
    virtual bool reload_pending() const = 0;
    // Real (wall-clock) seconds, any origin.
    virtual double now() const = 0;
  };

  struct FrameWork {
    std::optional<std::string> screenshot;  // save the drawn frame here
    int screenshot_line = 0;                // the script line asking for it
    bool quit = false;                      // close the window after this frame
    std::string error;                      // "script:line: ...": the script cannot go on
  };

  ScriptPlayer(std::vector<ScriptStep> steps, std::string name);

  FrameWork run(Host& host);
  bool finished() const { return next_ >= steps_.size() && pending_.empty(); }

 private:
  std::string where(const ScriptStep& step) const { return name_ + ":" + std::to_string(step.line); }

  std::vector<ScriptStep> steps_;
  std::string name_;
  std::size_t next_ = 0;
  std::deque<ScriptStep> pending_;  // steps a click-panel expanded into, run before steps_[next_]
  int reloads_seen_ = 0;            // reload outcomes that a wait-reload has already consumed
  std::optional<double> waiting_since_;
};

}  // namespace cg::view
