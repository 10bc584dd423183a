// cg::read_image: every format it reads decodes; a header claiming more pixels than the limits
// allow, or than the file's bytes can hold in that format, is refused before decoding; a file
// that is no image, or a variant stb_image cannot read, is named in words.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stb/stb_image_write.h>

#include "cg/error.hpp"
#include "cg/image.hpp"
#include "support/paths.hpp"

namespace {

using ::testing::HasSubstr;

std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}
std::string be16(std::uint32_t v) { return {static_cast<char>(v >> 8), static_cast<char>(v)}; }
std::string le16(std::uint32_t v) { return {static_cast<char>(v), static_cast<char>(v >> 8)}; }
std::string le32(std::uint32_t v) { return le16(v) + le16(v >> 16); }

class ImageRead : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = cg::test::scratch_dir("image_read-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    for (int i = 0; i < 8 * 6 * 3; ++i) rgb_.push_back(static_cast<unsigned char>(i * 5));
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary) << bytes;
    return path(name);
  }
  std::string error_of(const std::string& file) const {
    try {
      cg::read_image(file);
    } catch (const cg::UserError& e) {
      return e.what();
    }
    return "";
  }
  std::string dir_;
  std::vector<unsigned char> rgb_;  // 8 x 6 RGB
};

TEST_F(ImageRead, every_supported_format_decodes_to_its_size) {
  ASSERT_TRUE(stbi_write_png(path("a.png").c_str(), 8, 6, 3, rgb_.data(), 8 * 3));
  ASSERT_TRUE(stbi_write_bmp(path("a.bmp").c_str(), 8, 6, 3, rgb_.data()));
  ASSERT_TRUE(stbi_write_tga(path("a.tga").c_str(), 8, 6, 3, rgb_.data()));
  ASSERT_TRUE(stbi_write_jpg(path("a.jpg").c_str(), 8, 6, 3, rgb_.data(), 90));
  write("a.ppm", "P6\n# a comment\n8 6\n255\n" + std::string(rgb_.begin(), rgb_.end()));
  write("a.pgm", "P5 8 6 255\n" + std::string(8 * 6, '\x40'));
  // A 1 x 1 GIF and a 2 x 2 raw RGB PSD, written out by hand.
  write("a.gif", std::string("GIF89a\x01\x00\x01\x00\x80\x00\x00\xff\x00\x00\x00\x00\x00,\x00\x00\x00\x00\x01\x00\x01\x00"
                             "\x00\x02\x02\x44\x01\x00;", 35));
  write("a.psd", "8BPS" + be16(1) + std::string(6, '\0') + be16(3) + be32(2) + be32(2) + be16(8) + be16(3) + be32(0) +
                     be32(0) + be32(0) + be16(0) + std::string(12, '\x7f'));
  const std::pair<const char*, std::pair<int, int>> files[] = {
      {"a.png", {8, 6}}, {"a.bmp", {8, 6}}, {"a.tga", {8, 6}}, {"a.jpg", {8, 6}},
      {"a.ppm", {8, 6}}, {"a.pgm", {8, 6}}, {"a.gif", {1, 1}}, {"a.psd", {2, 2}}};
  for (const auto& [name, size] : files) {
    cg::Image image;
    ASSERT_NO_THROW(image = cg::read_image(path(name))) << name << ": " << error_of(path(name));
    EXPECT_EQ(image.width, size.first) << name;
    EXPECT_EQ(image.height, size.second) << name;
    EXPECT_EQ(image.pixels.size(), static_cast<std::size_t>(size.first * size.second * 4)) << name;
  }
  const cg::Image png = cg::read_image(path("a.png"));
  EXPECT_EQ(png.at(1, 0)[0], rgb_[3]);
  EXPECT_EQ(png.at(1, 0)[3], 255);
}

