#pragma once
// The aligned orientation (`align="true"`) along one closed Catmull-Rom path, as a pure function
// of the lap fraction.
//
// The course's slides define it with state carried from frame to frame:
//   X_i = the curve's unit tangent,  Z_i = normalize(X_i × Y_{i-1}),  Y_i = normalize(Z_i × X_i),
//   Y_0 = (0, 1, 0),
// which, in small steps, is a rotation-minimising frame: Y is turned only as much as the tangent
// turns, never about it. The staff's engine runs that rule once per drawn frame. Here the same
// frame is integrated once, when the path is loaded, from lap fraction 0 in fixed fine steps by
// double reflection (Wang, Jüttler, Zheng and Liu, "Computation of rotation minimizing frames",
// ACM TOG 2008), and stored; a query steps from the stored frame before it to its own point.
// Where a non-planar loop's frame comes back turned about the tangent after one lap, that
// leftover twist is spread evenly over the lap (a turn of twist·f about the tangent at lap
// fraction f), so the orientation is continuous and periodic: the same at f and f + 1.
//
// Invariants: every frame is orthonormal and right-handed (columns X, Y, Z; det +1), finite for
// any points (repeated points, a tangent along the carried Y, a path of zero length); the frame
// at lap fraction 0 is the slides' first step, align_frame(tangent(0), (0, 1, 0)).
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "cg/catmull_rom.hpp"

namespace cg::anim {

// One step of the slides' rule: X = normalize(tangent), Z = normalize(X × previous_up),
// Y = Z × X, as columns (X, Y, Z). Where the tangent is zero or not finite, X is +X; where it is
// within ~2.6° of previous_up's line (no roll is defined there), previous_up is replaced by the
// vector across it that world -Z (or, for a previous_up along Z, world +X) gives.
glm::mat3 align_frame(glm::vec3 tangent, glm::vec3 previous_up = glm::vec3(0.0f, 1.0f, 0.0f));

class PathFrames {
 public:
  // Integration steps per segment of the loop (a segment runs between two consecutive points).
  // The staff's engine at 60 frames a second takes 150 per segment of test_3_1; double
  // reflection (fourth order) at 16 agrees with the slides' rule carried in 200 000 steps a lap to
  // 2e-5 rad there (the rule's own float rounding; 8 steps give 5e-5, 4 give 2e-4). Each step
  // keeps its point, tangent and up (36 bytes: 2.3 KB for test_3_1's loop), so a query evaluates
  // the curve only where it is asked.
  static constexpr int kStepsPerSegment = 16;

  explicit PathFrames(std::span<const glm::vec3> points);

  // The frame at `lap_fraction` (any real; taken modulo 1): columns X (the unit tangent),
  // Y (the carried up), Z.
  glm::mat3 at(double lap_fraction) const;
  // The same, for a lap fraction already in [0, 1) whose curve sample the caller holds
  // (catmull_rom_loop(points, lap_fraction)): saves evaluating the curve there again.
  glm::mat3 at(double lap_fraction, const CurveSample& sample) const;

  // The unit tangent used at `lap_fraction`: the curve's derivative, or where it vanishes the
  // direction the curve moves on to, or +X on a path that never moves.
  glm::vec3 tangent(double lap_fraction) const;

  // Radians the carried frame has turned about the tangent after one lap (before spreading);
  // 0 for a planar loop.
  float leftover_twist() const { return twist_; }
  int steps() const { return static_cast<int>(steps_.size()); }

 private:
  struct Point {
    glm::vec3 position;
    glm::vec3 tangent;  // unit
  };
  Point point(double lap_fraction) const;
  glm::vec3 unit_tangent(const CurveSample& sample, double lap_fraction) const;

  // Lap fraction k / steps: where the curve is, its unit tangent, and the carried Y there
  // (before the twist is spread).
  struct Step {
    Point at;
    glm::vec3 up;
  };

  std::vector<glm::vec3> points_;
  float tiny_ = 0.0f;         // derivatives shorter than this count as zero
  std::vector<Step> steps_;
  float twist_ = 0.0f;
};

}  // namespace cg::anim
