// The aligned frame (engine/anim/path_frames): the course slides' carried-up rule as a pure
// function of the lap fraction. What it must be: orthonormal and finite everywhere, the slides'
// first step at lap fraction 0, the slides' rule itself when that is carried in fine steps, the
// fixed-up frame on a level loop, continuous everywhere and across the lap boundary, periodic.
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "anim/evaluate.hpp"
#include "anim/path_frames.hpp"
#include "cg/catmull_rom.hpp"
#include "support/rotation_checks.hpp"

namespace {

using cg::anim::align_frame;
using cg::anim::PathFrames;
using Points = std::vector<glm::vec3>;

// test_3_1's loop (the staff's aligned teapot).
const Points kStaffLoop = {{0, 0, 4}, {4, 0, 0}, {0, 0, -4}, {-4, 10, 0}};
// A loop that twists: its frame does not come back to itself after one lap.
const Points kTwistingLoop = {{3, 0, 0}, {0, 2, 3}, {-3, 0, 1}, {-1, -2, -3}, {2, 1, -2}};

bool finite(const glm::mat3& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

using cg::test::orthonormal;

// The angle (radians) between unit vectors, from their chord: exact near 0, where acos of a
// float dot product cannot resolve less than ~3e-4.
float angle(glm::vec3 u, glm::vec3 v) { return 2.0f * std::asin(std::min(1.0f, glm::length(u - v) / 2.0f)); }

// The largest angle between corresponding columns.
float angle_between(const glm::mat3& a, const glm::mat3& b) {
  float worst = 0.0f;
  for (int c = 0; c < 3; ++c) worst = std::max(worst, angle(a[c], b[c]));
  return worst;
}

TEST(PathFrames, orthonormal_and_along_the_tangent_everywhere) {
  for (const Points& loop : {kStaffLoop, kTwistingLoop}) {
    const PathFrames frames(loop);
    for (int i = 0; i <= 20000; ++i) {
      const double f = i / 20000.0;
      const glm::mat3 m = frames.at(f);
      ASSERT_TRUE(finite(m)) << "f = " << f;
      ASSERT_TRUE(orthonormal(m, 1e-5f)) << "f = " << f;
      const glm::vec3 d = glm::normalize(cg::catmull_rom_loop(loop, f).derivative);
      ASSERT_GT(glm::dot(m[0], d), 1.0f - 1e-5f) << "f = " << f;
    }
  }
}

TEST(PathFrames, lap_fraction_0_is_the_slides_first_step_from_world_up) {
  for (const Points& loop : {kStaffLoop, kTwistingLoop}) {
    const glm::vec3 x = glm::normalize(cg::catmull_rom_loop(loop, 0.0).derivative);
    const glm::vec3 z = glm::normalize(glm::cross(x, glm::vec3(0, 1, 0)));
    const glm::vec3 y = glm::normalize(glm::cross(z, x));
    const glm::mat3 m = PathFrames(loop).at(0.0);
    EXPECT_LT(angle_between(m, glm::mat3(x, y, z)), 1e-6f);
  }
}

// The slides' rule exactly as written, carried from one frame to the next in `steps` frames a
// lap (the staff's engine does this once per drawn frame).
std::vector<glm::vec3> slides_rule_up(const Points& loop, int steps) {
  std::vector<glm::vec3> ups;
  glm::vec3 y_prev(0, 1, 0);
  for (int i = 0; i <= steps; ++i) {
    const glm::vec3 x = glm::normalize(cg::catmull_rom_loop(loop, static_cast<double>(i) / steps).derivative);
    const glm::vec3 z = glm::normalize(glm::cross(x, y_prev));
    y_prev = glm::normalize(glm::cross(z, x));
    ups.push_back(y_prev);
  }
  return ups;
}

TEST(PathFrames, equals_the_slides_rule_carried_in_fine_steps_over_the_first_lap) {
  // On the staff's loop the leftover twist is zero (the loop is mirror-symmetric), so the stored
  // frame is the carried one itself; 200 000 frames a lap make the slides' rule converge.
  const PathFrames frames(kStaffLoop);
  EXPECT_NEAR(frames.leftover_twist(), 0.0f, 1e-4f);
  constexpr int kSteps = 200000;
  const std::vector<glm::vec3> ups = slides_rule_up(kStaffLoop, kSteps);
  float worst = 0.0f;
  for (int i = 0; i <= kSteps; i += 500)
    worst = std::max(worst, angle(frames.at(static_cast<double>(i) / kSteps)[1], ups[i]));
  EXPECT_LT(worst, 2e-4f) << "radians";
  // ...and the rule rolls the teapot: far from a level frame near the loop's top (the staff's
  // recording shows 60-70 degrees there).
  const glm::mat3 top = frames.at(0.75);
  const float roll = angle(top[1], align_frame(top[0])[1]);
  EXPECT_GT(glm::degrees(roll), 55.0f);
  EXPECT_LT(glm::degrees(roll), 80.0f);
}

TEST(PathFrames, a_level_loop_gets_the_fixed_up_frame) {
  const Points level = {{4, 2, 0}, {1, 2, 3}, {-3, 2, 2}, {-4, 2, -1}, {0, 2, -4}};
  const PathFrames frames(level);
  EXPECT_NEAR(frames.leftover_twist(), 0.0f, 1e-5f);
  for (int i = 0; i < 1000; ++i) {
    const double f = i / 1000.0;
    const glm::mat3 m = frames.at(f);
    ASSERT_LT(angle_between(m, align_frame(cg::catmull_rom_loop(level, f).derivative)), 1e-4f) << "f = " << f;
    ASSERT_NEAR(m[1].y, 1.0f, 1e-6f) << "f = " << f;
  }
}

TEST(PathFrames, leftover_twist_is_spread_so_the_frame_is_continuous_and_periodic) {
  const PathFrames frames(kTwistingLoop);
  EXPECT_GT(std::abs(frames.leftover_twist()), 0.05f) << "this loop should twist";
  // Across the lap boundary, from either side.
  EXPECT_LT(angle_between(frames.at(1.0 - 1e-7), frames.at(0.0)), 1e-4f);
  EXPECT_LT(angle_between(frames.at(-1e-7), frames.at(0.0)), 1e-4f);
  // Periodic: the same frame a whole number of laps later or earlier.
  for (double f : {0.0, 0.13, 0.5, 0.77})
    for (double laps : {1.0, 3.0, -2.0}) EXPECT_LT(angle_between(frames.at(f + laps), frames.at(f)), 1e-4f);
  // Continuous at every stored step too, where a query switches to the next stored frame.
  for (int k = 0; k < frames.steps(); ++k) {
    const double f = static_cast<double>(k) / frames.steps();
    ASSERT_LT(angle_between(frames.at(f - 1e-7), frames.at(f + 1e-7)), 1e-4f) << "step " << k;
  }
}

TEST(PathFrames, stored_steps_are_as_good_as_far_finer_integration) {
  // Double reflection from the stored step before a query, against the slides' rule at 64 times
  // finer steps with the same twist spread: they agree to a few 1e-5 rad (5e-4 allowed).
  for (const Points& loop : {kStaffLoop, kTwistingLoop}) {
    const PathFrames frames(loop);
    const int steps = frames.steps() * 64 * 16;
    const std::vector<glm::vec3> ups = slides_rule_up(loop, steps);
    const float twist = std::atan2(glm::dot(glm::cross(ups[steps], ups[0]), frames.tangent(0.0)), glm::dot(ups[steps], ups[0]));
    EXPECT_NEAR(twist, frames.leftover_twist(), 5e-4f);
    for (int i = 0; i < steps; i += 97) {
      const double f = static_cast<double>(i) / steps;
      const glm::vec3 x = frames.tangent(f);
      const float a = twist * static_cast<float>(f);
      const glm::vec3 y = std::cos(a) * ups[i] + std::sin(a) * glm::cross(x, ups[i]);
      ASSERT_LT(angle(frames.at(f)[1], y), 5e-4f) << "f = " << f;
    }
  }
}

TEST(PathFrames, never_nan_for_degenerate_paths) {
  const Points cases[] = {
      {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}},        // zero length
      {{0, 0, 0}, {0, 0, 0}, {3, 0, 0}, {3, 2, 0}},        // repeated points: the curve stops
      {{0, -2, 0}, {0, 0, 0}, {0, 2, 0}, {0, 0, 0.001f}},  // starts straight up, along Y_0
      {{0, 0, 0}, {0, 5, 0}, {0, 0, 0}, {0, 5, 0}},        // goes up and down one line
      {{0, 0, 0}, {4, 0, 0}},                               // fewer than 4 points
      {},
  };
  for (const Points& loop : cases) {
    const PathFrames frames(loop);
    EXPECT_TRUE(std::isfinite(frames.leftover_twist()));
    for (int i = 0; i <= 4000; ++i) {
      const glm::mat3 m = frames.at(i / 4000.0);
      ASSERT_TRUE(finite(m)) << "loop " << (&loop - cases) << ", f = " << i / 4000.0;
      ASSERT_TRUE(orthonormal(m, 1e-4f)) << "loop " << (&loop - cases) << ", f = " << i / 4000.0;
    }
  }
}

TEST(PathFrames, align_frame_is_one_step_of_the_slides_rule) {
  const glm::vec3 tangent(1, 2, -0.5f), up(0.3f, 1, 0.2f);
  const glm::vec3 x = glm::normalize(tangent);
  const glm::vec3 z = glm::normalize(glm::cross(x, glm::normalize(up)));
  const glm::mat3 m = align_frame(tangent, up);
  EXPECT_LT(angle_between(m, glm::mat3(x, glm::normalize(glm::cross(z, x)), z)), 1e-6f);
  // A tangent along the previous up has no roll to carry: still a frame, never NaN.
  for (const glm::vec3 along : {up, -up, glm::vec3(0, 0, 1)}) {
    const glm::mat3 f = align_frame(along, along == glm::vec3(0, 0, 1) ? glm::vec3(0, 0, 1) : up);
    EXPECT_TRUE(finite(f));
    EXPECT_TRUE(orthonormal(f, 1e-5f));
  }
}

}  // namespace
