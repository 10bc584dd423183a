// Scene loading and evaluation at scale: a generated scene of 10 000 groups, each below the root
// with a timed Catmull-Rom translate (half of them aligned), a timed rotate, a static rotate and a
// scale, and one model (three distinct files, so dedupe is exercised). The tree is two levels
// deep (root, 99 groups, 100 groups under each), well within the XML parser's depth limit.
//
// Prints the median (and the 10th/90th percentiles) of:
//   load       parse_scene on the text in memory, models read (they are small)
//   load_file  load_scene from disk
//   eval       anim::Animator::evaluate for one frame, storage reused, t stepping by 1/60 s
// Usage: bench_scene_bench [groups=10000]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "anim/evaluate.hpp"
#include "cg/model_io.hpp"
#include "primitives/primitives.hpp"
#include "scene/scene.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string group_xml(int i, bool open) {
  const double r = 2.0 + (i % 17);
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "<group><transform>"
                "<translate time=\"%d\" align=\"%s\">"
                "<point x=\"%g\" y=\"0\" z=\"0\"/><point x=\"0\" y=\"1\" z=\"%g\"/>"
                "<point x=\"-%g\" y=\"0\" z=\"0\"/><point x=\"0\" y=\"-1\" z=\"-%g\"/></translate>"
                "<rotate time=\"%d\" x=\"0\" y=\"1\" z=\"0\"/>"
                "<rotate angle=\"%d\" x=\"1\" y=\"0\" z=\"0\"/>"
                "<scale x=\"0.5\" y=\"0.5\" z=\"0.5\"/>"
                "</transform><models><model file=\"m%d.3d\"/></models>%s",
                5 + i % 11, i % 2 ? "true" : "false", r, r, r, r, 2 + i % 7, i % 360, i % 3,
                open ? "" : "</group>");
  return buf;
}

// root + `branches` children + the rest spread under them, `total` groups in all.
std::string make_scene(int total) {
  const int branches = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(total))));
  std::string xml = "<world><camera><position x=\"50\" y=\"50\" z=\"50\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/></camera>"
                    "<group>\n";
  int made = 1, id = 0;
  for (int b = 0; b < branches && made < total; ++b) {
    xml += group_xml(id++, true);
    ++made;
    const int leaves = (total - made) / (branches - b);
    for (int l = 0; l < leaves && made < total; ++l, ++made) xml += group_xml(id++, false);
    xml += "</group>\n";
  }
  xml += "</group></world>\n";
  return xml;
}

struct Stats {
  double p10, median, p90;
};

Stats stats(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  auto at = [&ms](double q) { return ms[static_cast<std::size_t>(q * static_cast<double>(ms.size() - 1))]; };
  return {at(0.1), at(0.5), at(0.9)};
}

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void print(const char* what, const Stats& s, int runs) {
  std::printf("%-10s median %9.3f ms   p10 %9.3f   p90 %9.3f   (%d runs)\n", what, s.median, s.p10, s.p90, runs);
}

}  // namespace

int main(int argc, char** argv) {
  const int total = argc > 1 ? std::atoi(argv[1]) : 10000;
  const fs::path dir = fs::temp_directory_path() / ("cg_scene_bench_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  cg::write_model_file((dir / "m0.3d").string(), cg::primitives::box(1, 1), cg::ModelFormat::kTriangles);
  cg::write_model_file((dir / "m1.3d").string(), cg::primitives::sphere(1, 8, 8), cg::ModelFormat::kIndexed);
  cg::write_model_file((dir / "m2.3d").string(), cg::primitives::cone(1, 2, 8, 2), cg::ModelFormat::kTriangles);
  const std::string text = make_scene(total);
  const std::string file = (dir / "bench.xml").string();
  std::ofstream(file) << text;

  constexpr int kLoadRuns = 21;
  std::vector<double> load, load_file;
  cg::scene::Scene scene;
  for (int i = 0; i < kLoadRuns; ++i) {
    auto t0 = Clock::now();
    scene = cg::scene::parse_scene(text, file);
    load.push_back(ms_since(t0));
    t0 = Clock::now();
    scene = cg::scene::load_scene(file);
    load_file.push_back(ms_since(t0));
  }

  std::size_t transforms = 0, models = 0;
  for (const auto& g : scene.groups) {
    transforms += g.transforms.size();
    models += g.models.size();
  }
  std::printf("scene: %zu groups, %zu transforms, %zu models, %zu distinct meshes, %zu KiB of XML\n",
              scene.groups.size(), transforms, models, scene.meshes.size(), text.size() / 1024);

  constexpr int kFrames = 2000;
  std::vector<double> eval;
  cg::anim::Frame frame;
  cg::anim::Animator animator(scene);  // what the renderers use: static runs pre-multiplied
  animator.evaluate(0.0, frame);       // warm the storage
  double checksum = 0.0;
  for (int i = 0; i < kFrames; ++i) {
    const auto t0 = Clock::now();
    animator.evaluate(i / 60.0, frame);
    eval.push_back(ms_since(t0));
    checksum += frame.items.back().world[3][0];
  }
  print("load", stats(load), kLoadRuns);
  print("load_file", stats(load_file), kLoadRuns);
  print("eval", stats(eval), kFrames);
  std::printf("(checksum %g)\n", checksum);
  if (!std::getenv("CG_BENCH_KEEP")) fs::remove_all(dir);
  return 0;
}
