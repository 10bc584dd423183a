// Reader benchmark, in turn: cg::read_model_file on each file against reading the same file's
// bytes into memory (the floor: what any reader must at least do), alternately in this one
// process, `rounds` pairs a file (default 7) after one warm-up pair (page cache, buffer pages).
// Printed a file: each side's median seconds, the reader's MB/s, and the median of the pairs'
// read / raw ratios with their min-max; then the load average and the machine. With no files it
// writes a sphere 1 1000 1000 in both .3d forms to a temporary folder and reads those, so
// bench/run.sh can call it bare.
// Usage: bench_model_read_bench [--rounds N] [FILE ...]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cg/error.hpp"
#include "cg/model_io.hpp"
#include "primitives/primitives.hpp"
#include "tools/machine_info.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// The file's bytes, read whole (the raw side); returns how many, so the read is not optimised away.
std::size_t read_raw(const std::string& path, std::vector<char>& buffer) {
  std::ifstream in(path, std::ios::binary);
  buffer.resize(static_cast<std::size_t>(std::filesystem::file_size(path)));
  in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  return static_cast<std::size_t>(in.gcount());
}

void read_in_turn(const std::string& path, int rounds) {
  const double megabytes = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::vector<double> reader, raw, ratio;
  std::vector<char> buffer;
  std::size_t triangles = cg::read_model_file(path).triangle_count();  // a warm-up pair, not counted:
  std::size_t bytes = read_raw(path, buffer);                          // page cache, buffer pages
  for (int i = 0; i < rounds; ++i) {
    auto t0 = Clock::now();
    triangles = cg::read_model_file(path).triangle_count();
    reader.push_back(seconds_since(t0));
    t0 = Clock::now();
    bytes += read_raw(path, buffer);
    raw.push_back(seconds_since(t0));
    ratio.push_back(reader.back() / raw.back());
  }
  std::printf("| %s | %.1f | %zu | %.3f | %.0f | %.4f | %.1f (%.1f-%.1f) |\n",
              std::filesystem::path(path).filename().c_str(), megabytes, triangles, median(reader),
              megabytes / median(reader), median(raw), median(ratio),
              *std::min_element(ratio.begin(), ratio.end()), *std::max_element(ratio.begin(), ratio.end()));
  if (bytes == 0) std::printf("(read no bytes)\n");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    int rounds = 7;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
      if (std::strcmp(argv[i], "--rounds") == 0 && i + 1 < argc) {
        rounds = std::max(1, std::atoi(argv[++i]));
      } else {
        files.emplace_back(argv[i]);
      }
    }
    const std::string load_before = cg::bench::load_average();
    std::filesystem::path scratch;
    if (files.empty()) {
      scratch = std::filesystem::temp_directory_path() / ("cg_model_read_bench_" + std::to_string(::getpid()));
      std::filesystem::create_directories(scratch);
      const cg::Mesh sphere = cg::primitives::sphere(1, 1000, 1000);
      files = {(scratch / "sphere.3d.indexed").string(), (scratch / "sphere.3d").string()};
      cg::write_model_file(files[0], sphere, cg::ModelFormat::kIndexed);
      cg::write_model_file(files[1], sphere, cg::ModelFormat::kTriangles);
    }
    for (const std::string& f : files)
      if (!std::filesystem::is_regular_file(f)) throw std::runtime_error(f + ": not a readable file");
    std::printf("Model reading, %d pairs in turn a file: read_model_file against reading the same bytes into "
                "memory.\n\n| file | MB | triangles | read s (median) | read MB/s | raw s (median) | read / raw "
                "(median, min-max) |\n|---|---|---|---|---|---|---|\n",
                rounds);
    for (const std::string& f : files) read_in_turn(f, rounds);
    std::printf("\nload average %s before, %s after; %s\n", load_before.c_str(), cg::bench::load_average().c_str(),
                cg::bench::machine().c_str());
    if (!scratch.empty()) std::filesystem::remove_all(scratch);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "model_read_bench: %s\n", e.what());
    return 1;
  }
}
