// Round trip: a scene exported as glTF, then drawn as one <model file="scene.glb"/> under the
// same camera and lights, draws as the original does (the golden rule of support/image_compare:
// the same pixels, within its tolerance). And the sampler the export writes is the one the
// renderer's textures use.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "export/assets_export.hpp"
#include "export/scene_export.hpp"
#include "platform/headless_renderer.hpp"
#include "render/gpu_texture.hpp"
#include "scene/scene.hpp"
#include "support/image_compare.hpp"
#include "support/model_fixtures.hpp"
#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

cg::Image render(const cg::scene::Scene& scene) {
  cg::platform::HeadlessRenderer renderer(scene, scene.window.width, scene.window.height);
  return renderer.render(0.0, cg::render::RenderOptions{});
}

class GltfRoundTrip : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    folder_ = new std::string(cg::test::scratch_dir("gltf_roundtrip"));
    cg::test::write_test_models(*folder_);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*folder_);
    delete folder_;
  }
  static std::string* folder_;
};
std::string* GltfRoundTrip::folder_ = nullptr;

TEST_P(GltfRoundTrip, the_exported_scene_loaded_as_one_model_draws_as_the_original) {
  const std::string name = GetParam();
  const std::string original_path = cg::test::copy_golden_scene(name, *folder_);
  const cg::scene::Scene original = cg::scene::load_scene(original_path);
  for (const char* ext : {".glb", ".gltf"}) {
    const std::string exported = name + "_exported" + ext;
    cg::gltf_export::write_scene(original, *folder_ + "/" + exported, {});
    // The same file with its group tree replaced by the exported file as one model.
    std::string xml = text_of(original_path);
    const auto first = xml.find("<group>"), last = xml.rfind("</group>");
    ASSERT_NE(first, std::string::npos);
    xml.replace(first, last + 8 - first, "<group><models><model file=\"" + exported + "\"/></models></group>");
    const std::string round_path = *folder_ + "/" + name + "_round" + ext + ".xml";
    std::ofstream(round_path) << xml;
    const cg::scene::Scene round = cg::scene::load_scene(round_path);
    const cg::Image expected = render(original), actual = render(round);
    const cg::test::GoldenDiff diff = cg::test::golden_diff(actual, expected);
    EXPECT_TRUE(cg::test::golden_matches(diff, expected.width, expected.height))
        << name << ext << ": " << diff.differing_pixels << " pixels differ, by up to " << diff.max_channel_difference;
  }
}

// Lit and unlit, textured, nested and non-uniform transforms, spot and many lights, a teapot,
// and an animated scene at t = 0 (the import reads the nodes' rest pose, which is t = 0).
INSTANTIATE_TEST_SUITE_P(GoldenScenes, GltfRoundTrip,
                         ::testing::Values("textured", "nested_transforms", "lit_specular", "spot_lit", "eight_lights",
                                           "primitive_teapot", "primitive_ring", "wire_box_axes", "animated"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(GltfSampler, the_exported_sampler_is_the_one_textures_are_drawn_with) {
  cg::scene::Scene empty;
  empty.groups.emplace_back();
  cg::platform::HeadlessRenderer context(empty, 8, 8);  // a current GL context
  cg::Image image;
  image.width = image.height = 4;
  image.pixels.assign(64, 128);
  const cg::render::GpuTexture texture(image);
  texture.bind(/*use_mipmaps=*/false);  // as the renderer binds it by default
  GLint wrap_s = 0, wrap_t = 0, mag = 0, min = 0;
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &wrap_s);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &wrap_t);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &mag);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &min);
  glBindTexture(GL_TEXTURE_2D, 0);
  EXPECT_EQ(wrap_s, cg::gltf_export::kWrap);
  EXPECT_EQ(wrap_t, cg::gltf_export::kWrap);
  EXPECT_EQ(mag, cg::gltf_export::kMagFilter);
  EXPECT_EQ(min, cg::gltf_export::kMinFilter);
}

}  // namespace
