// Live reload in the real window under Xvfb: the test edits the files while the engine runs its
// script (which waits for the reload with wait-reload), the way editors save: a new file renamed
// over the old one, or the old one rewritten in place.
#include <gtest/gtest.h>

#include "cg/model_io.hpp"
#include "primitives/primitives.hpp"
#include "window/window_session.hpp"

namespace {

using cg::test::differing;
using cg::test::kPanelArea;
using cg::test::kSceneArea;

constexpr const char* kSunColour = "R=\"220\" G=\"60\" B=\"40\"";
constexpr const char* kGreenSun = "R=\"40\" G=\"200\" B=\"60\"";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Shell: wait (at most 30 s) until `file` exists in the working folder.
std::string await(const std::string& file) {
  return "n=0; while [ ! -f " + file + " ] && [ $n -lt 600 ]; do sleep 0.05; n=$((n+1)); done; ";
}

// Shell: replace `target` by `source`'s content, as an editor saves.
std::string save(const std::string& source, const std::string& target, bool rename_over) {
  return rename_over ? "cp " + source + " ." + target + ".new && mv ." + target + ".new " + target + "; "
                     : "cat " + source + " > " + target + "; ";
}

class LiveReload : public cg::test::WindowSession {
 protected:
  // Runs the engine on scene.xml with `script`, doing `edits` (shell) meanwhile.
  cg::test::ProcessResult run_editing(const std::string& script, const std::string& edits) {
    cg::test::write_text(folder_ + "/script.txt", script);
    return under_xvfb({"/bin/sh", "-c",
                       std::string("'") + CG_ENGINE_EXE + "' scene.xml --script script.txt & pid=$!; " + edits +
                           "wait $pid"});
  }
};

// The camera turned and 0.7 s of scene time before the edit; both must survive the reload.
const char* kTurnAndWait = "drag 700 300 740 290\nadvance 0.7\n";

class SceneEdit : public LiveReload, public ::testing::WithParamInterface<bool> {};

TEST_P(SceneEdit, changes_the_frame_and_keeps_the_camera_and_the_time) {
  const bool rename_over = GetParam();
  copy_window_scene("planets");
  const std::string edited = replaced(cg::test::read_text(folder_ + "/scene.xml"), kSunColour, kGreenSun);
  cg::test::write_text(folder_ + "/edited.xml", edited);

  auto r = run_editing(std::string(kTurnAndWait) + "screenshot before.png\nwait-reload 20\nscreenshot after.png\nquit\n",
                       await("before.png") + save("edited.xml", "scene.xml", rename_over));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("reloaded scene.xml"), std::string::npos) << r.out;

  // The edited file from the start, with the same turn and time.
  r = run_script("edited.xml", std::string(kTurnAndWait) + "screenshot fresh.png\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cg::Image before = shot("before.png"), after = shot("after.png"), fresh = shot("fresh.png");
  EXPECT_GT(differing(before, after, kSceneArea), 500) << "the sun turned green";
  EXPECT_EQ(differing(after, fresh, kSceneArea), 0) << "same camera, same time as before the edit";
}

INSTANTIATE_TEST_SUITE_P(Saves, SceneEdit, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "renamed_over" : "written_in_place"; });

TEST_F(LiveReload, a_model_file_renamed_over_changes_the_frame) {
  copy_window_scene("planets");
  // sphere.3d resolves to sphere.3d.indexed; the new content is a cube.
  cg::write_model_file(folder_ + "/cube.tmp", cg::primitives::box(1.6f, 1), cg::ModelFormat::kIndexed);
  auto r = run_editing("advance 0\nscreenshot before.png\nwait-reload 20\nscreenshot after.png\nquit\n",
                       await("before.png") + "mv cube.tmp sphere.3d.indexed; ");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("reloaded"), std::string::npos) << r.out;
  r = run_script("scene.xml", "advance 0\nscreenshot fresh.png\nquit\n", {}, "fresh.txt");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(differing(shot("before.png"), shot("after.png"), kSceneArea), 500) << "spheres became cubes";
  EXPECT_EQ(differing(shot("after.png"), shot("fresh.png"), kSceneArea), 0);
}

