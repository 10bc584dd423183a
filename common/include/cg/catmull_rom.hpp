#pragma once
// Catmull-Rom curves through control points, closed into a loop (the course's convention): with
// N points, segment k runs from point k to point k+1 (mod N), so the curve passes through point k
// at parameter k/N. The parameter is a lap fraction; any real value is taken modulo 1.
#include <span>

#include <glm/glm.hpp>

namespace cg {

struct CurveSample {
  glm::vec3 position;
  glm::vec3 derivative;  // d(position)/d(lap fraction)
};

// Requires points.size() >= 4 (the course's minimum; 1..3 points still give a finite answer).
CurveSample catmull_rom_loop(std::span<const glm::vec3> points, double lap_fraction);

}  // namespace cg
