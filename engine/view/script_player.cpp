#include "view/script_player.hpp"

#include <cstdio>

#include "cg/text.hpp"

namespace cg::view {

ScriptPlayer::ScriptPlayer(std::vector<ScriptStep> steps, std::string name)
    : steps_(std::move(steps)), name_(std::move(name)) {}

ScriptPlayer::FrameWork ScriptPlayer::run(Host& host) {
  FrameWork work;
  while (!finished()) {
    const bool from_pending = !pending_.empty();
    const ScriptStep step = from_pending ? pending_.front() : steps_[next_];
    auto consume = [&] {
      if (from_pending) pending_.pop_front();
      else ++next_;
    };
    switch (step.kind) {
      case ScriptStep::Kind::kEvent:
        consume();
        host.dispatch(step.event);
        break;
      case ScriptStep::Kind::kAdvance:
        consume();
        host.advance(step.seconds);
        return work;
      case ScriptStep::Kind::kScreenshot:
        consume();
        work.screenshot = step.path;
        work.screenshot_line = step.line;
        return work;
      case ScriptStep::Kind::kQuit:
        consume();
        work.quit = true;
        return work;
      case ScriptStep::Kind::kClickPanel: {
        consume();
        const auto at = host.panel_control(step.label);
        if (!at) {
          work.error = where(step) + ": the panel shows no control " + quoted(step.label) +
                       " (is the panel on, and its section open?)";
          return work;
        }
        const std::vector<ScriptStep> click = click_steps(at->first, at->second, step.line);
        pending_.insert(pending_.begin(), click.begin(), click.end());
        break;
      }
      case ScriptStep::Kind::kWaitReload: {
        // Satisfied by any reload the script has not waited for yet, once no other is pending.
        if (host.reload_outcomes() > reloads_seen_ && !host.reload_pending()) {
          reloads_seen_ = host.reload_outcomes();
          waiting_since_.reset();
          consume();
          break;
        }
        if (!waiting_since_) waiting_since_ = host.now();
        if (host.now() - *waiting_since_ > step.seconds) {
          char limit[32];
          std::snprintf(limit, sizeof limit, "%g", step.seconds);
          work.error = where(step) + ": no reload of the scene within " + limit + " s";
          return work;
        }
        return work;  // draw a frame and look again
      }
    }
  }
  return work;
}

}  // namespace cg::view
