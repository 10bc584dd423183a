// Conformance with the course staff's screenshots (../shared/official). Each scene is rendered at
// 512x512 with models made by our generator (the commands of official/README.md) and compared
// with the staff's PNG cropped to its drawing area.
//
// Phases 1-3 are white wireframes on black: rasterisation differs between the staff's driver and
// llvmpipe, so the metric is tolerant: the F-score of drawn pixels within 2 px of a drawn pixel of
// the other image (support/image_compare.hpp). Threshold: kMinWireF below.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "platform/headless_renderer.hpp"
#include "scene/scene.hpp"
#include "support/image_compare.hpp"
#include "support/missing_tool.hpp"
#include "support/model_fixtures.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;

// Chosen from the measured scores (the table this test prints): the static scenes score 0.988
// (test_1_4, whose far plane clips the box) to 1.000, since every face of our grids is split
// along the staff's diagonal. One box face split the other way drops test_2_1 to 0.974 and
// test_2_4 to 0.967; a mirrored model, a rotation the wrong way or a scale applied before
// instead of after a translate drops a scene far lower.
constexpr double kMinWireF = 0.98;
// test_3_1 is matched over the unknown time of its screenshot: it scores 0.987 at its best time
// with the slides' carried-up aligned frame; with up held at world +Y (the teapot kept level) it
// scores 0.86, and any wrong path or turn is far below.
constexpr double kMinWireFAnimated = 0.95;

// Phase 4 is filled and lit: the non-black areas must overlap (IoU) and, where both are drawn,
// colours must be close (mean absolute channel difference, 0..255). Thresholds: kMinFillIoU and
// kMaxMeanColourDifference. Measured on llvmpipe: IoU 0.978-0.993, colour 0.1-0.6; the same
// scenes without the global ambient of 1 or with normals not renormalised after scaling differ by
// far more than these bounds.
constexpr double kMinFillIoU = 0.97;
constexpr double kMaxMeanColourDifference = 2.0;
// The textured test_4_6: pixel by pixel two samplings of one texture differ with their sub-pixel
// phase (15.6 even now that both sample alike), so it also gets two measures that phase does not
// move: the colour of 8x8 blocks (5.0) and the textures' sharpness, our texture_detail over the
// staff's (1.01 sampled bilinearly as the staff does; 0.53 with mipmaps, whose blur also took the
// pixel difference to 17.0).
constexpr double kMaxMeanColourDifferenceTextured = 18.0;
constexpr double kMaxBlockColourDifferenceTextured = 7.0;
constexpr double kMinDetailRatioTextured = 0.85, kMaxDetailRatioTextured = 1.2;

