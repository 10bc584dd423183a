// world_matrices: the engine's world matrix of every group of a scene at times spread over its
// animation, as JSON, for the tests that play an export in another player and compare
// (tests/player/play_three.mjs, play_blender.py). The engine's own evaluation (anim::Animator),
// no GL.
//   world_matrices SCENE.xml COUNT [LAPS [FPS]]
// The times are (i + 0.37) / COUNT * LAPS * CYCLE for i in [0, COUNT): off every key's time, where
// CYCLE is what the cycle layout of the export spans (the common cycle, or the longest period);
// with FPS, each rounded to a whole frame at FPS frames a second (the frames a player that
// counts frames, such as Blender, shows).
// Output: {"cycle": C, "groups": G, "shortest_period": [per group: the shortest period of the timed
// transforms from the root to it, 0 for none], "times": [...], "worlds": [[16 floats
// column-major] per group per time]}. Errors: one line on stderr, exit 1 (2 for bad arguments).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "anim/evaluate.hpp"
#include "cg/error.hpp"
#include "export/cycle.hpp"
#include "scene/scene.hpp"

namespace {

double period_of(const cg::scene::Transform& t) {
  if (const auto* spin = std::get_if<cg::scene::TimedRotate>(&t.op)) return spin->period;
  if (const auto* path = std::get_if<cg::scene::TimedTranslate>(&t.op)) return path->period;
  return 0.0;
}

// Per group, the shortest period on its path from the root (0: nothing there moves).
std::vector<double> shortest_periods(const cg::scene::Scene& scene) {
  std::vector<double> out(scene.groups.size(), 0.0);
  for (std::size_t g = 0; g < scene.groups.size(); ++g) {
    const int parent = scene.groups[g].parent;
    double shortest = parent >= 0 ? out[static_cast<std::size_t>(parent)] : 0.0;
    for (const cg::scene::Transform& t : scene.groups[g].transforms)
      if (const double p = period_of(t); p > 0) shortest = shortest > 0 ? std::min(shortest, p) : p;
    out[g] = shortest;
  }
  return out;
}

double export_cycle(const cg::scene::Scene& scene) {
  std::vector<double> periods;
  for (const cg::scene::Group& g : scene.groups)
    for (const cg::scene::Transform& t : g.transforms)
      if (const double p = period_of(t); p > 0) periods.push_back(p);
  // The same limit as the export's default (export/scene_export.hpp, max_common_cycle).
  const double seconds = cg::gltf_export::common_cycle(periods, 3600).seconds;
  return seconds > 0 ? seconds : 1.0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 5) {
    std::fprintf(stderr, "usage: world_matrices SCENE.xml COUNT [LAPS [FPS]]\n");
    return 2;
  }
  const int count = std::atoi(argv[2]);
  const double laps = argc >= 4 ? std::atof(argv[3]) : 1.0;
  const double fps = argc == 5 ? std::atof(argv[4]) : 0.0;
  if (count < 1 || !(laps > 0) || fps < 0) {
    std::fprintf(stderr, "world_matrices: COUNT must be >= 1, LAPS > 0 and FPS >= 0\n");
    return 2;
  }
  try {
    const cg::scene::Scene scene = cg::scene::load_scene(argv[1]);
    const double cycle = export_cycle(scene);
    cg::anim::Animator animator(scene);
    cg::anim::Frame frame;
    std::string out = "{\"cycle\": " + std::to_string(cycle) + ", \"groups\": " + std::to_string(scene.groups.size());
    std::string times = ", \"times\": [", worlds = ", \"worlds\": [";
    char buf[48];
    out += ", \"shortest_period\": [";
    const std::vector<double> shortest = shortest_periods(scene);
    for (std::size_t g = 0; g < shortest.size(); ++g) {
      std::snprintf(buf, sizeof buf, "%s%.17g", g ? ", " : "", shortest[g]);
      out += buf;
    }
    out += "]";
    for (int i = 0; i < count; ++i) {
      double t = (i + 0.37) / count * laps * cycle;
      if (fps > 0) t = std::round(t * fps) / fps;
      animator.evaluate(t, frame);
      std::snprintf(buf, sizeof buf, "%s%.17g", i ? ", " : "", t);
      times += buf;
      worlds += i ? ", [" : "[";
      const auto& world = animator.group_world();
      for (std::size_t g = 0; g < world.size(); ++g) {
        worlds += g ? ", [" : "[";
        for (int k = 0; k < 16; ++k) {
          std::snprintf(buf, sizeof buf, "%s%.9g", k ? ", " : "", static_cast<double>(world[g][k / 4][k % 4]));
          worlds += buf;
        }
        worlds += "]";
      }
      worlds += "]";
    }
    std::printf("%s%s]%s]}\n", out.c_str(), times.c_str(), worlds.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
