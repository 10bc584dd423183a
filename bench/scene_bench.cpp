// Scene loading and evaluation at scale: a generated scene of 10 000 groups, each below the root
// with a timed Catmull-Rom translate (half of them aligned), a timed rotate, a static rotate and a
// scale, and one model (three distinct files, so dedupe is exercised). The tree is two levels
// deep (root, 99 groups, 100 groups under each), well within the XML parser's depth limit.
//
// Every figure comes from runs in turn in this one process:
//   load       parse_scene on the text in memory, models read (they are small), in turn with
//   load_file  load_scene from disk (the same text): ratio load_file / load;
//   eval       anim::Animator::evaluate for one frame, storage reused, t stepping by 1/60 s, in
//              turn with
//   naive      the same frame transform by transform: transform_matrix() each (which integrates
//              an aligned path's frames afresh on every call) and a full 4x4 product, as the
//              engine evaluated before the Animator: ratio naive / eval (201 pairs, as naive
//              is slow; eval also alone, 2000 frames).
// Printed: each one's median with the 10th/90th percentiles, and the median of the pairs'
// ratios with their min-max; the load average before and after, and the machine.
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
#include "tools/machine_info.hpp"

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

void print_ratio(const char* what, std::vector<double> r) {
  std::sort(r.begin(), r.end());
  std::printf("%-17s %.2f (%.2f-%.2f), median (min-max) of %zu pairs in turn\n", what, r[r.size() / 2], r.front(),
              r.back(), r.size());
}

// The frame as the engine evaluated it before the Animator: every transform's matrix on its own,
// multiplied in with full 4x4 products. Pre-order groups: a parent's matrix is ready first.
void evaluate_naive(const cg::scene::Scene& scene, double t, std::vector<glm::mat4>& world,
                    std::vector<cg::anim::DrawItem>& items) {
  items.clear();
  for (std::size_t g = 0; g < scene.groups.size(); ++g) {
    const cg::scene::Group& group = scene.groups[g];
    glm::mat4 m = group.parent >= 0 ? world[static_cast<std::size_t>(group.parent)] : glm::mat4(1.0f);
    for (const cg::scene::Transform& tr : group.transforms) m = m * cg::anim::transform_matrix(tr, t);
    world[g] = m;
    for (const cg::scene::Model& model : group.models)
      items.push_back({m, model.mesh, model.texture, &model.material, &model, g});
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int total = argc > 1 ? std::atoi(argv[1]) : 10000;
  const std::string load_before = cg::bench::load_average();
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

  constexpr int kFrames = 2000, kPairs = 201;
  std::vector<double> eval, eval_alone, naive, eval_ratio;
  cg::anim::Frame frame;
  cg::anim::Animator animator(scene);  // what the renderers use: static runs pre-multiplied
  animator.evaluate(0.0, frame);       // warm the storage
  std::vector<glm::mat4> naive_world(scene.groups.size());
  std::vector<cg::anim::DrawItem> naive_items;
  evaluate_naive(scene, 0.0, naive_world, naive_items);
  double checksum = 0.0, largest_difference = 0.0;
  for (int i = 0; i < kFrames; ++i) {
    const auto t0 = Clock::now();
    animator.evaluate(i / 60.0, frame);
    eval_alone.push_back(ms_since(t0));
    checksum += frame.items.back().world[3][0];
  }
  for (int i = 0; i < kPairs; ++i) {
    auto t0 = Clock::now();
    animator.evaluate(i / 60.0, frame);
    eval.push_back(ms_since(t0));
    t0 = Clock::now();
    evaluate_naive(scene, i / 60.0, naive_world, naive_items);
    naive.push_back(ms_since(t0));
    eval_ratio.push_back(naive.back() / eval.back());
    checksum += frame.items.back().world[3][0] + naive_items.back().world[3][0];
    largest_difference = std::max(largest_difference, static_cast<double>(std::abs(
                                                          frame.items.back().world[3][0] - naive_items.back().world[3][0])));
  }
  std::vector<double> load_ratio;
  for (std::size_t i = 0; i < load.size(); ++i) load_ratio.push_back(load_file[i] / load[i]);
  print("load", stats(load), kLoadRuns);
  print("load_file", stats(load_file), kLoadRuns);
  print("eval alone", stats(eval_alone), kFrames);
  print("eval", stats(eval), kPairs);
  print("naive", stats(naive), kPairs);
  print_ratio("load_file / load", load_ratio);
  print_ratio("naive / eval", eval_ratio);
  std::printf("(checksum %g; the last model's x: the two evaluations differ by at most %g)\n", checksum,
              largest_difference);
  std::printf("load average %s before, %s after; %s\n", load_before.c_str(), cg::bench::load_average().c_str(),
              cg::bench::machine().c_str());
  if (!std::getenv("CG_BENCH_KEEP")) fs::remove_all(dir);
  return 0;
}
