// libFuzzer target: a Wavefront OBJ with its material library, read through files as the engine
// reads a <model file="....obj">: cg::import::read_model on model.obj, which names
// materials.mtl (assimp's MTL parser: reached by no other target), then every texture the
// materials name inside the scratch folder through cg::read_image.
// Input: the OBJ's text, a line "%%", then the .mtl's text. Without that line the whole input is
// the .mtl, under a fixed OBJ whose two triangles use materials "a" and "b". An OBJ without an
// mtllib statement gets "mtllib materials.mtl" in front. The folder also holds tex.png (a 2x2
// image) for map_ statements to name.
// Contract under test: read_model either throws cg::UserError or returns a model that passes
// check_imported (fuzz_import_check.hpp); a texture either reads as an image with as many pixels
// as its sides say, or throws cg::UserError.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "cg/error.hpp"
#include "cg/image.hpp"
#include "cg/import.hpp"
#include "fuzz_files.hpp"
#include "fuzz_import_check.hpp"

namespace {

constexpr std::string_view kFixedObj =
    "mtllib materials.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
    "usemtl a\nf 1/1 2/2 3/3\nusemtl b\nf 2/2 4/1 3/3\n";

const std::string& folder() {
  static const std::string path = [] {
    const std::string& dir = cg::fuzz::scratch_folder();
    std::filesystem::copy_file(CG_FUZZ_TINY_PNG, dir + "/tex.png", std::filesystem::copy_options::overwrite_existing);
    return dir;
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string obj, mtl;
  const std::size_t cut = input.starts_with("%%\n") ? 0 : input.find("\n%%\n");
  if (cut == std::string_view::npos) {
    obj = kFixedObj;
    mtl = input;
  } else {
    obj = input.substr(0, cut == 0 ? 0 : cut + 1);
    mtl = input.substr(cut == 0 ? 3 : cut + 4);
    if (obj.find("mtllib") == std::string::npos) obj.insert(0, "mtllib materials.mtl\n");
  }
  const std::string& dir = folder();
  const std::string path = cg::fuzz::write_input(reinterpret_cast<const std::uint8_t*>(obj.data()), obj.size(), "model.obj", dir);
  cg::fuzz::write_input(reinterpret_cast<const std::uint8_t*>(mtl.data()), mtl.size(), "materials.mtl", dir);
  cg::import::Model model;
  try {
    model = cg::import::read_model(path, cg::import::Format::kObj);
  } catch (const cg::UserError&) {
    return 0;
  }
  cg::fuzz::check_imported(model);
  static const std::string inside = std::filesystem::canonical(dir).string() + "/";
  for (const cg::import::Texture& t : model.textures) {
    std::error_code error;
    if (t.file.empty() || !std::filesystem::weakly_canonical(t.file, error).string().starts_with(inside) || error)
      continue;
    try {
      const cg::Image image = cg::read_image(t.file);
      CG_FUZZ_CHECK(image.pixels.size() == static_cast<std::size_t>(image.width) * image.height * 4);
    } catch (const cg::UserError&) {
    }
  }
  return 0;
}
