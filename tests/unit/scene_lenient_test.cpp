// What the loader reads leniently, as course engines read it (docs/scene-format.md, "What is read
// leniently, and how"): each kind read by default with one warning naming file:line, what the
// text says and what was read, and refused under LoadOptions::strict with the message the loader
// gave before it read such files.
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "anim/evaluate.hpp"
#include "cg/error.hpp"
#include "cg/model_io.hpp"
#include "primitives/primitives.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"

namespace {

using ::testing::HasSubstr;
using namespace cg::scene;

template <typename T>
const T& op(const Group& g, std::size_t i) {
  const T* p = std::get_if<T>(&g.transforms.at(i).op);
  if (!p) throw std::runtime_error("transform " + std::to_string(i) + " has another type");
  return *p;
}

class SceneLenient : public ::testing::Test {
 public:
  void SetUp() override {
    dir_ = cg::test::scratch_dir("scene_lenient");
    cg::write_model_file(dir_ + "/m.3d", cg::primitives::box(1, 1), cg::ModelFormat::kTriangles);
    file_ = dir_ + "/scene.xml";
  }
  Scene lenient(const std::string& text) const { return parse_scene(text, file_); }
  // The message strict reading refuses `text` with; fails the test when it loads.
  std::string strict_error(const std::string& text) const {
    LoadOptions strict;
    strict.strict = true;
    try {
      parse_scene(text, file_, strict);
    } catch (const cg::UserError& e) {
      return e.what();
    }
    ADD_FAILURE() << "loaded strictly:\n" << text;
    return {};
  }
  // The default reading's single warning, checked to name `line` and to contain `reading`; and
  // the strict refusal, checked to name `line` and to contain `refusal`.
  Scene check_both_ways(const std::string& text, int line, const std::string& refusal,
                        const std::string& reading) const {
    const Scene s = lenient(text);
    const std::string place = file_ + ":" + std::to_string(line) + ": ";
    EXPECT_EQ(s.warnings.size(), 1u) << ::testing::PrintToString(s.warnings);
    if (!s.warnings.empty()) {
      EXPECT_THAT(s.warnings.front(), ::testing::StartsWith(place + "warning: "));
      EXPECT_THAT(s.warnings.front(), HasSubstr(refusal));
      EXPECT_THAT(s.warnings.front(), HasSubstr(reading));
    }
    const std::string error = strict_error(text);
    EXPECT_THAT(error, ::testing::StartsWith(place));
    EXPECT_THAT(error, HasSubstr(refusal));
    EXPECT_THAT(error, ::testing::Not(HasSubstr("read as")));
    return s;
  }

