// The pre-pass that mends the 2021/22 staff files before tinyxml2 reads them.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "scene/xml_repair.hpp"

namespace {

using cg::scene::repair_xml;

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

TEST(XmlRepair, well_formed_text_passes_through_unchanged) {
  const std::string text =
      "<?xml version=\"1.0\"?>\r\n<world a='1' b = \"x > y\">\r\n<!-- <> x=1 -->\r\n"
      "<![CDATA[ <> a=b ]]>\r\n<g x=\"1\"/>>\r\n</world>";
  const auto r = repair_xml(text);
  EXPECT_EQ(r.text, text);
  EXPECT_TRUE(r.repairs.empty());
}

TEST(XmlRepair, empty_tag_is_blanked) {
  const auto r = repair_xml("<world> <>\n<group/>\n</world>");
  EXPECT_EQ(r.text, "<world>   \n<group/>\n</world>");
  ASSERT_EQ(r.repairs.size(), 1u);
  EXPECT_EQ(r.repairs[0].line, 1);
  EXPECT_EQ(r.repairs[0].what, "empty tag <> ignored");
}

TEST(XmlRepair, unquoted_values_are_quoted_on_their_line) {
  const auto r = repair_xml("<world>\n\n<rotate angle=-90 x=\"1\" y=0 z=0/>\n</world>");
  EXPECT_EQ(r.text, "<world>\n\n<rotate angle=\"-90\" x=\"1\" y=\"0\" z=\"0\"/>\n</world>");
  ASSERT_EQ(r.repairs.size(), 1u);
  EXPECT_EQ(r.repairs[0].line, 3);
  EXPECT_EQ(r.repairs[0].what, "attribute values without quotes read as quoted: angle=-90 y=0 z=0");
}

TEST(XmlRepair, stray_comma_between_attributes_is_blanked) {
  const auto r = repair_xml("<up x=0 y=1, z=0 />");
  EXPECT_EQ(r.text, "<up x=\"0\" y=\"1\"  z=\"0\" />");
  ASSERT_EQ(r.repairs.size(), 2u);
  EXPECT_EQ(r.repairs[0].what, "attribute values without quotes read as quoted: x=0 y=1 z=0");
  EXPECT_EQ(r.repairs[1].what, "stray ',' between attributes ignored");
  const auto quoted = repair_xml("<up x=\"0\", y=\"1\" z=\"0\"/>");
  EXPECT_EQ(quoted.text, "<up x=\"0\"  y=\"1\" z=\"0\"/>");
  EXPECT_EQ(quoted.repairs.size(), 1u);
}

TEST(XmlRepair, spaces_around_equals_and_values_across_lines) {
  const auto r = repair_xml("<translate x =4\n  y= 0 z =\n0 />");
  EXPECT_EQ(r.text, "<translate x =\"4\"\n  y= \"0\" z =\n\"0\" />");
  ASSERT_EQ(r.repairs.size(), 1u);
  EXPECT_EQ(r.repairs[0].line, 1);
}

TEST(XmlRepair, comments_keep_their_unquoted_values) {
  const std::string text = "<t>\n<!--rotate angle=-90 x=\"1\" y=\"0\" z=\"0\" /-->\n</t>";
  EXPECT_EQ(repair_xml(text).text, text);
}

TEST(XmlRepair, value_with_a_double_quote_gets_single_quotes) {
  EXPECT_EQ(repair_xml("<m file=a\"b.3d/>").text, "<m file='a\"b.3d'/>");
}

TEST(XmlRepair, typographic_quotes_become_plain_quotes) {
  // The 2021/22 syntax sheet's spelling, closing quotes at both ends, and the other pairs.
  const auto r = repair_xml("<world>\n<model file=\u201Dsphere.3d\u201D/>\n"
                            "<model file=\u201Cbox.3d\u201D texture=\u2018my \"b\" box.jpg\u2019 a=\"1\"/>\n</world>");
  EXPECT_EQ(r.text, "<world>\n<model file=\"sphere.3d\"/>\n<model file=\"box.3d\" texture='my \"b\" box.jpg' a=\"1\"/>\n</world>");
  ASSERT_EQ(r.repairs.size(), 2u);
  EXPECT_EQ(r.repairs[0].line, 2);
  EXPECT_EQ(r.repairs[0].what, "typographic quotes around attribute values read as plain quotes: file=\u201Dsphere.3d\u201D");
  EXPECT_EQ(r.repairs[1].line, 3);
  EXPECT_EQ(r.repairs[1].what,
            "typographic quotes around attribute values read as plain quotes: file=\u201Cbox.3d\u201D "
            "texture=\u2018my \"b\" box.jpg\u2019");
}

TEST(XmlRepair, typographic_and_missing_quotes_in_one_tag_get_a_note_each_in_order) {
  const auto r = repair_xml("<a x=1 f=\u201Dn\u201D/>\n<b f=\u201Dn\u201D x=1/>");
  EXPECT_EQ(r.text, "<a x=\"1\" f=\"n\"/>\n<b f=\"n\" x=\"1\"/>");
  ASSERT_EQ(r.repairs.size(), 4u);
  EXPECT_EQ(r.repairs[0].what, "attribute values without quotes read as quoted: x=1");
  EXPECT_EQ(r.repairs[1].what, "typographic quotes around attribute values read as plain quotes: f=\u201Dn\u201D");
  EXPECT_EQ(r.repairs[2].what, "typographic quotes around attribute values read as plain quotes: f=\u201Dn\u201D");
  EXPECT_EQ(r.repairs[3].what, "attribute values without quotes read as quoted: x=1");
}

TEST(XmlRepair, a_typographic_quote_that_never_closes_is_read_as_an_unquoted_value) {
  const auto r = repair_xml("<model file=\u201Dsphere.3d/>\n");
  EXPECT_EQ(r.text, "<model file=\"\u201Dsphere.3d\"/>\n");
  ASSERT_EQ(r.repairs.size(), 1u);
  EXPECT_EQ(r.repairs[0].what, "attribute values without quotes read as quoted: file=\u201Dsphere.3d");
}

TEST(XmlRepair, newlines_are_never_added_or_removed) {
  const std::string text = "<world> <>\r\n<camera>\r\n<position x=10 y=10 z=10 />\r\n<up x=0 y=1, z=0 />\r\n"
                           "</camera>\r\n<a b=\r\n1 c\r\n=2>\r\n</a></world>";
  const auto r = repair_xml(text);
  EXPECT_EQ(lines(r.text), lines(text));
  EXPECT_EQ(r.repairs.size(), 5u);
}

TEST(XmlRepair, what_it_cannot_mend_is_left_for_the_parser) {
  for (const std::string text : {"<a b>", "<a b=>", "<a =\"1\">", "< a>", "<a b=\"1>", "<!-- open", "<a"}) {
    const auto r = repair_xml(text);
    EXPECT_EQ(r.text, text) << text;
  }
}

}  // namespace
