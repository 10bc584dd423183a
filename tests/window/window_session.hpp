#pragma once
// What the window tests share: a scratch folder with the test models, the real engine started
// under a private Xvfb, and ways to look at parts of its screenshots.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cg/image.hpp"
#include "support/image_compare.hpp"
#include "support/missing_tool.hpp"
#include "support/model_fixtures.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"
#include "support/xvfb.hpp"

namespace cg::test {

inline bool have_tool(const char* path) { return access(path, X_OK) == 0; }

inline void write_text(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr) << path;
  std::fputs(text.c_str(), f);
  std::fclose(f);
}

inline std::string read_text(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (!f) return "";
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
  std::fclose(f);
  return text;
}

// A rectangle of window pixels: [x0, x1) x [y0, y1).
struct Area {
  int x0, y0, x1, y1;
};

// For 900 x 500 windows: the panel's column (view::kDefaultPanelWidth wide, at the left edge)
// and the 3D view beside it, whose middle is where the scene's look-at point and a followed
// selection are drawn.
inline constexpr int kPanelWidth = 300;
inline constexpr Area kPanelArea{0, 0, kPanelWidth, 500};
inline constexpr Area kSceneArea{kPanelWidth, 0, 900, 500};
inline constexpr double kViewCentreX = (kPanelWidth + 900) / 2.0, kViewCentreY = 250.0;

inline Image cut(const Image& image, const Area& a) { return crop(image, a.x0, a.y0, a.x1 - a.x0, a.y1 - a.y0); }

// Pixels of `area` that differ between two same-sized images (any channel past the golden
// tolerance).
inline long differing(const Image& a, const Image& b, const Area& area) {
  return golden_diff(cut(a, area), cut(b, area)).differing_pixels;
}

struct Centroid {
  long count = 0;
  double x = 0, y = 0;
};
// Where the selection highlight (render::kHighlightColour, yellow) is drawn inside `area`.
inline Centroid highlight_centroid(const Image& image, const Area& area) {
  Centroid c;
  for (int y = area.y0; y < area.y1 && y < image.height; ++y)
    for (int x = area.x0; x < area.x1 && x < image.width; ++x) {
      const std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 4];
      if (p[0] > 200 && p[1] > 150 && p[2] < 90) ++c.count, c.x += x, c.y += y;
    }
  if (c.count) c.x /= c.count, c.y /= c.count;
  return c;
}

class WindowSession : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have_tool("/usr/bin/Xvfb")) CG_SKIP_MISSING("Xvfb is not installed (scripts/install-deps.sh)");
    folder_ = scratch_dir("window-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    write_test_models(folder_);
  }
  void TearDown() override {
    if (!folder_.empty() && !HasFailure()) std::filesystem::remove_all(folder_);
  }
  // Copies tests/data/window_scenes/<name>.xml into the folder as `as`; returns its path.
  std::string copy_window_scene(const std::string& name, const std::string& as = "scene.xml") {
    const auto from = std::filesystem::path(source_dir()) / "tests" / "data" / "window_scenes" / (name + ".xml");
    const std::string to = folder_ + "/" + as;
    std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing);
    return to;
  }
  // Runs `command` in the folder with DISPLAY set to a fresh Xvfb, for at most 90 s.
  ProcessResult under_xvfb(const std::vector<std::string>& command) {
    Xvfb server("1280x1024x24");
    if (server.display().empty()) return {-1, "", "Xvfb did not start"};
    std::vector<std::string> argv = {"/usr/bin/timeout", "90"};
    argv.insert(argv.end(), command.begin(), command.end());
    return run_process(argv, folder_, {"DISPLAY=" + server.display()});
  }
  // The engine on `scene` replaying `script` (written to a file first), plus `extra` arguments.
  ProcessResult run_script(const std::string& scene, const std::string& script,
                           const std::vector<std::string>& extra = {}, const std::string& name = "script.txt") {
    write_text(folder_ + "/" + name, script);
    std::vector<std::string> command = {CG_ENGINE_EXE, scene, "--script", name};
    command.insert(command.end(), extra.begin(), extra.end());
    return under_xvfb(command);
  }
  Image shot(const std::string& name) const { return read_image(folder_ + "/" + name); }

  std::string folder_;
};

}  // namespace cg::test
