// Float formatting benchmark: the shortest round-trip text of the floats a generator writes (the
// vertices of sphere 1 300 300, and uniformly random floats in [-1, 1]) through
//   dragonbox - cg::format_float: libfmt's Dragonbox digits, the project's layout (in use),
//   exact     - the exact-integer formatter float_text.cpp held before (bench/tools),
//   fmt       - fmt::format_to(out, FMT_COMPILE("{}"), x), libfmt's whole public path,
//   to_chars  - std::to_chars(out, end, x) (libstdc++'s Ryu),
// run in turn (one pass of each, again and again) in this one process; CPU time per float.
// Prints the median ns a float of each and each one's median ratio to dragonbox with its spread.
// Usage: bench_float_text_bench [rounds]   (default 31)
#include <fmt/compile.h>
#include <fmt/format.h>
#include <time.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "cg/float_text.hpp"
#include "primitives/primitives.hpp"
#include "tools/machine_info.hpp"

namespace cg::bench {
char* exact_format_float(char* out, float x);
}

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}


using Formatter = char* (*)(char*, float);

struct Way {
  const char* name;
  Formatter format;
};

char* with_fmt(char* out, float x) { return fmt::format_to(out, FMT_COMPILE("{}"), x); }
char* with_to_chars(char* out, float x) { return std::to_chars(out, out + cg::kMaxFloatChars, x).ptr; }

void run(const char* what, const std::vector<float>& values, int rounds) {
  const Way ways[] = {{"dragonbox", cg::format_float}, {"exact", cg::bench::exact_format_float},
                      {"fmt", with_fmt}, {"to_chars", with_to_chars}};
  constexpr int kWays = sizeof ways / sizeof ways[0];
  std::vector<char> text(values.size() * (cg::kMaxFloatChars + 1));
  std::vector<double> ns[kWays];
  std::size_t bytes[kWays] = {};
  for (int r = 0; r < rounds; ++r)
    for (int w = 0; w < kWays; ++w) {
      const double t0 = cpu_seconds();
      char* p = text.data();
      for (float x : values) p = ways[w].format(p, x), *p++ = ' ';
      ns[w].push_back((cpu_seconds() - t0) * 1e9 / static_cast<double>(values.size()));
      bytes[w] = static_cast<std::size_t>(p - text.data());
    }
  std::printf("\n%s (%zu floats):\n\n| way | ns a float (median) | time / dragonbox (median, min-max) | bytes |\n|---|---|---|---|\n",
              what, values.size());
  for (int w = 0; w < kWays; ++w) {
    std::vector<double> ratio;
    for (int r = 0; r < rounds; ++r) ratio.push_back(ns[w][r] / ns[0][r]);
    const auto [lo, hi] = std::minmax_element(ratio.begin(), ratio.end());
    std::printf("| %s | %.1f | %.2f (%.2f-%.2f) | %zu |\n", ways[w].name, median(ns[w]), median(ratio), *lo, *hi, bytes[w]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 31;
  const std::string load_before = cg::bench::load_average();
  std::vector<float> sphere;
  for (const cg::Vertex& v : cg::primitives::sphere(1, 300, 300).vertices)
    sphere.insert(sphere.end(), {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z, v.uv.x, v.uv.y});
  std::vector<float> random(sphere.size());
  std::mt19937 engine(12);
  std::uniform_real_distribution<float> spread(-1.0f, 1.0f);
  for (float& x : random) x = spread(engine);
  run("sphere 1 300 300, every vertex number", sphere, rounds);
  run("uniform random in [-1, 1]", random, rounds);
  std::printf("\n%d rounds in turn, CPU time of this thread; load average %s before, %s after; %s\n", rounds,
              load_before.c_str(), cg::bench::load_average().c_str(), cg::bench::machine().c_str());
  return 0;
}
