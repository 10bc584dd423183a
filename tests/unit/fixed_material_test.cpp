// The fixed-function material has one definition: its defaults, the colour an unlit model is
// drawn in, and the web page's copy of the defaults (web/src/fixed_function.js) agree with it.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "cg/fixed_material.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"

namespace {

// The value of `export const NAME = A / B;` in the page's module, as A / B.
double web_constant(const std::string& text, const std::string& name) {
  std::smatch m;
  const std::regex line("export const " + name + R"( = (\d+) / (\d+);)");
  if (!std::regex_search(text, m, line)) return -1.0;
  return std::stod(m[1].str()) / std::stod(m[2].str());
}

}  // namespace

TEST(FixedMaterial, web_page_defaults_are_the_engines) {
  std::ifstream in(cg::test::source_dir() + "/web/src/fixed_function.js");
  ASSERT_TRUE(in) << "web/src/fixed_function.js";
  std::stringstream text;
  text << in.rdbuf();
  const cg::SurfaceMaterial engine;
  EXPECT_FLOAT_EQ(static_cast<float>(web_constant(text.str(), "kDefaultDiffuse")), engine.diffuse.r);
  EXPECT_FLOAT_EQ(static_cast<float>(web_constant(text.str(), "kDefaultAmbient")), engine.ambient.r);
  EXPECT_EQ(engine.diffuse, glm::vec3(engine.diffuse.r)) << "grey: the page keeps one number";
  EXPECT_EQ(engine.ambient, glm::vec3(engine.ambient.r));
}

TEST(FixedMaterial, scene_material_is_the_common_definition) {
  EXPECT_EQ(cg::scene::Material{}, cg::SurfaceMaterial{});
  const cg::FixedMaterial fixed{cg::scene::Material{}, false};
  EXPECT_EQ(static_cast<const cg::SurfaceMaterial&>(fixed), cg::SurfaceMaterial{});
  EXPECT_FALSE(fixed.colour_given);
}

TEST(FixedMaterial, unlit_models_are_white_unless_coloured_and_untextured) {
  cg::SurfaceMaterial red;
  red.diffuse = {1.0f, 0.0f, 0.0f};
  EXPECT_EQ(cg::unlit_colour(red, true, false), red.diffuse);
  EXPECT_EQ(cg::unlit_colour(red, false, false), glm::vec3(1.0f));
  EXPECT_EQ(cg::unlit_colour(red, true, true), glm::vec3(1.0f));
}
