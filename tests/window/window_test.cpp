// The real window, under a private Xvfb: driven by an input script replayed through the viewer's event
// queue (deterministic), and by real X events from xdotool. The scripted screenshot must equal a
// reviewed golden and the headless frame of the same viewer state.
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

#include "cg/text.hpp"
#include "platform/headless_renderer.hpp"
#include "scene/scene.hpp"
#include "support/image_compare.hpp"
#include "support/missing_tool.hpp"
#include "support/model_fixtures.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"
#include "support/xvfb.hpp"
#include "view/input_script.hpp"
#include "view/viewer.hpp"

namespace {

namespace fs = std::filesystem;

const char* kScript =
    "# turn the orbit camera, zoom in, show wireframes, let 1.5 s pass\n"
    "drag 128 128 168 118\n"
    "wheel 2\n"
    "key m\n"
    "advance 1.5\n"
    "screenshot window.png\n"
    "quit\n";

bool have(const char* tool) { return access(tool, X_OK) == 0; }

class Window : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have("/usr/bin/Xvfb")) CG_SKIP_MISSING("Xvfb is not installed (scripts/install-deps.sh)");
    folder_ = cg::test::scratch_dir("window-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    cg::test::write_test_models(folder_);
    scene_path_ = cg::test::copy_golden_scene("animated", folder_);
  }
  void TearDown() override {
    if (!folder_.empty() && !HasFailure()) fs::remove_all(folder_);
  }
  cg::test::ProcessResult under_xvfb(const std::vector<std::string>& command) {
    cg::test::Xvfb server;
    if (server.display().empty()) return {-1, "", "Xvfb did not start"};
    std::vector<std::string> argv = {"/usr/bin/timeout", "60"};
    argv.insert(argv.end(), command.begin(), command.end());
    return cg::test::run_process(argv, folder_, {"DISPLAY=" + server.display()});
  }
  std::string folder_, scene_path_;
};

TEST_F(Window, scripted_session_matches_its_golden_and_the_headless_frame) {
  {
    std::FILE* f = std::fopen((folder_ + "/script.txt").c_str(), "w");
    std::fputs(kScript, f);
    std::fclose(f);
  }
  // Without the panel: this compares the picture of the scene alone.
  const auto r = under_xvfb({CG_ENGINE_EXE, scene_path_, "--script", "script.txt", "--no-ui"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote window.png"), std::string::npos) << r.out;
  const cg::Image shot = cg::read_image(folder_ + "/window.png");
  EXPECT_EQ(cg::test::check_golden("window_scripted", shot), "");

  // The same viewer state, replayed without a window, rendered headlessly.
  const auto scene = cg::scene::load_scene(scene_path_);
  cg::view::Viewer viewer(scene.camera, cg::view::initial_window_options({}), 0.0, scene.window.width,
                          scene.window.height);
  for (const auto& step : cg::view::parse_input_script(kScript, "script")) {
    if (step.kind == cg::view::ScriptStep::Kind::kEvent) viewer.handle(step.event);
    if (step.kind == cg::view::ScriptStep::Kind::kAdvance) viewer.update(step.seconds);
    if (step.kind == cg::view::ScriptStep::Kind::kScreenshot) break;
  }
  EXPECT_DOUBLE_EQ(viewer.clock().time(), 1.5);
  cg::platform::HeadlessRenderer headless(scene, viewer.width(), viewer.height());
  const cg::Image frame = headless.render(viewer.clock().time(), viewer.options(), viewer.camera());
  const auto diff = cg::test::golden_diff(shot, frame);
  EXPECT_TRUE(cg::test::golden_matches(diff, frame.width, frame.height))
      << diff.differing_pixels << " pixels differ between the window and the headless frame";
}

TEST_F(Window, real_x_key_events_toggle_and_quit) {
  if (!have("/usr/bin/xdotool")) CG_SKIP_MISSING("xdotool is not installed (scripts/install-deps.sh)");
  // Starts the viewer, waits for its window, types "m" (wireframe) then "q" (quit).
  const std::string shell =
      std::string("'") + CG_ENGINE_EXE + "' '" + scene_path_ + "' & pid=$!; " +
      "xdotool search --sync --onlyvisible --name animated.xml >/dev/null && sleep 0.5 && "
      "xdotool search --name animated.xml key --delay 200 m q; wait $pid";
  const auto r = under_xvfb({"/bin/sh", "-c", shell});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wireframe on"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("keys:"), std::string::npos) << "the bindings are printed at start";
}

TEST_F(Window, survives_a_resize_to_zero) {
  std::FILE* f = std::fopen((folder_ + "/script.txt").c_str(), "w");
  std::fputs("resize 0 0\nadvance 0.1\nresize 200 100\nadvance 0.1\nscreenshot small.png\nquit\n", f);
  std::fclose(f);
  const auto r = under_xvfb({CG_ENGINE_EXE, scene_path_, "--script", "script.txt"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(folder_ + "/small.png"));
}

// A script that is a FIFO nobody writes to is refused at once (it would hang the window).
TEST_F(Window, a_script_that_is_a_fifo_is_refused_without_waiting) {
  ASSERT_EQ(::mkfifo((folder_ + "/script.fifo").c_str(), 0600), 0);
  const auto r = under_xvfb({CG_ENGINE_EXE, scene_path_, "--script", "script.fifo"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err, "engine: script.fifo: is a named pipe (FIFO), not a regular file\n");
}

// A screenshot never overwrites one of the run's inputs: refused at its script line, the file kept.
TEST_F(Window, a_screenshot_over_an_input_is_refused_at_its_line) {
  std::FILE* f = std::fopen((folder_ + "/script.txt").c_str(), "w");
  std::fputs("advance 0.1\nscreenshot checker.png\nquit\n", f);
  std::fclose(f);
  std::FILE* s = std::fopen((folder_ + "/textured.xml").c_str(), "w");
  std::fputs("<world><group><models><model file=\"plane.3d\" texture=\"checker.png\"/></models></group></world>\n", s);
  std::fclose(s);
  const auto before = fs::file_size(folder_ + "/checker.png");
  const auto r = under_xvfb({CG_ENGINE_EXE, "textured.xml", "--script", "script.txt"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("engine: script.txt:2: screenshot checker.png is the texture ./checker.png of this run; an "
                       "output never overwrites an input"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(fs::file_size(folder_ + "/checker.png"), before);
  EXPECT_NO_THROW(cg::read_image(folder_ + "/checker.png"));
}

}  // namespace