TEST_F(ImageRead, headers_claiming_more_than_the_file_holds_are_refused_before_decoding) {
  const std::string bmp = "BM" + le32(154) + le32(0) + le32(54) + le32(40) + le32(8000) + le32(8000) + le16(1) + le16(24) +
                          le32(0) + std::string(20, '\0');
  EXPECT_THAT(error_of(write("b.bmp", bmp + std::string(154 - bmp.size(), '\0'))),
              HasSubstr("BMP header says 8000x8000 pixels, which takes at least 183.1 MiB; the file has 154 bytes"));
  EXPECT_THAT(error_of(write("b.ppm", "P6 8000 8000 255\n" + std::string(1000, 'x'))), HasSubstr("PNM header says 8000x8000"));
  const std::string tga = std::string("\0\0\x0a", 3) + std::string(9, '\0') + le16(8000) + le16(8000) + "\x18" + '\0';
  EXPECT_THAT(error_of(write("b.tga", tga + std::string(100, '\0'))), HasSubstr("TGA header says 8000x8000"));
  EXPECT_THAT(error_of(write("b.jpg", std::string("\xff\xd8\xff\xc0\x00\x0b\x08", 7) + be16(8000) + be16(8000) +
                                          std::string("\x01\x01\x11\x00\xff\xd9", 6))),
              HasSubstr("JPEG header says 8000x8000"));
  // A real PNG cut inside its image data passes the header check but not the decoder.
  std::vector<unsigned char> big(512 * 512 * 3);
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<unsigned char>((i * 7919) >> 3);
  ASSERT_TRUE(stbi_write_png(path("full.png").c_str(), 512, 512, 3, big.data(), 512 * 3));
  std::ifstream in(path("full.png"), std::ios::binary);
  const std::string whole((std::istreambuf_iterator<char>(in)), {});
  EXPECT_THAT(error_of(write("cut.png", whole.substr(0, whole.size() / 2))), HasSubstr("cut.png: the file ends inside the image data (truncated)"));
}

TEST_F(ImageRead, a_jpeg_of_a_thousand_scans_is_refused_before_decoding) {
  // Each scan costs a pass over every block, and a few bytes make one.
  ASSERT_TRUE(stbi_write_jpg(path("one.jpg").c_str(), 8, 6, 3, rgb_.data(), 90));
  std::ifstream in(path("one.jpg"), std::ios::binary);
  const std::string jpg((std::istreambuf_iterator<char>(in)), {});
  const std::size_t sos = jpg.find("\xff\xda"), eoi = jpg.rfind("\xff\xd9");
  ASSERT_NE(sos, std::string::npos);
  std::string many = jpg.substr(0, sos);
  for (int i = 0; i < 1000; ++i) many += jpg.substr(sos, eoi - sos);
  many += "\xff\xd9";
  EXPECT_THAT(error_of(write("many.jpg", many)), HasSubstr("JPEG: it has more than 100 scans"));
  std::string hundred = jpg.substr(0, sos);
  for (int i = 0; i < 100; ++i) hundred += jpg.substr(sos, eoi - sos);
  hundred += "\xff\xd9";
  EXPECT_THAT(error_of(write("hundred.jpg", hundred)), ::testing::Not(HasSubstr("scans")));
}

TEST_F(ImageRead, sides_and_pixel_counts_past_the_limits_are_refused) {
  const std::string ihdr_16384 = "\x89PNG\r\n\x1a\n" + be32(13) + "IHDR" + be32(16384) + be32(16384) + "\x08\x06" +
                                 std::string(3, '\0') + be32(0);
  EXPECT_THAT(error_of(write("p.png", ihdr_16384 + std::string(100, '\0'))),
              HasSubstr("image is 16384x16384 (268 million pixels); the limit is 67 million (8192x8192)"));
  const std::string ihdr_wide = "\x89PNG\r\n\x1a\n" + be32(13) + "IHDR" + be32(20000) + be32(10) + "\x08\x06" +
                                std::string(3, '\0') + be32(0);
  EXPECT_THAT(error_of(write("w.png", ihdr_wide + std::string(100, '\0'))),
              HasSubstr("image is 20000x10; the limit is 16384 pixels a side"));
}

