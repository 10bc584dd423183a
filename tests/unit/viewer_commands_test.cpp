// The viewer's commands are one table (view/commands.hpp): the key handler, the `h` text, the
// panel and docs/engine.md read it. These tests keep the readers that are text from drifting.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include "support/paths.hpp"
#include "view/commands.hpp"
#include "view/viewer.hpp"

namespace {

using cg::view::Action;
using cg::view::Command;
using cg::view::InputEvent;

std::string docs_engine_md() {
  std::ifstream in(cg::test::source_dir() + "/docs/engine.md");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The Markdown table that starts with `header` in `text`: its lines up to the first that is not
// a table row.
std::string table_at(const std::string& text, const std::string& header) {
  const auto at = text.find("\n" + header + "\n");
  if (at == std::string::npos) return {};
  std::istringstream lines(text.substr(at + 1));
  std::string out;
  for (std::string line; std::getline(lines, line) && !line.empty() && line[0] == '|';) out += line + "\n";
  return out;
}

}  // namespace

TEST(ViewerCommands, docs_key_list_is_the_tables_rendering) {
  const std::string docs = table_at(docs_engine_md(), "| keys | action |");
  ASSERT_FALSE(docs.empty()) << "docs/engine.md has no \"| keys | action |\" table";
  EXPECT_EQ(docs, cg::view::commands_markdown())
      << "docs/engine.md's key list differs from view/commands.cpp's table; paste the table's rendering:\n"
      << cg::view::commands_markdown();
}

TEST(ViewerCommands, help_text_has_every_row) {
  const std::string text = cg::view::commands_text();
  for (const Command& c : cg::view::commands()) {
    EXPECT_NE(text.find(cg::view::plain_help(c)), std::string::npos) << c.keys;
  }
  EXPECT_EQ(text.find('`'), std::string::npos) << "the terminal shows no Markdown";
  for (char ch : text) EXPECT_GE(static_cast<signed char>(ch), 0) << "ASCII only, for any terminal's locale";
}

TEST(ViewerCommands, every_key_is_bound_once) {
  std::set<std::pair<char, cg::view::SpecialKey>> seen;
  for (const Command& c : cg::view::commands())
    for (const cg::view::KeyBinding& b : c.bindings)
      EXPECT_TRUE(seen.insert({b.key, b.special}).second) << c.keys << ": a key bound twice";
}

// Each drawing switch's key flips its option and names it in the message, as the panel labels it.
TEST(ViewerCommands, each_switch_key_flips_the_option_the_panel_shows) {
  ASSERT_EQ(cg::view::switch_commands().size(), 7u);
  for (const Command* c : cg::view::switch_commands()) {
    cg::view::Viewer v(cg::scene::Camera{}, cg::render::RenderOptions{}, 0.0, 64, 64);
    const bool before = v.options().*c->option;
    v.handle(InputEvent::key_event(c->bindings.at(0).key, true));
    EXPECT_NE(v.options().*c->option, before) << c->name;
    EXPECT_EQ(v.take_message(), std::string(c->name) + (before ? " off" : " on"));
    EXPECT_EQ(&cg::view::switch_for(c->option), c);
  }
  EXPECT_EQ(cg::view::panel_label(cg::view::switch_for(&cg::render::RenderOptions::wireframe)), "wireframe (m)");
  EXPECT_EQ(cg::view::panel_label(cg::view::switch_for(&cg::render::RenderOptions::cull_back_faces)),
            "cull back faces (b)");
}

// Every panel control a command has is a label input scripts' click-panel takes, as docs list them.
TEST(ViewerCommands, docs_list_every_panel_control_for_click_panel) {
  const std::string docs = docs_engine_md();
  const auto row = docs.find("| `click-panel LABEL` |");
  ASSERT_NE(row, std::string::npos);
  const std::string line = docs.substr(row, docs.find('\n', row) - row);
  for (const Command& c : cg::view::commands()) {
    if (!c.name) continue;
    EXPECT_NE(line.find(std::string("`") + c.name + "`"), std::string::npos) << c.name;
  }
}

TEST(ViewerCommands, key_labels) {
  EXPECT_EQ(cg::view::key_label(Action::kPause), "space");
  EXPECT_EQ(cg::view::key_label(Action::kQuit), "Esc");
  EXPECT_EQ(cg::view::key_label(Action::kHelp), "h");
  EXPECT_EQ(cg::view::key_label(Action::kSlower), ",");
  ASSERT_TRUE(cg::view::bound_to(cg::view::SpecialKey::kF1));
  EXPECT_EQ(cg::view::bound_to(cg::view::SpecialKey::kF1)->action, Action::kHelp);
  EXPECT_FALSE(cg::view::bound_to('z'));
  EXPECT_FALSE(cg::view::bound_to(cg::view::SpecialKey::kCtrl));
}
