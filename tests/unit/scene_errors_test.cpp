// Every error the loader reports (one line, `file:line: what`) and every warning it gives while
// loading the rest, with message text and line number, read with --strict.
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cg/error.hpp"
#include "cg/model_io.hpp"
#include "primitives/primitives.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"

namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using namespace cg::scene;

class SceneErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cg::test::scratch_dir("scene_errors");
    cg::write_model_file(dir_ + "/m.3d", cg::primitives::box(1, 1), cg::ModelFormat::kTriangles);
    file_ = dir_ + "/scene.xml";
  }
  void write(const std::string& name, const std::string& content) const {
    std::ofstream(dir_ + "/" + name, std::ios::binary) << content;
  }
  // Strict: these are the refusals that --strict keeps (scene_lenient_test.cpp reads the same
  // files by default).
  Scene parse(const std::string& text) const {
    LoadOptions strict;
    strict.strict = true;
    return parse_scene(text, file_, strict);
  }
  // The UserError `text` raises; fails the test when it loads.
  cg::UserError error(const std::string& text) const {
    try {
      parse(text);
    } catch (const cg::UserError& e) {
      return e;
    }
    ADD_FAILURE() << "loaded without error:\n" << text;
    return cg::UserError("none");
  }
  // A <world> with a camera and one group whose body is `body` (the group is on line 3).
  static std::string world(const std::string& body) {
    return "<world>\n<camera><position x=\"5\" y=\"5\" z=\"5\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/></camera>\n"
           "<group>\n" + body + "\n</group>\n</world>\n";
  }
  // A <world> whose camera is `camera` (on line 2) and a one-model group.
  static std::string with_camera(const std::string& camera) {
    return "<world>\n" + camera + "\n<group><models><model file=\"m.3d\"/></models></group>\n</world>\n";
  }
  std::string dir_, file_;
};

// --- malformed XML, wrong root ---

TEST_F(SceneErrors, malformed_xml_names_tinyxml2s_line) {
  const auto e = error("<world>\n<group>\n<models>\n</group>\n</world>\n");
  EXPECT_EQ(e.where().file, file_);
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.bare(), "element closed by a tag that does not match it: <models>");
  EXPECT_EQ(std::string(e.what()), file_ + ":3: " + e.bare());
}

TEST_F(SceneErrors, unterminated_comment_and_bad_attribute_syntax) {
  EXPECT_EQ(error("<world>\n\n<!-- never closed\n</world>").where().line, 3);
  const auto e = error("<world>\n<group>\n<transform><translate x=\"1\" y=\"2\"\n</transform></group></world>");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_THAT(e.bare(), StartsWith("malformed XML"));
}

TEST_F(SceneErrors, empty_file_is_an_error_not_an_empty_scene) {
  const auto e = error("  \r\n");
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.bare(), "no XML element in the file (expected <world> or <scene>)");
}

TEST_F(SceneErrors, wrong_root) {
  const auto e = error("<!-- a comment -->\n<universe>\n</universe>\n");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.bare(), "root element is <universe>; a scene file's root is <world> or <scene>");
}

TEST_F(SceneErrors, root_names_match_without_case) {
  EXPECT_EQ(parse("<WORLD><Group><Models><MODEL FILE=\"m.3d\"/></Models></Group></WORLD>").groups[0].models.size(), 1u);
  EXPECT_EQ(parse("<Scene><model file=\"m.3d\"/></Scene>").dialect, Dialect::kOldScene);
}

// --- attributes ---

TEST_F(SceneErrors, missing_attribute_in_the_world_dialect) {
  const auto e = error(world("<transform>\n<translate x=\"1\" z=\"2\"/>\n</transform>"));
  EXPECT_EQ(e.where().line, 5);
  EXPECT_EQ(e.bare(), "<translate> needs attribute y");
}

TEST_F(SceneErrors, missing_model_file_attribute) {
  const auto e = error(world("<models>\n<model fiel=\"m.3d\"/>\n</models>"));
  EXPECT_EQ(e.where().line, 5);
  EXPECT_EQ(e.bare(), "<model> needs attribute file");
}

TEST_F(SceneErrors, non_numeric_attribute_is_quoted) {
  const auto e = error(world("<transform>\n<rotate angle=\"ninety\" x=\"1\" y=\"0\" z=\"0\"/>\n</transform>"));
  EXPECT_EQ(e.where().line, 5);
  EXPECT_EQ(e.bare(), "attribute angle of <rotate> is \"ninety\", not a number");
}

