#include "support/paths.hpp"

#include <unistd.h>

#include <filesystem>
#include <string>

namespace cg::test {

std::string source_dir() { return CG_SOURCE_DIR; }
std::string binary_dir() { return CG_BINARY_DIR; }
std::string official_dir() { return CG_OFFICIAL_DIR; }

bool official_available() {
  namespace fs = std::filesystem;
  for (const char* phase : {"phase_1", "phase_2", "phase_3", "phase_4"})
    if (!fs::is_directory(fs::path(official_dir()) / phase)) return false;
  return true;
}

std::string scratch_dir(const std::string& name) {
  namespace fs = std::filesystem;
  // One folder per process too: ctest runs each test of a suite as its own process, in parallel.
  const fs::path dir = fs::path(binary_dir()) / "test-scratch" / (name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

}  // namespace cg::test
