// The one number grammar (cg/text.hpp) and proof that every reader uses it: the same texts are
// numbers, or are not, in a .3d vertex, a legacy model, an OBJ vertex, a .patch control point, a
// scene attribute and an input script's `advance`.
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cg/error.hpp"
#include "cg/model_io.hpp"
#include "cg/patch.hpp"
#include "cg/text.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"
#include "view/input_script.hpp"

namespace {

using cg::NumberType;

const std::vector<std::string> kNumbers = {"0",    "-0",    "+1",     "1.",     ".5",        "-.5e-2", "1E3",
                                           "0012", "1.5e+3", "3.4e38", "-2.5e-3", "1e-40",    "7e0"};
const std::vector<std::string> kNotNumbers = {"+",   "-",   ".",   "e5",   "1e",   "1e+",  "+-1",  "-+1",  "--1",
                                              "++1", "1..2", "1.5.2", "0x10", "0x1p3", "inf", "-inf", "nan",
                                              "NaN", "infinity", "1e39", "-1e39", "1e999", "1_000", "½", "\xd9\xa1"};

TEST(NumberGrammar, numbers_read_as_from_chars_reads_them) {
  for (const std::string& s : kNumbers) {
    const auto v = cg::parse_float(s);
    ASSERT_TRUE(v) << s;
    EXPECT_EQ(*v, std::strtof(s.c_str(), nullptr)) << s;
    EXPECT_EQ(cg::why_not_number(s, NumberType::kFloat), "") << s;
  }
}

TEST(NumberGrammar, one_sign_at_most_and_nothing_but_decimals) {
  for (const std::string& s : kNotNumbers) {
    EXPECT_FALSE(cg::parse_float(s)) << s;
    EXPECT_FALSE(cg::parse_int(s)) << s;
  }
  for (const char* s : {"", " 1", "1 ", "1,5", "+-0", "-+0.5", "0x10"}) {
    EXPECT_FALSE(cg::parse_float(s)) << s;
    EXPECT_FALSE(cg::parse_double(s)) << s;
  }
}

TEST(NumberGrammar, too_small_rounds_to_a_zero_of_its_sign_too_large_is_refused) {
  EXPECT_EQ(*cg::parse_float("1e-50"), 0.0f);
  EXPECT_FALSE(std::signbit(*cg::parse_float("1e-50")));
  EXPECT_TRUE(std::signbit(*cg::parse_float("-1e-50")));
  EXPECT_EQ(*cg::parse_double("1e-400"), 0.0);
  EXPECT_EQ(*cg::parse_float("0.000000000000000000000000000000000000000000000000001"), 0.0f);
  EXPECT_GT(*cg::parse_float("1e-40"), 0.0f);  // a subnormal is kept
  EXPECT_FALSE(cg::parse_float("1e39"));
  EXPECT_TRUE(cg::parse_double("1e39"));
  EXPECT_FALSE(cg::parse_double("1e309"));
  EXPECT_FALSE(cg::parse_float("1e99999999999999999999"));
  EXPECT_EQ(*cg::parse_float("1e-99999999999999999999"), 0.0f);
}

TEST(NumberGrammar, reasons_are_words) {
  EXPECT_EQ(cg::why_not_number("abc", NumberType::kFloat), "not a number");
  EXPECT_EQ(cg::why_not_number("+-1", NumberType::kFloat), "not a number");
  EXPECT_EQ(cg::why_not_number("nan", NumberType::kFloat), "not a finite number");
  EXPECT_EQ(cg::why_not_number("-Infinity", NumberType::kDouble), "not a finite number");
  EXPECT_EQ(cg::why_not_number("1e39", NumberType::kFloat), "out of range (a float holds up to about 3.4e38)");
  EXPECT_EQ(cg::why_not_number("1e999", NumberType::kDouble), "out of range (a double holds up to about 1.8e308)");
  EXPECT_EQ(cg::why_not_number("1e-50", NumberType::kFloat), "") << "an underflow is a number: zero";
  EXPECT_EQ(cg::why_not_number("2.5", NumberType::kInteger), "not a whole number");
  EXPECT_EQ(cg::why_not_number("99999999999999999999", NumberType::kInteger),
            "out of range (a whole number here holds at most 19 digits)");
}

TEST(NumberGrammar, integers) {
  EXPECT_EQ(*cg::parse_int("+7"), 7);
  EXPECT_EQ(*cg::parse_int("-0"), 0);
  EXPECT_EQ(*cg::parse_int("007"), 7);
  EXPECT_EQ(*cg::parse_int("-9223372036854775808"), std::numeric_limits<long long>::min());
  for (const char* s : {"1.5", "1e3", "+-1", "--1", "0x10", "", "+", "9223372036854775808"}) EXPECT_FALSE(cg::parse_int(s)) << s;
}

// ---- every reader, one grammar ----------------------------------------------------------------

// Reads `number` as each reader does and returns its value, or nullopt where the reader refused.
struct Readers {
  static std::optional<float> cg3d(const std::string& number) {
    return read_mesh("#cg3d version=1 layout=triangles vertices=3 triangles=1\n" + number + " 0 0\n1 0 0\n0 1 0\n");
  }
  static std::optional<float> legacy(const std::string& number) { return read_mesh(number + " 0 0\n1 0 0\n0 1 0\n"); }
  static std::optional<float> obj(const std::string& number) {
    return read_mesh("v " + number + " 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  }
  static std::optional<float> patch(const std::string& number) {
    std::string text = "1\n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15\n16\n" + number + ", 0, 0\n";
    for (int k = 1; k < 16; ++k) text += std::to_string(k) + ", 0, 0\n";
    try {
      return cg::parse_patch(text, "p.patch").points[0].x;
    } catch (const cg::UserError&) {
      return std::nullopt;
    }
  }
  // The scene reader under --strict (by default it reads numbers as C's atof does, with a
  // warning: scene_lenient_test.cpp).
  static cg::scene::LoadOptions strict() {
    cg::scene::LoadOptions o;
    o.strict = true;
    return o;
  }
  static std::optional<float> scene(const std::string& number) {
    const std::string dir = cg::test::scratch_dir("number_grammar_scene");
    cg::write_model_file(dir + "/m.3d", cg::parse_model("0 0 0\n1 0 0\n0 1 0\n", "m"), cg::ModelFormat::kTriangles);
    try {
      const auto s = cg::scene::parse_scene("<world><group><transform><translate x=\"" + number +
                                                "\" y=\"0\" z=\"0\"/></transform><models><model file=\"m.3d\"/>"
                                                "</models></group></world>",
                                            dir + "/s.xml", strict());
      return std::get<cg::scene::Translate>(s.groups[0].transforms[0].op).offset.x;
    } catch (const cg::UserError&) {
      return std::nullopt;
    }
  }
  static std::optional<float> script(const std::string& number) {
    try {
      return static_cast<float>(cg::view::parse_input_script("advance " + number + "\n", "s.txt")[0].seconds);
    } catch (const cg::UserError&) {
      return std::nullopt;
    }
  }

 private:
  static std::optional<float> read_mesh(const std::string& text) {
    try {
      const cg::Mesh m = cg::parse_model(text, "m.3d");
      return m.corner(0, 0).position.x;
    } catch (const cg::UserError&) {
      return std::nullopt;
    }
  }
};

TEST(NumberGrammar, every_reader_takes_the_same_numbers_with_the_same_values) {
  using Reader = std::optional<float> (*)(const std::string&);
  const std::pair<const char*, Reader> readers[] = {{"cg3d", Readers::cg3d},   {"legacy", Readers::legacy},
                                                    {"obj", Readers::obj},     {"patch", Readers::patch},
                                                    {"scene", Readers::scene}, {"script", Readers::script}};
  for (const auto& [name, read] : readers) {
    for (const std::string& s : kNumbers) {
      // (A script's advance takes seconds in [0, 1e6]: only those numbers apply to it.)
      if (std::string(name) == "script" && !(*cg::parse_double(s) >= 0 && *cg::parse_double(s) <= 1e6)) continue;
      const auto v = read(s);
      ASSERT_TRUE(v) << name << " refused " << s;
      EXPECT_EQ(*v, *cg::parse_float(s)) << name << " " << s;
    }
    for (const std::string& s : kNotNumbers) EXPECT_FALSE(read(s)) << name << " took " << s;
  }
}

}  // namespace