TEST_F(SceneErrors, nan_and_infinite_numbers) {
  for (const char* v : {"nan", "NaN", "inf", "-Infinity", "+inf", "nan(0x7)"}) {
    const auto e = error(world(std::string("<transform>\n<scale x=\"1\" y=\"") + v + "\" z=\"1\"/>\n</transform>"));
    EXPECT_EQ(e.where().line, 5) << v;
    EXPECT_EQ(e.bare(), std::string("attribute y of <scale> is \"") + v + "\", not a finite number");
  }
  // Past the range of a float (and of a double) is out of range, not "not finite".
  for (const char* v : {"1e39", "1e999", "-3.5e38"}) {
    const auto e = error(world(std::string("<transform>\n<scale x=\"1\" y=\"") + v + "\" z=\"1\"/>\n</transform>"));
    EXPECT_EQ(e.bare(), std::string("attribute y of <scale> is \"") + v + "\", out of range (a float holds up to about 3.4e38)");
  }
}

TEST_F(SceneErrors, bad_flag_value) {
  const auto e = error(world("<transform>\n<translate time=\"2\" align=\"yes\"><point x=\"0\" y=\"0\" z=\"0\"/>"
                             "<point x=\"1\" y=\"0\" z=\"0\"/><point x=\"1\" y=\"1\" z=\"0\"/><point x=\"0\" y=\"1\" z=\"0\"/>"
                             "</translate>\n</transform>"));
  EXPECT_EQ(e.where().line, 5);
  EXPECT_EQ(e.bare(), "attribute align of <translate> is \"yes\", not true or false");
}

TEST_F(SceneErrors, align_true_True_1_all_mean_aligned) {
  for (const char* v : {"true", "True", "TRUE", "1"}) {
    const Scene s = parse(world(std::string("<transform><translate time=\"2\" align=\"") + v +
                                "\"><point x=\"0\" y=\"0\" z=\"0\"/><point x=\"1\" y=\"0\" z=\"0\"/>"
                                "<point x=\"1\" y=\"1\" z=\"0\"/><point x=\"0\" y=\"1\" z=\"0\"/></translate></transform>"));
    EXPECT_TRUE(std::get<TimedTranslate>(s.groups[0].transforms[0].op).align) << v;
  }
}

// --- timed transforms ---

TEST_F(SceneErrors, timed_translate_with_fewer_than_four_points) {
  const auto e = error(world("<transform>\n<translate time=\"5\">\n<point x=\"0\" y=\"0\" z=\"0\"/>\n"
                             "<point x=\"1\" y=\"0\" z=\"0\"/>\n<point x=\"0\" y=\"1\" z=\"0\"/>\n</translate>\n</transform>"));
  EXPECT_EQ(e.where().line, 5);
  EXPECT_EQ(e.bare(), "timed <translate> needs at least 4 <point>s, has 3");
}

TEST_F(SceneErrors, time_zero_or_negative) {
  const auto zero = error(world("<transform>\n<rotate time=\"0\" x=\"0\" y=\"1\" z=\"0\"/>\n</transform>"));
  EXPECT_EQ(zero.where().line, 5);
  EXPECT_EQ(zero.bare(), "attribute time of <rotate> is \"0\", but a time must be more than zero seconds");
  const auto negative = error(world("<transform>\n\n<translate time=\"-3\"/>\n</transform>"));
  EXPECT_EQ(negative.where().line, 6);
  EXPECT_EQ(negative.bare(), "attribute time of <translate> is \"-3\", but a time must be more than zero seconds");
}

TEST_F(SceneErrors, rotate_without_angle_or_time_and_zero_axis) {
  EXPECT_EQ(error(world("<transform>\n<rotate x=\"0\" y=\"1\" z=\"0\"/>\n</transform>")).bare(),
            "<rotate> needs attribute angle (or time)");
  const auto e = error(world("<transform>\n<rotate angle=\"30\" x=\"0\" y=\"0\" z=\"0\"/>\n</transform>"));
  EXPECT_EQ(e.where().line, 5);
  EXPECT_EQ(e.bare(), "<rotate> axis is the zero vector");
}

// --- camera ---

TEST_F(SceneErrors, camera_eye_equal_to_look_at) {
  const auto e = error(with_camera("<camera><position x=\"1\" y=\"2\" z=\"3\"/>\n<lookAt x=\"1\" y=\"2\" z=\"3\"/></camera>"));
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.bare(), "camera lookAt equals its position (1 2 3): no view direction");
}