TEST_F(LiveReload, a_texture_file_renamed_over_changes_the_frame) {
  const std::string scene = copy_window_scene("planets");
  const std::string textured =
      replaced(cg::test::read_text(scene), "<model file=\"sphere.3d\"><color>", "<model file=\"sphere.3d\"><texture file=\"checker.png\"/><color>");
  cg::test::write_text(scene, textured);
  cg::Image green;  // the new texture: plain green
  green.width = green.height = 8;
  for (int i = 0; i < 64; ++i) green.pixels.insert(green.pixels.end(), {30, 220, 60, 255});
  cg::write_png(folder_ + "/green.tmp.png", green);
  auto r = run_editing("advance 0\nscreenshot before.png\nwait-reload 20\nscreenshot after.png\nquit\n",
                       await("before.png") + "mv green.tmp.png checker.png; ");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_script("scene.xml", "advance 0\nscreenshot fresh.png\nquit\n", {}, "fresh.txt");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(differing(shot("before.png"), shot("after.png"), kSceneArea), 500) << "the checkered sun went green";
  EXPECT_EQ(differing(shot("after.png"), shot("fresh.png"), kSceneArea), 0);
}

long error_coloured(const cg::Image& image) {
  long n = 0;
  for (int y = kPanelArea.y0; y < kPanelArea.y1; ++y)
    for (int x = kPanelArea.x0; x < kPanelArea.x1; ++x) {
      const std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 4];
      n += p[0] > 225 && p[1] > 85 && p[1] < 145 && p[2] > 72 && p[2] < 132;  // ui::kErrorColour
    }
  return n;
}

TEST_F(LiveReload, a_broken_edit_keeps_the_last_good_scene_and_shows_the_error_until_fixed) {
  const std::string scene = copy_window_scene("planets");
  const std::string good = cg::test::read_text(scene);
  cg::test::write_text(folder_ + "/broken.xml", replaced(good, "type=\"directional\"", "type=\"laser\""));
  cg::test::write_text(folder_ + "/fixed.xml", replaced(good, kSunColour, kGreenSun));
  const bool xdotool = cg::test::have_tool("/usr/bin/xdotool");
  const std::string title =
      xdotool ? "echo \"TITLE: $(xdotool search --sync --name 'RELOAD FAILED' getwindowname)\"; " : "";

  const auto r = run_editing(
      "advance 0\nscreenshot good.png\nwait-reload 20\nscreenshot broken.png\nwait-reload 20\n"
      "screenshot fixed.png\nquit\n",
      await("good.png") + save("broken.xml", "scene.xml", true) + await("broken.png") + title +
          save("fixed.xml", "scene.xml", true));
  ASSERT_EQ(r.exit_code, 0) << "the viewer kept running: " << r.err;
  const std::string error = "scene.xml:11: light type \"laser\" is not point, directional, spot or spotlight";
  EXPECT_NE(r.err.find("reload failed, still showing the last good scene: " + error), std::string::npos) << r.err;
  if (xdotool) {
    EXPECT_NE(r.out.find("TITLE: scene.xml - RELOAD FAILED: " + error), std::string::npos) << r.out;
  }
  EXPECT_NE(r.out.find("reloaded scene.xml"), std::string::npos) << "the good save after it: " << r.out;

  const cg::Image before = shot("good.png"), broken = shot("broken.png"), fixed = shot("fixed.png");
  // Below the red strip that now lies across the view's top (PanelLayout's tests look at it).
  const cg::test::Area below_strip{kSceneArea.x0, 40, kSceneArea.x1, kSceneArea.y1};
  EXPECT_EQ(differing(before, broken, below_strip), 0) << "the last good scene stays on screen";
  EXPECT_GT(differing(before, broken, {kSceneArea.x0, 0, kSceneArea.x1, 16}), 3000) << "under the strip";
  EXPECT_GT(error_coloured(broken), 30) << "the panel shows the error";
  EXPECT_LT(error_coloured(before), 5);
  EXPECT_LT(error_coloured(fixed), 5) << "the error goes with the next good save";
  EXPECT_GT(differing(before, fixed, kSceneArea), 500) << "and the fixed file shows";
  long green = 0;  // ui::StatusStrip's `reloaded` strip across the view's top, the frame after
  for (int y = 0; y < 16; ++y)
    for (int x = kSceneArea.x0; x < kSceneArea.x1; ++x) {
      const std::uint8_t* p = &fixed.pixels[(static_cast<std::size_t>(y) * fixed.width + x) * 4];
      green += p[0] < 40 && p[1] > 95 && p[1] < 135 && p[2] < 60;
    }
  EXPECT_GT(green, 3000) << "reloaded shows for a moment";
}

}  // namespace
