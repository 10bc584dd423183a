// Picking and highlight through the real renderer (OSMesa): the answer is what is drawn under the
// cursor, not a bounding box, and the highlight marks the selected model only.
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "anim/evaluate.hpp"
#include "cg/model_io.hpp"
#include "platform/headless_renderer.hpp"
#include "primitives/primitives.hpp"
#include "render/highlight.hpp"
#include "render/picking.hpp"
#include "render/readback.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;

constexpr int kSize = 128;

// Seen from straight above: a torus (radius 1, tube 0.35) lying at the origin, and a unit box
// floating over the near side of its ring (+z is down the image).
class Picking : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cg::test::scratch_dir("picking");
    cg::write_model_file(dir_ + "/torus.3d", cg::primitives::torus(1, 0.35f, 48, 24), cg::ModelFormat::kTriangles);
    cg::write_model_file(dir_ + "/box.3d", cg::primitives::box(1, 1), cg::ModelFormat::kTriangles);
    const std::string path = dir_ + "/scene.xml";
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fprintf(f,
                 "<world><window width=\"%d\" height=\"%d\"/><camera><position x=\"0\" y=\"6\" z=\"0\"/>"
                 "<lookAt x=\"0\" y=\"0\" z=\"0\"/><up x=\"0\" y=\"0\" z=\"-1\"/></camera><group>"
                 "<group><models><model file=\"torus.3d\"/></models></group>"
                 "<group><transform><translate x=\"0\" y=\"1\" z=\"1\"/></transform>"
                 "<models><model file=\"box.3d\"/></models></group></group></world>",
                 kSize, kSize);
    std::fclose(f);
    scene_ = cg::scene::load_scene(path);
    headless_ = std::make_unique<cg::platform::HeadlessRenderer>(scene_, kSize, kSize);
    frame_ = cg::anim::evaluate(scene_, 0.0);
    view_ = cg::render::view_from_camera(scene_.camera, kSize, kSize);
  }
  void TearDown() override {
    headless_.reset();
    fs::remove_all(dir_);
  }
  std::optional<std::size_t> pick(int x, int y, const cg::render::RenderOptions& options = {}) {
    return cg::render::pick_item(headless_->renderer(), frame_, view_, options, x, y);
  }
  // The window pixel where world point p is drawn.
  std::pair<int, int> pixel_of(const glm::vec3& p) const {
    const glm::vec4 clip = view_.projection * view_.view * glm::vec4(p, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return {static_cast<int>((ndc.x * 0.5f + 0.5f) * kSize), static_cast<int>((0.5f - ndc.y * 0.5f) * kSize)};
  }

  std::string dir_;
  cg::scene::Scene scene_;
  std::unique_ptr<cg::platform::HeadlessRenderer> headless_;
  cg::anim::Frame frame_;
  cg::render::ViewSetup view_;
};

TEST_F(Picking, the_ring_is_the_torus_and_its_hole_is_nothing) {
  ASSERT_EQ(frame_.items.size(), 2u);
  const auto ring = pixel_of({1, 0, 0});
  EXPECT_EQ(pick(ring.first, ring.second), 0u);
  const auto far_ring = pixel_of({0, 0, -1});
  EXPECT_EQ(pick(far_ring.first, far_ring.second), 0u);
  // The hole lies inside the torus's bounding box, yet nothing is drawn there.
  const auto hole = pixel_of({0, 0, 0});
  EXPECT_EQ(pick(hole.first, hole.second), std::nullopt);
  EXPECT_EQ(pick(2, 2), std::nullopt);
}

TEST_F(Picking, the_model_in_front_wins_where_two_overlap) {
  const auto covered_ring = pixel_of({0, 0, 1});  // the box floats over this part of the ring
  EXPECT_EQ(pick(covered_ring.first, covered_ring.second), 1u);
}

TEST_F(Picking, outside_the_viewport_picks_nothing) {
  EXPECT_EQ(pick(-1, 10), std::nullopt);
  EXPECT_EQ(pick(10, kSize), std::nullopt);
}

TEST_F(Picking, wireframe_picks_lines_near_the_cursor_and_still_not_the_hole) {
  cg::render::RenderOptions wire;
  wire.wireframe = true;
  const auto hole = pixel_of({0, 0, 0});
  EXPECT_EQ(pick(hole.first, hole.second, wire), std::nullopt);
  const auto ring = pixel_of({1, 0, 0});
  EXPECT_EQ(pick(ring.first, ring.second, wire), 0u) << "a dense wireframe has a line within 2 px";
}

TEST_F(Picking, highlight_marks_the_selected_model_and_nothing_else) {
  cg::render::Renderer renderer(scene_);  // in the context the HeadlessRenderer made current
  const cg::render::RenderOptions options;
  renderer.draw(frame_, view_, options);
  const cg::Image plain = cg::render::read_framebuffer(kSize, kSize);
  renderer.draw(frame_, view_, options);
  cg::render::draw_highlight(renderer, frame_, view_, options, {0});
  const cg::Image marked = cg::render::read_framebuffer(kSize, kSize);

  long highlighted = 0, changed_elsewhere = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * kSize + x) * 4;
      const bool changed = plain.pixels[i] != marked.pixels[i] || plain.pixels[i + 1] != marked.pixels[i + 1] ||
                           plain.pixels[i + 2] != marked.pixels[i + 2];
      if (!changed) continue;
      const auto item = pick(x, y);
      if (item == 0u) ++highlighted;
      else if (!item || *item != 0u) ++changed_elsewhere;
    }
  EXPECT_GT(highlighted, 200) << "the torus's triangle edges are drawn over it";
  EXPECT_LT(changed_elsewhere, highlighted / 20) << "the box and the background stay as they were";
}

}  // namespace