 protected:
  // A <world> with a camera and one group whose body is `body` (the group is on line 3, the body
  // starts on line 4).
  static std::string world(const std::string& body) {
    return "<world>\n<camera><position x=\"5\" y=\"5\" z=\"5\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/></camera>\n"
           "<group>\n" + body + "\n</group>\n</world>\n";
  }
  static std::string transform(const std::string& t) {
    return world("<transform>" + t + "</transform><models><model file=\"m.3d\"/></models>");
  }
  static std::string model(const std::string& attributes, const std::string& children = "") {
    return world("<models><model file=\"m.3d\" " + attributes + ">" + children + "</model></models>");
  }
  static std::string lights(const std::string& light) {
    return "<world>\n<camera><position x=\"5\" y=\"5\" z=\"5\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/></camera>\n"
           "<lights>" + light + "</lights>\n<group><models><model file=\"m.3d\"/></models></group>\n</world>\n";
  }
  std::string dir_, file_;
};

const char kSquare[] =
    "<point x=\"1\" y=\"0\" z=\"0\"/><point x=\"0\" y=\"0\" z=\"1\"/>"
    "<point x=\"-1\" y=\"0\" z=\"0\"/><point x=\"0\" y=\"0\" z=\"-1\"/>";

// --- numbers read as atof reads them ---

TEST_F(SceneLenient, number_with_trailing_text_reads_its_prefix) {
  for (const auto& [text, read] : std::vector<std::pair<std::string, float>>{
           {"150'", 150.0f}, {"-4245.82-", -4245.82f}, {"0.29\\", 0.29f}, {"1/1.39", 1.0f}, {"2.5e1x", 25.0f}}) {
    SCOPED_TRACE(text);
    const Scene s = check_both_ways(transform("<rotate angle=\"" + text + "\" x=\"0\" y=\"1\" z=\"0\"/>"), 4,
                                    "attribute angle of <rotate> is \"" + text + "\"", "the text after the number is ignored, as C's atof does");
    EXPECT_FLOAT_EQ(op<Rotate>(s.groups[0], 0).angle_degrees, read);
  }
}

TEST_F(SceneLenient, decimal_comma_reads_the_whole_part_and_says_so) {
  const Scene s = check_both_ways(transform("<translate x=\"0\" y=\"0\" z=\"-42,2\"/>"), 4,
                                  "attribute z of <translate> is \"-42,2\"", "read as -42: the text after the number is ignored");
  EXPECT_THAT(s.warnings.front(), HasSubstr("decimal comma"));
  EXPECT_FLOAT_EQ(op<Translate>(s.groups[0], 0).offset.z, -42.0f);
}

TEST_F(SceneLenient, placeholder_and_empty_values_read_as_zero) {
  Scene s = check_both_ways(transform("<translate x=\"#distance\" y=\"1\" z=\"1\"/>"), 4,
                            "attribute x of <translate> is \"#distance\"", "read as 0: it does not start with a number");
  EXPECT_EQ(op<Translate>(s.groups[0], 0).offset, glm::vec3(0, 1, 1));
  s = check_both_ways(transform("<translate x=\"1\" y=\"\" z=\"1\"/>"), 4, "attribute y of <translate> is \"\"",
                      "read as 0, as C's atof does");
  EXPECT_EQ(op<Translate>(s.groups[0], 0).offset, glm::vec3(1, 0, 1));
}

TEST_F(SceneLenient, values_with_no_finite_reading_stay_errors) {
  for (const std::string v : {"nan", "-inf", "1e39", "Infinity", "0x10"}) {
    SCOPED_TRACE(v);
    EXPECT_THROW(lenient(transform("<translate x=\"" + v + "\" y=\"0\" z=\"0\"/>")), cg::UserError);
  }
}

TEST_F(SceneLenient, one_warning_a_kind_with_the_count_of_the_rest) {
  const Scene s = lenient(world(
      "<transform><translate x=\"1'\" y=\"2'\" z=\"3'\"/><scale x=\"1,5\" y=\"1\" z=\"1\"/></transform>"
      "<models><model file=\"m.3d\"/></models>"));
  ASSERT_EQ(s.warnings.size(), 1u) << ::testing::PrintToString(s.warnings);
  EXPECT_THAT(s.warnings.front(), HasSubstr("attribute x of <translate> is \"1'\""));
  EXPECT_THAT(s.warnings.front(), HasSubstr("(and 3 more like it)"));
  EXPECT_EQ(op<Translate>(s.groups[0], 0).offset, glm::vec3(1, 2, 3));
}

TEST_F(SceneLenient, window_size_reads_as_atoi_does) {
  const std::string text = "<world>\n<window width=\"512px\" height=\"512.5\"/>\n"
                           "<group><models><model file=\"m.3d\"/></models></group>\n</world>\n";
  const Scene s = check_both_ways(text, 2, "attribute width of <window> is \"512px\"", "read as 512");
  EXPECT_EQ(s.window.width, 512);
  EXPECT_EQ(s.window.height, 512);
}

// --- what is missing ---

TEST_F(SceneLenient, coordinate_left_out_reads_as_its_default) {
  Scene s = check_both_ways(transform("<translate x=\"1\" z=\"2\"/>"), 4, "<translate> needs attribute y", "read as 0");
  EXPECT_EQ(op<Translate>(s.groups[0], 0).offset, glm::vec3(1, 0, 2));
  s = check_both_ways(transform("<scale x=\"2\" y=\"2\"/>"), 4, "<scale> needs attribute z", "read as 1");
  EXPECT_EQ(op<Scale>(s.groups[0], 0).factors, glm::vec3(2, 2, 1));
}

TEST_F(SceneLenient, rotate_without_angle_reads_as_no_turn) {
  const Scene s = check_both_ways(transform("<rotate x=\"0\" y=\"1\" z=\"0\"/>"), 4,
                                  "<rotate> needs attribute angle (or time)", "read as 0");
  EXPECT_FLOAT_EQ(op<Rotate>(s.groups[0], 0).angle_degrees, 0.0f);
}

TEST_F(SceneLenient, model_without_file_is_skipped) {
  const Scene s = check_both_ways(world("<models><model/><model file=\"m.3d\"/></models>"), 4,
                                  "<model> needs attribute file", "skipped");
  EXPECT_EQ(s.groups[0].models.size(), 1u);
}

TEST_F(SceneLenient, spot_without_cutoff_gets_opengls_default) {
  const Scene s = check_both_ways(lights("<light type=\"spot\" posX=\"0\" posY=\"2\" posZ=\"0\" dirX=\"0\" dirY=\"-1\" dirZ=\"0\"/>"),
                                  3, "<light> needs attribute cutoff", "180 degrees");
  EXPECT_FLOAT_EQ(s.lights.at(0).cutoff_degrees, 180.0f);
}

// --- time ---

TEST_F(SceneLenient, negative_time_on_a_rotate_turns_the_other_way) {
  const Scene s = check_both_ways(transform("<rotate time=\"-40\" x=\"0\" y=\"1\" z=\"0\"/>"), 4,
                                  "attribute time of <rotate> is \"-40\", but a time must be more than zero seconds",
                                  "read as 40 s with the motion run the other way");
  const Scene forward = lenient(transform("<rotate time=\"40\" x=\"0\" y=\"1\" z=\"0\"/>"));
  for (double t : {0.0, 3.0, 17.5}) {
    const glm::mat4 back = cg::anim::transform_matrix(s.groups[0].transforms[0], t);
    const glm::mat4 ahead = cg::anim::transform_matrix(forward.groups[0].transforms[0], -t);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(back[c][r], ahead[c][r], 1e-5) << "t " << t;
  }
}

TEST_F(SceneLenient, negative_time_on_a_path_runs_it_backwards) {
  const Scene s = check_both_ways(transform(std::string("<translate time=\"-8\">") + kSquare + "</translate>"), 4,
                                  "attribute time of <translate> is \"-8\"", "the motion run the other way");
  const Scene forward = lenient(transform(std::string("<translate time=\"8\">") + kSquare + "</translate>"));
  for (double t : {0.0, 1.0, 2.5, 6.9}) {
    const glm::vec4 back = cg::anim::transform_matrix(s.groups[0].transforms[0], t)[3];
    const glm::vec4 ahead = cg::anim::transform_matrix(forward.groups[0].transforms[0], 8.0 - t)[3];
    EXPECT_NEAR(glm::distance(back, ahead), 0.0f, 1e-5f) << "t " << t;
  }
}

TEST_F(SceneLenient, zero_time_has_no_reading) {
  EXPECT_THROW(lenient(transform("<rotate time=\"0\" x=\"0\" y=\"1\" z=\"0\"/>")), cg::UserError);
}

TEST_F(SceneLenient, path_of_fewer_than_four_points_is_no_motion) {
  for (const std::string& points : {std::string(), std::string("<point x=\"1\" y=\"0\" z=\"0\"/><point x=\"2\" y=\"0\" z=\"0\"/>")}) {
    const std::string text = transform("<translate time=\"5\">" + points + "</translate><scale x=\"2\" y=\"2\" z=\"2\"/>");
    const Scene s = check_both_ways(text, 4, "timed <translate> needs at least 4 <point>s", "read as no motion");
    ASSERT_EQ(s.groups[0].transforms.size(), 1u);
    EXPECT_NE(std::get_if<Scale>(&s.groups[0].transforms[0].op), nullptr);
  }
}

// --- degenerate directions ---

TEST_F(SceneLenient, zero_rotate_axis_is_no_rotation) {
  for (const std::string r : {"<rotate angle=\"30\" x=\"0\" y=\"0\" z=\"0\"/>", "<rotate time=\"4\" x=\"0\" y=\"0\" z=\"0\"/>"}) {
    const Scene s = check_both_ways(transform(r), 4, "<rotate> axis is the zero vector", "read as no rotation");
    EXPECT_EQ(cg::anim::transform_matrix(s.groups[0].transforms[0], 1.0), glm::mat4(1.0f));
  }
}

TEST_F(SceneLenient, zero_light_direction_gets_opengls_default) {
  Scene s = check_both_ways(lights("<light type=\"directional\" dirX=\"0\" dirY=\"0\" dirZ=\"0\"/>"), 3,
                            "light direction is the zero vector", "read as OpenGL's default, 0 0 1");
  EXPECT_EQ(s.lights.at(0).direction, glm::vec3(0, 0, 1));
  s = check_both_ways(
      lights("<light type=\"spot\" posX=\"0\" posY=\"0\" posZ=\"0\" dirX=\"0\" dirY=\"0\" dirZ=\"0\" cutoff=\"30\"/>"), 3,
      "light direction is the zero vector", "read as OpenGL's default, 0 0 -1");
  EXPECT_EQ(s.lights.at(0).direction, glm::vec3(0, 0, -1));
}

TEST_F(SceneLenient, camera_up_along_the_view_or_zero_gets_a_fallback) {
  const std::string top = "<world>\n<camera><position x=\"0\" y=\"10\" z=\"0\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/>\n"
                          "<up x=\"0\" y=\"1\" z=\"0\"/></camera>\n<group><models><model file=\"m.3d\"/></models></group>\n</world>\n";
  Scene s = check_both_ways(top, 3, "is parallel to the view direction", "read as 0 0 -1");
  EXPECT_EQ(s.camera.up, glm::vec3(0, 0, -1));
  const std::string zero = "<world>\n<camera><position x=\"5\" y=\"5\" z=\"5\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/>\n"
                           "<up x=\"0\" y=\"0\" z=\"0\"/></camera>\n<group><models><model file=\"m.3d\"/></models></group>\n</world>\n";
  s = check_both_ways(zero, 3, "camera up is the zero vector", "read as 0 1 0");
  EXPECT_EQ(s.camera.up, glm::vec3(0, 1, 0));
}

// --- colours and materials ---

TEST_F(SceneLenient, colour_past_255_is_clamped) {
  const Scene s = check_both_ways(model("", "<color><emissive R=\"762\" G=\"0\" B=\"10\"/></color>"), 4,
                                  "<emissive> R = 762 is outside 0..255", "read as 255, clamped to 0..255");
  EXPECT_EQ(s.groups[0].models.at(0).material.emissive, glm::vec3(1.0f, 0.0f, 10.0f / 255.0f));
}

TEST_F(SceneLenient, attribute_colour_on_the_255_scale_is_divided_by_255) {
  const Scene s = check_both_ways(model("emiR=\"255\" emiG=\"51\" emiB=\"0\""), 4, "material emiR = 255 is outside 0..1",
                                  "written on the 0..255 scale and is divided by 255");
  EXPECT_EQ(s.groups[0].models.at(0).material.emissive, glm::vec3(1.0f, 0.2f, 0.0f));
}

TEST_F(SceneLenient, attribute_colour_a_little_past_one_is_clamped) {
  const Scene s = check_both_ways(model("diffR=\"1.5\" diffG=\"0.5\" diffB=\"0\""), 4, "material diffR = 1.5 is outside 0..1",
                                  "clamped to 0..1");
  EXPECT_EQ(s.groups[0].models.at(0).material.diffuse, glm::vec3(1.0f, 0.5f, 0.0f));
}

TEST_F(SceneLenient, light_colour_on_the_255_scale_is_divided_by_255) {
  const Scene s = check_both_ways(lights("<light type=\"point\" posX=\"0\" posY=\"1\" posZ=\"0\" diffR=\"255\" diffG=\"255\" diffB=\"255\"/>"), 3,
                                  "light colour diff component 255 is outside 0..1", "divided by 255");
  EXPECT_EQ(s.lights.at(0).diffuse, glm::vec3(1.0f));
}

TEST_F(SceneLenient, shininess_past_128_is_clamped) {
  const Scene s = check_both_ways(model("", "<color><shininess value=\"255\"/></color>"), 4, "shininess 255 is outside 0..128",
                                  "read as 128");
  EXPECT_FLOAT_EQ(s.groups[0].models.at(0).material.shininess, 128.0f);
}

TEST_F(SceneLenient, rgb_on_color_itself_is_its_diffuse) {
  const Scene s = check_both_ways(model("", "<color R=\"255\" G=\"0\" B=\"0\"/>"), 4, "<color> has attributes R G B of its own",
                                  "read as its <diffuse>");
  EXPECT_EQ(s.groups[0].models.at(0).material.diffuse, glm::vec3(1, 0, 0));
}

TEST_F(SceneLenient, colour_spelt_colour_is_read_without_a_warning) {
  const Scene s = lenient(model("", "<colour><diffuse R=\"0\" G=\"255\" B=\"0\"/></colour>"));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  EXPECT_EQ(s.groups[0].models.at(0).material.diffuse, glm::vec3(0, 1, 0));
}

// --- light types ---

TEST_F(SceneLenient, light_types_in_other_spellings) {
  Scene s = check_both_ways(lights("<light type=\"DIR\" dirX=\"1\" dirY=\"1\" dirZ=\"0\"/>"), 3,
                            "light type \"DIR\" is not point, directional, spot or spotlight", "read as directional");
  EXPECT_EQ(s.lights.at(0).type, LightType::kDirectional);
  s = lenient(lights("<light type=\"POINT\" posX=\"0\" posY=\"1\" posZ=\"0\"/><light type=\"Spotlight\" posX=\"0\" posY=\"1\" "
                     "posZ=\"0\" dirX=\"0\" dirY=\"-1\" dirZ=\"0\" cutoff=\"40\"/>"));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  EXPECT_EQ(s.lights.at(0).type, LightType::kPoint);
  EXPECT_EQ(s.lights.at(1).type, LightType::kSpot);
  EXPECT_THROW(lenient(lights("<light type=\"laser\"/>")), cg::UserError);
}

// --- closing tags ---

// The one mend a file's tags admit: the default reading warns `mend` at `line` and loads the one
// model; strict reading refuses with tinyxml2's message, as before, at `strict_line`.
void expect_mended(const SceneLenient& t, const std::string& text, int line, const std::string& mend, int strict_line) {
  const Scene s = t.lenient(text);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_THAT(s.warnings.front(),
              HasSubstr(":" + std::to_string(line) + ": warning: closing tags that do not match; " + mend));
  EXPECT_EQ(s.groups.at(0).models.size(), 1u);
  EXPECT_THAT(t.strict_error(text),
              HasSubstr(":" + std::to_string(strict_line) + ": element closed by a tag that does not match it"));
}

TEST_F(SceneLenient, closing_tag_left_out_is_inserted) {
  expect_mended(*this, "<world>\n<group>\n<models>\n<model file=\"m.3d\"/>\n</group>\n</world>\n", 5,
                "closing tag </models> missing before </group>: inserted", 3);
}

TEST_F(SceneLenient, misspelt_closing_tag_is_read_as_the_open_one) {
  expect_mended(*this, "<world>\n<group>\n<models><model file=\"m.3d\"/></models>\n</grop>\n</world>\n", 4,
                "closing tag </grop> does not match its element; read as </group>", 2);
}

TEST_F(SceneLenient, closing_tag_that_closes_nothing_is_dropped) {
  expect_mended(*this, "<world>\n<group>\n<model file=\"m.3d\"/>\n</models>\n</group>\n</world>\n", 4,
                "closing tag </models> closes no open element; ignored", 2);
}

TEST_F(SceneLenient, closing_tags_no_single_mend_balances_stay_an_error) {
  // Two mistakes (</x> and </y> for the two </group>s): inserting, renaming or dropping at the
  // first leaves the second, so the reading is not certain and the file is refused.
  EXPECT_THROW(lenient("<world>\n<group>\n<group>\n</x>\n</y>\n</world>\n"), cg::UserError);
  // Elements left open at the end: where their closing tags belong is not known.
  EXPECT_THROW(lenient("<world>\n<group>\n<models>\n</world>\n"), cg::UserError);
}

// --- what already worked, kept ---

TEST_F(SceneLenient, several_top_level_groups_hang_from_one_root) {
  const Scene s = lenient("<world>\n<group><models><model file=\"m.3d\"/></models></group>\n"
                          "<group><models><model file=\"m.3d\"/></models></group>\n</world>\n");
  EXPECT_TRUE(s.warnings.empty());
  ASSERT_EQ(s.groups.size(), 3u);
  EXPECT_EQ(s.groups[1].parent, 0);
  EXPECT_EQ(s.groups[2].parent, 0);
}

TEST_F(SceneLenient, same_transform_twice_applies_both_in_order) {
  const Scene s = lenient(transform("<translate x=\"1\" y=\"0\" z=\"0\"/><rotate angle=\"90\" x=\"0\" y=\"0\" z=\"1\"/>"
                                    "<translate x=\"1\" y=\"0\" z=\"0\"/>"));
  EXPECT_TRUE(s.warnings.empty());
  const glm::vec4 at = cg::anim::evaluate(s, 0.0).items.at(0).world * glm::vec4(0, 0, 0, 1);
  EXPECT_NEAR(at.x, 1.0f, 1e-6f);  // translate 1, turn, then 1 along the turned x (= +y)
  EXPECT_NEAR(at.y, 1.0f, 1e-6f);
}

TEST_F(SceneLenient, time_wins_over_angle_on_one_rotate) {
  const Scene s = lenient(transform("<rotate angle=\"45\" time=\"10\" x=\"0\" y=\"1\" z=\"0\"/>"));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_THAT(s.warnings.front(), HasSubstr("both time and angle; angle ignored"));
  EXPECT_DOUBLE_EQ(op<TimedRotate>(s.groups[0], 0).period, 10.0);
}

TEST_F(SceneLenient, align_true_in_any_case_and_pos_spellings) {
  const Scene s = lenient(transform(std::string("<translate time=\"4\" align=\"True\">") + kSquare + "</translate>"));
  EXPECT_TRUE(op<TimedTranslate>(s.groups[0], 0).align);
  const Scene l = lenient(lights("<light type=\"point\" posx=\"1\" POSY=\"2\" posZ=\"3\"/>"));
  EXPECT_TRUE(l.warnings.empty());
  EXPECT_EQ(l.lights.at(0).position, glm::vec3(1, 2, 3));
}

}  // namespace
