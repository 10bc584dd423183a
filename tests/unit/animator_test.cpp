// The Animator's shortcuts (pre-multiplied static runs, partial products) must give the matrices
// that composing transform_matrix() in document order gives.
#include <gtest/gtest.h>

#include "anim/evaluate.hpp"

namespace {

using namespace cg::scene;

Scene mixed_scene() {
  Scene s;
  s.meshes.resize(1);
  Group root;
  root.transforms = {{Translate{{1, 2, 3}}, {}}, {Rotate{30, {0, 1, 0}}, {}}, {TimedRotate{3, {0, 1, 0}}, {}},
                     {Scale{{2, 1, 0.5f}}, {}}};
  Group child;
  child.parent = 0;
  child.transforms = {{TimedTranslate{10, true, {{0, 0, 4}, {4, 0, 0}, {0, 0, -4}, {-4, 10, 0}}}, {}},
                      {Rotate{-90, {1, 0, 0}}, {}},
                      {Scale{{0.5f, 0.5f, 0.5f}}, {}},
                      {TimedRotate{7, {1, 1, 0}}, {}},
                      {Translate{{0, 1, 0}}, {}}};
  child.models.push_back({});
  root.models.push_back({});
  s.groups = {root, child};
  return s;
}

glm::mat4 naive(const Scene& s, std::size_t group, double t) {
  glm::mat4 m = s.groups[group].parent >= 0 ? naive(s, static_cast<std::size_t>(s.groups[group].parent), t)
                                            : glm::mat4(1.0f);
  for (const Transform& tr : s.groups[group].transforms) m = m * cg::anim::transform_matrix(tr, t);
  return m;
}

TEST(Animator, equals_composing_every_transform_in_document_order) {
  const Scene s = mixed_scene();
  cg::anim::Animator animator(s);
  cg::anim::Frame frame;
  for (double t : {0.0, 0.37, 1.5, 4.2, 9.99, 123.4}) {
    animator.evaluate(t, frame);
    ASSERT_EQ(frame.items.size(), 2u);
    ASSERT_EQ(frame.paths.size(), 1u);
    for (const auto& item : frame.items) {
      const glm::mat4 expected = naive(s, item.group, t);
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(item.world[c][r], expected[c][r], 1e-4f) << "t=" << t;
    }
  }
}

// A frame's lists are sized once, exactly, and (being large) mapped outside the brk heap; see
// cg::MappedAllocator for why the heap matters.
TEST(Animator, fills_a_frame_in_one_allocation_of_the_exact_size) {
  Scene s;
  s.meshes.resize(1);
  s.groups.resize(1);
  for (int k = 0; k < 3000; ++k) {
    Group g;
    g.parent = 0;
    g.transforms = {{Translate{{1, 0, 0}}, {}}, {TimedTranslate{5, false, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}, {}}};
    g.models.push_back({});
    s.groups.push_back(g);
  }
  cg::anim::Animator animator(s);
  cg::anim::Frame frame;
  animator.evaluate(0.5, frame);
  EXPECT_EQ(frame.items.size(), 3000u);
  EXPECT_EQ(frame.items.capacity(), 3000u);
  EXPECT_EQ(frame.paths.capacity(), 3000u);
}

}  // namespace