class Official : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!cg::test::official_available()) return;
    folder_ = new std::string(cg::test::scratch_dir("conformance"));
    for (const std::vector<std::string>& command : cg::test::staff_model_commands(cg::test::official_dir())) {
      std::vector<std::string> argv = {CG_GENERATOR_EXE};
      argv.insert(argv.end(), command.begin(), command.end());
      const auto r = cg::test::run_process(argv, *folder_);
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
  }
  static void TearDownTestSuite() {
    if (folder_) fs::remove_all(*folder_);
    delete folder_;
    folder_ = nullptr;
    std::printf("\n%-10s %9s %9s %9s %8s %8s  %s\n", "scene", "precision", "recall", "F", "ours",
                "theirs", "note");
    for (const auto& [name, row] : table()) std::printf("%s\n", row.c_str());
    std::printf("\n%-10s %12s %16s %18s %14s\n", "scene", "coverage IoU", "mean colour diff",
                "8x8 block diff", "detail ratio");
    for (const auto& [name, row] : fill_table()) std::printf("%s\n", row.c_str());
  }
  static std::map<std::string, std::string>& fill_table() {
    static std::map<std::string, std::string> rows;
    return rows;
  }
  static void check_lit(const std::string& name, const std::string& png, bool textured = false) {
    for (const char* texture : {"box.jpg", "cone.jpg", "earth.jpg", "relva.jpg", "teapot.jpg"})
      fs::copy_file(fs::path(cg::test::official_dir()) / "phase_4" / texture, fs::path(*folder_) / texture,
                    fs::copy_options::overwrite_existing);
    const auto scene = load("phase_4", name);
    cg::platform::HeadlessRenderer renderer(scene, 512, 512);
    cg::render::RenderOptions options;
    options.axes = true;
    const cg::Image ours = renderer.render(0.0, options);
    const cg::Image theirs = staff_picture("phase_4", png);
    const auto s = cg::test::fill_score(ours, theirs);
    const double blocks = cg::test::block_colour_difference(ours, theirs);
    const double detail = cg::test::texture_detail(ours) / std::max(cg::test::texture_detail(theirs), 1e-9);
    char row[128];
    std::snprintf(row, sizeof row, "%-10s %12.3f %16.1f %18.1f %14.2f", name.c_str(), s.coverage_iou,
                  s.mean_colour_difference, blocks, detail);
    fill_table()[name] = row;
    const double max_colour = textured ? kMaxMeanColourDifferenceTextured : kMaxMeanColourDifference;
    const bool texture_ok = !textured || (blocks <= kMaxBlockColourDifferenceTextured &&
                                          detail >= kMinDetailRatioTextured && detail <= kMaxDetailRatioTextured);
    if (s.coverage_iou < kMinFillIoU || s.mean_colour_difference > max_colour || !texture_ok) {
      const fs::path out = fs::path(cg::test::binary_dir()) / "test-output" / "conformance";
      fs::create_directories(out);
      cg::write_png((out / (name + "-ours.png")).string(), ours);
      cg::write_png((out / (name + "-staff.png")).string(), theirs);
    }
    EXPECT_GE(s.coverage_iou, kMinFillIoU) << name;
    EXPECT_LE(s.mean_colour_difference, max_colour) << name;
    if (textured) {
      EXPECT_LE(blocks, kMaxBlockColourDifferenceTextured) << name;
      EXPECT_GE(detail, kMinDetailRatioTextured) << name << ": our textures are blurrier than the staff's";
      EXPECT_LE(detail, kMaxDetailRatioTextured) << name << ": our textures are sharper than the staff's";
    }
  }
  void SetUp() override { CG_SKIP_WITHOUT_OFFICIAL(); }

  // Loads official/<phase>/<name>.xml through a copy beside the generated models.
  static cg::scene::Scene load(const std::string& phase, const std::string& name) {
    const fs::path from = fs::path(cg::test::official_dir()) / phase / (name + ".xml");
    const fs::path to = fs::path(*folder_) / (name + ".xml");
    fs::copy_file(from, to, fs::copy_options::overwrite_existing);
    return cg::scene::load_scene(to.string());
  }
  static cg::Image staff_picture(const std::string& phase, const std::string& png) {
    const cg::Image window = cg::read_image(cg::test::official_dir() + "/" + phase + "/" + png);
    const auto area = cg::test::staff_drawing_area(window);
    return cg::test::crop(window, area.x, area.y, 512, 512);
  }
  static std::map<std::string, std::string>& table() {
    static std::map<std::string, std::string> rows;
    return rows;
  }
  static void record(const std::string& name, const cg::test::WireScore& s, const std::string& note = "") {
    char row[256];
    std::snprintf(row, sizeof row, "%-10s %9.3f %9.3f %9.3f %8ld %8ld  %s", name.c_str(), s.precision,
                  s.recall, s.f_score, s.ours, s.theirs, note.c_str());
    table()[name] = row;
  }
  static cg::render::RenderOptions wire_options(bool curves) {
    cg::render::RenderOptions o;
    o.wireframe = true;
    o.axes = true;
    o.curves = curves;
    return o;
  }
  static void check_static(const std::string& phase, const std::string& name) {
    const auto scene = load(phase, name);
    cg::platform::HeadlessRenderer renderer(scene, 512, 512);
    const cg::Image ours = renderer.render(0.0, wire_options(phase == "phase_3"));
    const auto score = cg::test::wire_score(ours, staff_picture(phase, name + ".png"));
    record(name, score);
    if (score.f_score < kMinWireF) {
      const fs::path out = fs::path(cg::test::binary_dir()) / "test-output" / "conformance";
      fs::create_directories(out);
      cg::write_png((out / (name + "-ours.png")).string(), ours);
      cg::write_png((out / (name + "-staff.png")).string(), staff_picture(phase, name + ".png"));
    }
    EXPECT_GE(score.f_score, kMinWireF) << name << ": images in <build>/test-output/conformance";
  }

  static std::string* folder_;
};
std::string* Official::folder_ = nullptr;