TEST_F(SceneErrors, camera_fov_outside_0_180) {
  for (const char* fov : {"0", "180", "-10", "200"}) {
    const auto e = error(with_camera(std::string("<camera><position x=\"5\" y=\"5\" z=\"5\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/>\n"
                                                 "<projection fov=\"") + fov + "\" near=\"1\" far=\"100\"/></camera>"));
    EXPECT_EQ(e.where().line, 3) << fov;
    EXPECT_EQ(e.bare(), std::string("projection fov ") + fov + " is outside (0, 180) degrees");
  }
}

TEST_F(SceneErrors, camera_near_and_far) {
  const std::string eye = "<camera><position x=\"5\" y=\"5\" z=\"5\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/>\n";
  EXPECT_EQ(error(with_camera(eye + "<projection fov=\"60\" near=\"0\" far=\"100\"/></camera>")).bare(),
            "projection near 0 must be more than 0");
  const auto e = error(with_camera(eye + "<projection fov=\"60\" near=\"10\" far=\"10\"/></camera>"));
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.bare(), "projection far 10 must be more than near 10");
}

TEST_F(SceneErrors, camera_up_along_the_view) {
  const auto e = error(with_camera("<camera><position x=\"0\" y=\"10\" z=\"0\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/>\n"
                                   "<up x=\"0\" y=\"1\" z=\"0\"/></camera>"));
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.bare(), "camera up (0 1 0) is parallel to the view direction (0 -10 0); give an <up> across it");
}

TEST_F(SceneErrors, camera_without_position) {
  const auto e = error(with_camera("<camera><lookAt x=\"0\" y=\"0\" z=\"0\"/></camera>"));
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.bare(), "<camera> needs a <position>");
}

TEST_F(SceneErrors, projection_attributes_default_one_by_one) {
  const Scene s = parse(with_camera("<camera><position x=\"5\" y=\"5\" z=\"5\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/>"
                                    "<projection fov=\"30\"/></camera>"));
  EXPECT_FLOAT_EQ(s.camera.fov_degrees, 30.0f);
  EXPECT_FLOAT_EQ(s.camera.near_plane, 1.0f);
  EXPECT_FLOAT_EQ(s.camera.far_plane, 1000.0f);
}

// --- window and lights ---

TEST_F(SceneErrors, window_size_must_be_a_positive_whole_number) {
  const auto e = error("<world>\n<window width=\"512.5\" height=\"512\"/>\n<group/></world>");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.bare(), "attribute width of <window> is \"512.5\", not a whole number");
  EXPECT_EQ(error("<world>\n<window width=\"0\" height=\"512\"/>\n<group/></world>").bare(),
            "attribute width of <window> is \"0\", outside 1..16384");
}

TEST_F(SceneErrors, light_type_unknown_or_missing_attributes) {
  const auto e = error("<world>\n<lights>\n<light type=\"laser\" posx=\"0\" posy=\"0\" posz=\"0\"/>\n</lights>\n<group/></world>");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.bare(), "light type \"laser\" is not point, directional, spot or spotlight");
  EXPECT_EQ(error("<world><lights>\n<light type=\"spot\" posx=\"0\" posy=\"0\" posz=\"0\" dirx=\"0\" diry=\"-1\" dirz=\"0\"/>"
                  "</lights><group/></world>").bare(),
            "<light> needs attribute cutoff");
  EXPECT_EQ(error("<world><lights>\n<light type=\"directional\" dirx=\"0\" diry=\"0\" dirz=\"0\"/></lights><group/></world>").bare(),
            "light direction is the zero vector");
}

TEST_F(SceneErrors, light_types_and_attribute_names_in_any_case) {
  const Scene s = parse("<world><lights><light type=\"POINT\" PosX=\"1\" POSY=\"2\" posz=\"3\"/>"
                        "<light type=\"SpotLight\" posX=\"0\" posY=\"1\" posZ=\"0\" dirX=\"0\" dirY=\"-1\" dirZ=\"0\" CutOff=\"30\"/>"
                        "</lights><group/></world>");
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].position, glm::vec3(1, 2, 3));
  EXPECT_EQ(s.lights[1].type, LightType::kSpot);
  EXPECT_TRUE(s.warnings.empty());
}

// --- colours ---

TEST_F(SceneErrors, colour_outside_0_255) {
  const auto e = error(world("<models><model file=\"m.3d\"><color>\n<diffuse R=\"300\" G=\"0\" B=\"0\"/>\n</color></model></models>"));
  EXPECT_EQ(e.where().line, 5);
  EXPECT_EQ(e.bare(), "<diffuse> R = 300 is outside 0..255");
}

