// roll: how far the aligned frame (the slides' carried up, engine/anim/path_frames) of a timed
// translate has rolled away from a level one (up as near world +Y as a vector across the tangent
// can be), at given scene times.
//
//   roll PERIOD X,Y,Z X,Y,Z X,Y,Z X,Y,Z [...] -- T [T ...]
//       the path's period in seconds and its points; one "T LAP_FRACTION DEGREES" line per time
//
// The angle is signed, about the tangent (right-handed). make-figures.sh compiles it with
// path_frames.cpp and catmull_rom.cpp, the code the engine runs.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "anim/path_frames.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> a(argv + 1, argv + argc);
  std::size_t k = 1;
  std::vector<glm::vec3> points;
  for (; k < a.size() && a[k] != "--"; ++k) {
    glm::vec3 p;
    if (std::sscanf(a[k].c_str(), "%f,%f,%f", &p.x, &p.y, &p.z) != 3)
      return std::fprintf(stderr, "roll: point %s is not X,Y,Z\n", a[k].c_str()), 2;
    points.push_back(p);
  }
  const double period = a.empty() ? 0.0 : std::atof(a[0].c_str());
  if (!(period > 0.0) || points.size() < 4 || k + 1 >= a.size())
    return std::fprintf(stderr, "usage: roll PERIOD X,Y,Z X,Y,Z X,Y,Z X,Y,Z [...] -- T [T ...]\n"), 2;
  const cg::anim::PathFrames frames(points);
  for (++k; k < a.size(); ++k) {
    const double t = std::atof(a[k].c_str());
    const double f = t / period - std::floor(t / period);
    const glm::mat3 carried = frames.at(f);
    const glm::vec3 level = cg::anim::align_frame(carried[0])[1];
    const float angle = std::atan2(glm::dot(glm::cross(level, carried[1]), carried[0]), glm::dot(level, carried[1]));
    std::printf("%g %.4f %.1f\n", t, f, angle * 180.0 / 3.14159265358979323846);
  }
  return 0;
}
