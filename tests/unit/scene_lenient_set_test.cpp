// The lenient test set (tests/data/lenient/): scene files written as students write them for
// their own engines. Every one loads by default, with at least one warning and each warning
// naming its file and line, and every one is refused by strict reading.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cg/error.hpp"
#include "cg/model_io.hpp"
#include "primitives/primitives.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cg::scene;

std::vector<fs::path> lenient_set() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(cg::test::source_dir() + "/tests/data/lenient"))
    if (e.path().extension() == ".xml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// A folder with the set's files beside the models they name.
std::string folder_with_models() {
  const std::string dir = cg::test::scratch_dir("lenient_set");
  namespace p = cg::primitives;
  cg::write_model_file(dir + "/sphere.3d", p::sphere(1, 12, 8), cg::ModelFormat::kTriangles);
  cg::write_model_file(dir + "/box.3d", p::box(1, 1), cg::ModelFormat::kTriangles);
  cg::write_model_file(dir + "/plane.3d", p::plane(4, 2), cg::ModelFormat::kTriangles);
  cg::write_model_file(dir + "/cone.3d", p::cone(1, 2, 8, 2), cg::ModelFormat::kTriangles);
  for (const fs::path& f : lenient_set()) fs::copy_file(f, dir + "/" + f.filename().string());
  return dir;
}

TEST(LenientSet, every_file_loads_with_warnings_and_strict_refuses_it) {
  const std::string dir = folder_with_models();
  const std::vector<fs::path> files = lenient_set();
  ASSERT_GE(files.size(), 12u);
  std::size_t loaded = 0, refused = 0;
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.filename().string());
    const std::string path = dir + "/" + f.filename().string();
    try {
      const Scene s = load_scene(path);
      EXPECT_FALSE(s.warnings.empty());
      for (const std::string& w : s.warnings) EXPECT_EQ(w.rfind(path + ":", 0), 0u) << w;
      EXPECT_FALSE(s.groups.empty());
      ++loaded;
    } catch (const cg::UserError& e) {
      ADD_FAILURE() << "refused by default: " << e.what();
    }
    LoadOptions strict;
    strict.strict = true;
    try {
      load_scene(path, strict);
      ADD_FAILURE() << "loaded strictly";
    } catch (const cg::UserError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
      ++refused;
    }
  }
  std::printf("lenient set: %zu of %zu files load by default, %zu refused by --strict\n", loaded, files.size(), refused);
}

}  // namespace