// --- model and texture files ---

TEST_F(SceneErrors, model_file_not_found_lists_where_it_looked) {
  const auto e = error(world("<models>\n<model file=\"nowhere.3d\"/>\n</models>"));
  EXPECT_EQ(e.where().line, 5);
  EXPECT_THAT(e.bare(), StartsWith("model file \"nowhere.3d\" not found; looked for " + dir_ + "/nowhere.3d, " +
                                   dir_ + "/nowhere.3d.indexed, "));
  EXPECT_THAT(e.bare(), HasSubstr(std::filesystem::current_path().string() + "/nowhere.3d.indexed"));
}

TEST_F(SceneErrors, texture_file_not_found) {
  const auto e = error(world("<models><model file=\"m.3d\">\n<texture file=\"grass.jpg\"/>\n</model></models>"));
  EXPECT_EQ(e.where().line, 5);
  EXPECT_THAT(e.bare(), StartsWith("texture file \"grass.jpg\" not found; looked for " + dir_ + "/grass.jpg"));
  EXPECT_THAT(e.bare(), Not(HasSubstr("grass.jpg.indexed")));
}

TEST_F(SceneErrors, truncated_model_file_prefixed_with_the_scene_line) {
  write("short.3d", "#cg3d version=1 layout=triangles vertices=3 triangles=1 attributes=position\n0 0 0\n1 0 0\n");
  const auto e = error(world("<models>\n\n<model file=\"short.3d\"/>\n</models>"));
  EXPECT_EQ(e.where().line, 6);
  EXPECT_THAT(e.bare(), StartsWith("model \"short.3d\": " + dir_ + "/short.3d:"));
  EXPECT_EQ(std::string(e.what()).rfind(file_ + ":6: model \"short.3d\": ", 0), 0u);
}

TEST_F(SceneErrors, malformed_model_file) {
  write("junk.3d", "this is not a model\n");
  const auto e = error(world("<models>\n<model file=\"junk.3d\"/>\n</models>"));
  EXPECT_EQ(e.where().line, 5);
  EXPECT_THAT(e.bare(), StartsWith("model \"junk.3d\": " + dir_ + "/junk.3d:1: "));
}

TEST_F(SceneErrors, model_index_out_of_range) {
  write("bad.3d.indexed",
        "#cg3d version=1 layout=indexed vertices=3 triangles=1 attributes=position\n0 0 0\n1 0 0\n0 1 0\n0 1 7\n");
  const auto e = error(world("<models>\n<model file=\"bad.3d\"/>\n</models>"));
  EXPECT_EQ(e.where().line, 5);
  EXPECT_THAT(e.bare(), StartsWith("model \"bad.3d\": " + dir_ + "/bad.3d.indexed:5: "));
}

TEST_F(SceneErrors, unreadable_texture_image) {
  write("broken.png", "not an image");
  const auto e = error(world("<models><model file=\"m.3d\"\ntexture=\"broken.png\"/></models>"));
  EXPECT_EQ(e.where().line, 4);  // the <model> line
  EXPECT_THAT(e.bare(), StartsWith("texture \"broken.png\": "));
}

TEST_F(SceneErrors, without_reading_assets_files_must_still_exist) {
  write("junk.3d", "not a model");
  const Scene s = parse_scene(world("<models><model file=\"junk.3d\"/></models>"), file_, {.read_assets = false});
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].mesh.triangle_count(), 0u);
  EXPECT_THROW(parse_scene(world("<models><model file=\"gone.3d\"/></models>"), file_, {.read_assets = false}),
               cg::UserError);
}

// --- nesting ---

TEST_F(SceneErrors, hundred_thousand_nested_groups_fail_clearly_without_overflowing) {
  std::string text = "<world>\n";
  constexpr int kDepth = 100000;
  text.reserve(kDepth * 17 + 32);
  for (int i = 0; i < kDepth; ++i) text += "<group>\n";
  for (int i = 0; i < kDepth; ++i) text += "</group>\n";
  text += "</world>\n";
  const auto e = error(text);
  EXPECT_GT(e.where().line, 90);
  EXPECT_LT(e.where().line, 101);
  EXPECT_THAT(e.bare(), HasSubstr("nested deeper than the XML parser allows"));
  EXPECT_THAT(e.bare(), HasSubstr("TINYXML2_MAX_ELEMENT_DEPTH, 100 levels"));
}

