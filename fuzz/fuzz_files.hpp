#pragma once
// For the fuzz targets that go through files (the block reader, image decoding, the writers):
// a private scratch folder per process, removed at exit, and a helper that puts an input there.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace cg::fuzz {

// The process's scratch folder under $TMPDIR (or /tmp), made on first use, removed at exit.
inline const std::string& scratch_folder() {
  struct Folder {
    std::string path;
    Folder() {
      const char* tmp = std::getenv("TMPDIR");
      path = std::string(tmp && *tmp ? tmp : "/tmp") + "/cg-fuzz-XXXXXX";
      if (!::mkdtemp(path.data())) std::abort();
    }
    ~Folder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Folder folder;
  return folder.path;
}

// Writes `data` to `name` in `folder` (default: the scratch folder) and returns its path.
inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& name,
                               const std::string& folder = scratch_folder()) {
  const std::string path = folder + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  return path;
}

}  // namespace cg::fuzz