TEST_F(ImageRead, what_is_no_image_or_an_unsupported_variant_says_so) {
  EXPECT_THAT(error_of(write("empty.png", "")), HasSubstr("the image file is empty"));
  EXPECT_THAT(error_of(write("text.png", "hello, not an image\n")),
              HasSubstr("not an image this engine reads (it reads PNG, JPEG, BMP, TGA, GIF, PSD and binary PPM/PGM)"));
  EXPECT_THAT(error_of(write("short.png", "\x89PNG\r\n\x1a\n")), HasSubstr("PNG: the file ends inside its header"));
  EXPECT_THAT(error_of(write("h.hdr", "#?RADIANCE\n")), HasSubstr("HDR images are not supported as textures"));
  EXPECT_THAT(error_of(write("t.ppm", "P3 1 1 255\n0 0 0\n")), HasSubstr("text (P1-P3) and bitmap (P4) PNM"));
  EXPECT_THAT(error_of(write("j.jpg", "\xff\xd8\xff\xe0\x00\x10JFIF")), HasSubstr("JPEG: the file ends before its frame header"));
  EXPECT_THAT(error_of(write("n.ppm", "P6 99999999999 1 255\n")), HasSubstr("more than 10 digits"));
}

// Inputs that break Debian's stb_image 2.27 (heap overflows fixed upstream in 2.28) are refused
// before it sees them.
TEST_F(ImageRead, inputs_known_to_break_the_decoder_are_refused_first) {
  EXPECT_THAT(error_of(write("w.pgm", "P5 8 6 65535\n" + std::string(8 * 6 * 2, '\x40'))),
              HasSubstr("16-bit PGM/PPM is not supported"));
  ASSERT_TRUE(stbi_write_jpg(path("ok.jpg").c_str(), 8, 6, 3, rgb_.data(), 90));
  std::ifstream in(path("ok.jpg"), std::ios::binary);
  std::string jpg((std::istreambuf_iterator<char>(in)), {});
  const std::size_t dht = jpg.find("\xff\xc4");
  ASSERT_NE(dht, std::string::npos);
  // The first table's 16 counts (after the segment length and the class/id byte) made to add up
  // to 16 x 255 codes.
  for (int i = 0; i < 16; ++i) jpg[dht + 5 + static_cast<std::size_t>(i)] = '\xff';
  EXPECT_THAT(error_of(write("dht.jpg", jpg)), HasSubstr("JPEG: a Huffman table claims 4080 codes, more than 256"));
}

// A baseline scan decodes every component with its DC and its AC table, whatever its spectral
// range claims: one naming an AC table the file never defined, behind a range of 0 to 0 (what a
// progressive DC scan has), made stb_image read a table of uninitialised memory (found three times
// by fuzz_image_file, as reads outside three of its tables).
TEST_F(ImageRead, a_baseline_scan_naming_an_undefined_table_is_refused_whatever_its_range) {
  ASSERT_TRUE(stbi_write_jpg(path("ok.jpg").c_str(), 8, 6, 3, rgb_.data(), 90));
  std::ifstream in(path("ok.jpg"), std::ios::binary);
  const std::string jpg((std::istreambuf_iterator<char>(in)), {});
  const std::size_t sos = jpg.find("\xff\xda");
  ASSERT_NE(sos, std::string::npos);
  ASSERT_EQ(jpg[sos + 4], '\x03') << "three components";
  std::string bad = jpg;
  bad[sos + 10] = '\x12';  // the third component: DC table 1, AC table 2 (never defined)
  EXPECT_THAT(error_of(write("ac.jpg", bad)), HasSubstr("JPEG: a scan uses AC Huffman table 2, which the file never defined"));
  bad[sos + 12] = '\x00';  // spectral range 0 to 0
  EXPECT_THAT(error_of(write("dc_range.jpg", bad)), HasSubstr("a scan uses AC Huffman table 2, which the file never defined"));
  bad[sos + 10] = '\x21';  // DC table 2 (never defined), AC table 1
  EXPECT_THAT(error_of(write("dc.jpg", bad)), HasSubstr("a scan uses DC Huffman table 2, which the file never defined"));
}

}  // namespace