TEST_F(SceneErrors, ninety_nested_groups_load) {
  std::string text = "<world>";
  for (int i = 0; i < 90; ++i) text += "<group><transform><translate x=\"1\" y=\"0\" z=\"0\"/></transform>";
  for (int i = 0; i < 90; ++i) text += "</group>";
  text += "</world>";
  const Scene s = parse(text);
  ASSERT_EQ(s.groups.size(), 90u);
  EXPECT_EQ(s.groups[89].parent, 88);
}

// --- warnings ---

TEST_F(SceneErrors, unknown_element_warns_and_the_rest_loads) {
  const Scene s = parse(world("<models>\n<model file=\"m.3d\"/>\n</models>\n<sparkles amount=\"3\"/>"));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0], file_ + ":7: warning: unknown element <sparkles> ignored");
  EXPECT_EQ(s.groups[0].models.size(), 1u);
}

TEST_F(SceneErrors, unknown_attribute_warns_and_the_rest_loads) {
  const Scene s = parse(world("<transform>\n<translate x=\"1\" y=\"2\" z=\"3\" w=\"4\"/>\n</transform>"));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0], file_ + ":5: warning: unknown attribute w on <translate> ignored");
  EXPECT_EQ(std::get<Translate>(s.groups[0].transforms[0].op).offset, glm::vec3(1, 2, 3));
}

TEST_F(SceneErrors, same_attribute_twice_in_different_case_warns) {
  const Scene s = parse(world("<transform>\n<translate x=\"1\" X=\"9\" y=\"2\" z=\"3\"/>\n</transform>"));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0], file_ + ":5: warning: attribute X on <translate> repeats x; the first is used");
  EXPECT_EQ(std::get<Translate>(s.groups[0].transforms[0].op).offset, glm::vec3(1, 2, 3));
}

TEST_F(SceneErrors, empty_tag_and_unquoted_values_warn_with_their_lines) {
  const Scene s = parse("<world> <>\n<camera>\n<position x=3 y=\"2\" z=1/>\n<lookAt x=\"0\" y=\"0\" z=\"0\"/>\n"
                        "<up x=0 y=1, z=0 />\n</camera>\n<group><transform>\n<rotate angle=-90 x=\"1\" y=\"0\" z=\"0\"/>"
                        "\n</transform></group></world>");
  ASSERT_EQ(s.warnings.size(), 5u) << ::testing::PrintToString(s.warnings);
  EXPECT_EQ(s.warnings[0], file_ + ":1: warning: empty tag <> ignored");
  EXPECT_EQ(s.warnings[1], file_ + ":3: warning: attribute values without quotes read as quoted: x=3 z=1");
  EXPECT_EQ(s.warnings[2], file_ + ":5: warning: attribute values without quotes read as quoted: x=0 y=1 z=0");
  EXPECT_EQ(s.warnings[3], file_ + ":5: warning: stray ',' between attributes ignored");
  EXPECT_EQ(s.warnings[4], file_ + ":8: warning: attribute values without quotes read as quoted: angle=-90");
  EXPECT_EQ(s.camera.position, glm::vec3(3, 2, 1));
  EXPECT_FLOAT_EQ(std::get<Rotate>(s.groups[0].transforms[0].op).angle_degrees, -90.0f);
  EXPECT_EQ(s.groups[0].transforms[0].where.line, 8);
}

TEST_F(SceneErrors, stray_text_and_comments_are_silent) {
  const Scene s = parse(world("<transform> <!-- c -->\n<scale x=\"0.1\" y=\"0.3\" z=\"0.1\" />>\n"
                              "<!--rotate angle=-90 x=\"1\" y=\"0\" z=\"0\" /-->\nsome words\n</transform>"));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  EXPECT_EQ(s.groups[0].transforms.size(), 1u);
}

TEST_F(SceneErrors, point_in_a_static_translate_warns) {
  const Scene s = parse(world("<transform><translate x=\"1\" y=\"0\" z=\"0\">\n<point x=\"0\" y=\"0\" z=\"0\"/>\n"
                              "</translate></transform>"));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0], file_ + ":5: warning: <point> ignored: its <translate> has no time");
}

TEST_F(SceneErrors, more_than_eight_lights_warns) {
  std::string lights;
  for (int i = 0; i < 9; ++i) lights += "<light type=\"point\" posx=\"0\" posy=\"1\" posz=\"0\"/>\n";
  const Scene s = parse("<world>\n<lights>\n" + lights + "</lights><group/></world>");
  EXPECT_EQ(s.lights.size(), 9u);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0], file_ + ":11: warning: more than 8 lights; OpenGL's fixed pipeline may show only the first 8");
}

}  // namespace