TEST_F(Official, test_1_1) { check_static("phase_1", "test_1_1"); }
TEST_F(Official, test_1_2) { check_static("phase_1", "test_1_2"); }
TEST_F(Official, test_1_3) { check_static("phase_1", "test_1_3"); }
TEST_F(Official, test_1_4) { check_static("phase_1", "test_1_4"); }
TEST_F(Official, test_1_5) { check_static("phase_1", "test_1_5"); }
TEST_F(Official, test_2_1) { check_static("phase_2", "test_2_1"); }
TEST_F(Official, test_2_2) { check_static("phase_2", "test_2_2"); }
TEST_F(Official, test_2_3) { check_static("phase_2", "test_2_3"); }
TEST_F(Official, test_2_4) { check_static("phase_2", "test_2_4"); }
TEST_F(Official, test_3_2) { check_static("phase_3", "test_3_2"); }

TEST_F(Official, test_4_1_directional_light) { check_lit("test_4_1", "4_1.png"); }
TEST_F(Official, test_4_2_emissive) { check_lit("test_4_2", "4_2.png"); }
TEST_F(Official, test_4_3_materials_two_point_lights) { check_lit("test_4_3", "4_3.png"); }
TEST_F(Official, test_4_4_point_light_above_the_plane) { check_lit("test_4_4", "4_4.png"); }
TEST_F(Official, test_4_5_spot_light) { check_lit("test_4_5", "4_5.png"); }
TEST_F(Official, test_4_6_textures) { check_lit("test_4_6", "4_6.png", true); }

// test_3_1 is animated and the moment of its screenshot is unknown: search the scene's whole
// cycle (the 10 s path and the 3 s turn repeat together every 30 s) for the best-matching time.
TEST_F(Official, test_3_1_at_its_best_matching_time) {
  const auto scene = load("phase_3", "test_3_1");
  const cg::Image staff = staff_picture("phase_3", "test_3_1.png");
  cg::platform::HeadlessRenderer renderer(scene, 512, 512);
  const auto options = wire_options(true);
  double best_t = 0;
  cg::test::WireScore best;
  auto consider = [&](double t) {
    const auto s = cg::test::wire_score(renderer.render(t, options), staff);
    if (s.f_score > best.f_score) best = s, best_t = t;
  };
  for (double t = 0; t < 30.0; t += 0.1) consider(t);
  const double coarse = best_t;
  for (double t = coarse - 0.1; t <= coarse + 0.1; t += 0.01) consider(t);
  char note[64];
  std::snprintf(note, sizeof note, "best t = %.2f s", best_t);
  record("test_3_1", best, note);
  EXPECT_GE(best.f_score, kMinWireFAnimated) << "best time " << best_t;
}

}  // namespace

namespace {

// The drawing area is found in every screenshot, however it was cut.
TEST(StaffScreenshots, drawing_area_is_found_below_the_title_bar_and_inside_the_frame) {
  CG_SKIP_WITHOUT_OFFICIAL();
  const std::pair<const char*, cg::test::DrawingArea> expected[] = {
      {"phase_1/test_1_1.png", {1, 31}}, {"phase_2/test_2_2.png", {1, 31}},
      {"phase_2/test_2_3.png", {1, 30}}, {"phase_2/test_2_4.png", {0, 31}}, {"phase_4/4_6.png", {1, 31}}};
  for (const auto& [file, area] : expected) {
    const auto found = cg::test::staff_drawing_area(cg::read_image(cg::test::official_dir() + "/" + file));
    EXPECT_EQ(found.x, area.x) << file;
    EXPECT_EQ(found.y, area.y) << file;
  }
}

}  // namespace
