// What input can put into a message: quoted values, names and paths are escaped (control bytes
// and bytes that are not UTF-8 as \xNN) and cut, so every message stays one short line.
#include <string>

#include <gtest/gtest.h>

#include "cg/error.hpp"
#include "cg/text.hpp"

namespace {

TEST(MessageText, quoted_values_escape_control_bytes_and_bad_utf8_and_keep_good_utf8) {
  EXPECT_EQ(cg::quoted("abc"), "\"abc\"");
  EXPECT_EQ(cg::quoted("a\nb\x1b[31m"), "\"a\\x0ab\\x1b[31m\"");
  EXPECT_EQ(cg::quoted("\xff\xfe"), "\"\\xff\\xfe\"");
  EXPECT_EQ(cg::quoted("maçã"), "\"maçã\"");
  EXPECT_EQ(cg::quoted("\xc3"), "\"\\xc3\"") << "a cut UTF-8 sequence";
  EXPECT_EQ(cg::quoted("\xed\xa0\x80"), "\"\\xed\\xa0\\x80\"") << "a surrogate is not UTF-8";
  EXPECT_EQ(cg::quoted("\xe0\x80\xaf"), "\"\\xe0\\x80\\xaf\"") << "an overlong form is not UTF-8";
  EXPECT_EQ(cg::quoted(std::string(100, 'x')), "\"" + std::string(40, 'x') + "...\"");
}

TEST(MessageText, long_paths_keep_their_start_and_their_file_name) {
  const std::string path = "/home/student/" + std::string(500, 'd') + "/planet.3d";
  const std::string shown = cg::shown_path(path);
  EXPECT_LE(shown.size(), 163u);
  EXPECT_EQ(shown.rfind("/home/student/", 0), 0u) << shown;
  EXPECT_TRUE(shown.ends_with("ddd/planet.3d")) << shown;
  EXPECT_NE(shown.find("..."), std::string::npos);
  EXPECT_EQ(cg::shown_path("scenes/solar.xml"), "scenes/solar.xml");
  // The cut never splits a UTF-8 sequence or an escape.
  std::string odd;
  for (int i = 0; i < 200; ++i) odd += i % 2 ? "ç" : "\x1b";
  const std::string s = cg::shown_path(odd);
  EXPECT_LE(s.size(), 163u);
  EXPECT_EQ(cg::message_line(s), s) << "already clean";
}

TEST(MessageText, a_fifty_megabyte_value_makes_a_short_message) {
  const std::string huge(50u << 20, 'a');
  EXPECT_LT(cg::quoted(huge).size(), 50u);
  EXPECT_LT(cg::shown_path(huge).size(), 170u);
  EXPECT_LE(cg::message_line(huge).size(), cg::kMaxMessageBytes + 3);
  EXPECT_LT((cg::SourcePos{huge, 3}.str().size()), 175u);
}

TEST(MessageText, places_are_shown_escaped) {
  const cg::UserError e(cg::SourcePos{"a\nb.xml", 4}, "bad");
  EXPECT_STREQ(e.what(), "a\\x0ab.xml:4: bad");
  EXPECT_EQ(e.where().file, "a\nb.xml") << "the place itself keeps the real name";
}

TEST(MessageText, message_line_leaves_clean_text_alone) {
  EXPECT_EQ(cg::message_line("scene.xml:4: model \"x\" not found"), "scene.xml:4: model \"x\" not found");
  EXPECT_EQ(cg::message_line("two\nlines\tand a tab"), "two\\x0alines\\x09and a tab");
  EXPECT_EQ(cg::message_line("… and 99 990 more"), "… and 99 990 more");
}

TEST(MessageText, grouped_counts) {
  EXPECT_EQ(cg::grouped(0), "0");
  EXPECT_EQ(cg::grouped(999), "999");
  EXPECT_EQ(cg::grouped(99990), "99 990");
  EXPECT_EQ(cg::grouped(52428800), "52 428 800");
}

}  // namespace
