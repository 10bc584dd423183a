// The window's script replay against a fake window: what reaches the viewer, frame by frame.
#include <gtest/gtest.h>

#include "cg/error.hpp"
#include "view/input_script.hpp"
#include "view/script_player.hpp"

namespace {

using cg::view::InputEvent;
using cg::view::ScriptPlayer;

struct FakeWindow : ScriptPlayer::Host {
  std::vector<InputEvent> events;
  double advanced = 0.0;
  int frames = 0;
  int reloads = 0;
  bool pending = false;
  double clock = 0.0;
  std::optional<std::pair<int, int>> control;

  void dispatch(const InputEvent& e) override { events.push_back(e); }
  void advance(double s) override { advanced += s; }
  std::optional<std::pair<int, int>> panel_control(const std::string& label) const override {
    return label == "wireframe" ? control : std::nullopt;
  }
  int reload_outcomes() const override { return reloads; }
  bool reload_pending() const override { return pending; }
  double now() const override { return clock; }
};

ScriptPlayer player(const std::string& text) {
  return ScriptPlayer(cg::view::parse_input_script(text, "s.txt"), "s.txt");
}

// Runs frames until the script finishes or `limit` frames pass.
std::vector<ScriptPlayer::FrameWork> run_all(ScriptPlayer& p, FakeWindow& w, int limit = 100) {
  std::vector<ScriptPlayer::FrameWork> out;
  while (!p.finished() && limit-- > 0) {
    out.push_back(p.run(w));
    ++w.frames;
    if (!out.back().error.empty() || out.back().quit) break;
  }
  return out;
}

TEST(ScriptPlayer, a_click_is_a_move_a_press_and_a_release_each_a_frame_apart) {
  FakeWindow w;
  auto p = player("click 40 50\n");
  EXPECT_EQ(p.run(w).screenshot, std::nullopt);
  ASSERT_EQ(w.events.size(), 1u);
  EXPECT_EQ(w.events[0].type, InputEvent::Type::kMouseMove);
  p.run(w);
  ASSERT_EQ(w.events.size(), 2u);
  EXPECT_EQ(w.events[1].type, InputEvent::Type::kMouseButton);
  EXPECT_TRUE(w.events[1].down);
  p.run(w);
  ASSERT_EQ(w.events.size(), 3u);
  EXPECT_FALSE(w.events[2].down);
  EXPECT_EQ(w.events[2].x, 40);
  EXPECT_EQ(w.events[2].y, 50);
  EXPECT_EQ(w.advanced, 0.0) << "a click lets no scene time pass";
}

TEST(ScriptPlayer, click_panel_clicks_where_the_control_was_drawn) {
  FakeWindow w;
  w.control = std::make_pair(120, 330);
  auto p = player("click-panel wireframe\nscreenshot a.png\n");
  const auto work = run_all(p, w);
  ASSERT_EQ(w.events.size(), 3u);
  for (const InputEvent& e : w.events) EXPECT_EQ(std::make_pair(e.x, e.y), *w.control);
  EXPECT_EQ(work.back().screenshot, "a.png");
}

TEST(ScriptPlayer, click_panel_on_a_control_not_shown_stops_the_script) {
  FakeWindow w;
  auto p = player("\nclick-panel no such thing\n");
  const auto work = run_all(p, w);
  ASSERT_FALSE(work.empty());
  EXPECT_NE(work.back().error.find("s.txt:2: the panel shows no control \"no such thing\""), std::string::npos)
      << work.back().error;
}

TEST(ScriptPlayer, wait_reload_draws_frames_until_a_reload_has_finished) {
  FakeWindow w;
  auto p = player("wait-reload 5\nscreenshot after.png\n");
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(p.run(w).screenshot);
  w.reloads = 1;
  w.pending = true;  // another change already waits: not settled yet
  EXPECT_FALSE(p.run(w).screenshot);
  w.pending = false;
  EXPECT_EQ(p.run(w).screenshot, "after.png");
}

TEST(ScriptPlayer, each_wait_reload_needs_a_reload_of_its_own) {
  FakeWindow w;
  w.reloads = 1;
  auto p = player("wait-reload 5\nwait-reload 5\nscreenshot after.png\n");
  EXPECT_FALSE(p.run(w).screenshot);  // the first is satisfied, the second waits
  EXPECT_FALSE(p.run(w).screenshot);
  w.reloads = 2;
  EXPECT_EQ(p.run(w).screenshot, "after.png");
}

TEST(ScriptPlayer, wait_reload_gives_up_after_its_seconds) {
  FakeWindow w;
  auto p = player("wait-reload 2\n");
  EXPECT_EQ(p.run(w).error, "");
  w.clock = 2.5;
  EXPECT_EQ(p.run(w).error, "s.txt:1: no reload of the scene within 2 s");
}

TEST(ScriptPlayer, new_commands_reject_bad_arguments_with_their_line) {
  for (const char* bad : {"click 1\n", "move a b\n", "wait-reload 0\n", "wait-reload\n", "click-panel\n"}) {
    try {
      cg::view::parse_input_script(bad, "s.txt");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const cg::UserError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("s.txt:1: ", 0), 0u) << e.what();
    }
  }
}

}  // namespace
