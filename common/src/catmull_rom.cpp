#include "cg/catmull_rom.hpp"

#include <cmath>

namespace cg {

CurveSample catmull_rom_loop(std::span<const glm::vec3> points, double lap_fraction) {
  const std::size_t n = points.size();
  if (n == 0) return {glm::vec3(0.0f), glm::vec3(0.0f)};
  double f = lap_fraction - std::floor(lap_fraction);  // [0, 1]; may round up to exactly 1
  double scaled = f * static_cast<double>(n);
  auto segment = static_cast<std::size_t>(std::floor(scaled));
  if (segment >= n) segment = 0, scaled = 0.0;
  const float t = static_cast<float>(scaled - static_cast<double>(segment));

  // The neighbours around the loop, wrapped without integer division (this runs per model per
  // frame).
  const std::size_t i0 = segment == 0 ? n - 1 : segment - 1;
  const std::size_t i2 = segment + 1 == n ? 0 : segment + 1;
  const std::size_t i3 = i2 + 1 == n ? 0 : i2 + 1;
  const glm::vec3& p0 = points[i0];
  const glm::vec3& p1 = points[segment];
  const glm::vec3& p2 = points[i2];
  const glm::vec3& p3 = points[i3];

  // Matrix form with tension 1/2: P(t) = [t³ t² t 1] · M · [p0 p1 p2 p3]ᵀ, where
  //   M = [ -0.5  1.5 -1.5  0.5 ]
  //       [  1   -2.5  2   -0.5 ]
  //       [ -0.5  0    0.5  0   ]
  //       [  0    1    0    0   ]
  const glm::vec3 a = -0.5f * p0 + 1.5f * p1 - 1.5f * p2 + 0.5f * p3;
  const glm::vec3 b = p0 - 2.5f * p1 + 2.0f * p2 - 0.5f * p3;
  const glm::vec3 c = -0.5f * p0 + 0.5f * p2;
  const glm::vec3 d = p1;
  const glm::vec3 position = ((a * t + b) * t + c) * t + d;
  const glm::vec3 per_segment = (3.0f * a * t + 2.0f * b) * t + c;
  return {position, per_segment * static_cast<float>(n)};
}

}  // namespace cg
