// Reader benchmark: times cg::read_model_file on each file named on the command line and prints
// one line per file (seconds, MB/s, triangles). With no arguments it writes a sphere 1 1000 1000
// in both .3d forms to a temporary folder and reads those, so bench/run.sh can call it bare.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cg/error.hpp"
#include "cg/model_io.hpp"
#include "primitives/primitives.hpp"

namespace {

int read_one(const std::string& path) {
  const double megabytes = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  const auto start = std::chrono::steady_clock::now();
  const cg::Mesh mesh = cg::read_model_file(path);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("read %s: %.3f s, %.1f MB, %.0f MB/s, %zu triangles\n", path.c_str(), seconds, megabytes,
              megabytes / seconds, mesh.triangle_count());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::vector<std::string> files(argv + 1, argv + argc);
    std::filesystem::path scratch;
    if (files.empty()) {
      scratch = std::filesystem::temp_directory_path() / ("cg_model_read_bench_" + std::to_string(::getpid()));
      std::filesystem::create_directories(scratch);
      const cg::Mesh sphere = cg::primitives::sphere(1, 1000, 1000);
      files = {(scratch / "sphere.3d.indexed").string(), (scratch / "sphere.3d").string()};
      cg::write_model_file(files[0], sphere, cg::ModelFormat::kIndexed);
      cg::write_model_file(files[1], sphere, cg::ModelFormat::kTriangles);
    }
    for (const std::string& f : files) read_one(f);
    if (!scratch.empty()) std::filesystem::remove_all(scratch);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "model_read_bench: %s\n", e.what());
    return 1;
  }
}
