// The layouts other groups' generators write: every one read back to the same triangles, told
// apart by the whole file's content, stated in one note; ambiguous and broken files refused with
// their line.
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "cg/error.hpp"
#include "cg/model_io.hpp"
#include "support/layout_writers.hpp"
#include "support/paths.hpp"

namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& text, const std::string& layout = {}) {
  try {
    cg::parse_model_as(text, "m.3d", layout);
  } catch (const cg::UserError& e) {
    return e.what();
  }
  return "(no error)";
}

// Corner by corner, the attributes `attributes` of both meshes are the same floats.
void expect_same_triangles(const cg::Mesh& expected, const cg::Mesh& got, unsigned attributes, const std::string& what) {
  ASSERT_EQ(got.triangle_count(), expected.triangle_count()) << what;
  for (std::size_t t = 0; t < expected.triangle_count(); ++t)
    for (int c = 0; c < 3; ++c) {
      const cg::Vertex &a = expected.corner(t, c), &b = got.corner(t, c);
      ASSERT_EQ(a.position, b.position) << what << ": triangle " << t << " corner " << c;
      if (attributes & cg::kNormal) {
        ASSERT_EQ(a.normal, b.normal) << what << ": triangle " << t;
      }
      if (attributes & cg::kTexCoord) {
        ASSERT_EQ(a.uv, b.uv) << what << ": triangle " << t;
      }
    }
  EXPECT_EQ(got.attributes, attributes) << what;
}

TEST(ModelLayouts, every_layout_reads_back_to_the_same_triangles_told_by_content) {
  for (const unsigned seed : {1u, 2u, 3u}) {
    // 40 vertices and 60 triangles: read as "nV nI" with a block of normals, the first 40 index
    // triples of an "nV nT" file would fit the counts too (3 x 20 = 60); only one reading may win.
    const cg::Mesh mesh = cg::test::random_indexed_mesh(seed, 40, 60);
    for (const cg::test::LayoutSample& s : cg::test::write_in_every_layout(mesh)) {
      const cg::ModelReading read = cg::parse_model_as(s.text, s.name + ".3d", {});
      expect_same_triangles(mesh, read.mesh, s.attributes, s.name);
      if (s.layout != "obj") {
        EXPECT_THAT(read.note, HasSubstr("read " + s.name + ".3d as \"")) << s.name;
      } else {
        EXPECT_EQ(read.note, "") << s.name;
      }
    }
  }
}

TEST(ModelLayouts, every_layout_reads_the_same_when_named_and_from_a_file_in_small_blocks) {
  const cg::Mesh mesh = cg::test::random_indexed_mesh(7, 12, 9);
  const std::string dir = cg::test::scratch_dir("model_layouts_named");
  for (const cg::test::LayoutSample& s : cg::test::write_in_every_layout(mesh)) {
    const std::string path = dir + "/" + s.name + ".3d";
    std::ofstream(path, std::ios::binary) << s.text;
    const cg::ModelReading named = cg::read_model_file_as(path, s.layout, 7);
    expect_same_triangles(mesh, named.mesh, s.attributes, s.name + " named " + s.layout);
    expect_same_triangles(mesh, cg::read_model_file(path, 5), s.attributes, s.name + " from the file");
  }
}

// fuzz_model_file: with blocks of 1 or 2 bytes the byte-order mark was not yet in the buffer when
// it was to be skipped, so the file read "\xEF\xBB\xBF" as its first line, while the same bytes
// in memory read as an empty count-lines model.
TEST(ModelLayouts, byte_order_mark_is_skipped_with_blocks_smaller_than_it_bug) {
  const std::string dir = cg::test::scratch_dir("model_layouts_bom");
  const std::string text = "\xEF\xBB\xBF\n3\r\r\r\n0 0 0\n1 0 0\n0 1 0\n";
  std::ofstream(dir + "/bom.3d", std::ios::binary) << text;
  for (const std::size_t block : {1u, 2u, 3u, 4u})
    EXPECT_EQ(cg::read_model_file(dir + "/bom.3d", block).vertices, cg::parse_model(text, "bom.3d").vertices) << block;
}

TEST(ModelLayouts, note_states_the_layout_the_counts_and_the_indices_base) {
  const std::string count_lines = "3\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(cg::parse_model_as(count_lines, "planet.3d", {}).note,
            "read planet.3d as \"count, then x y z lines\" (3 vertices)");
  const std::string one_based = "3 1\n0 0 0\n1 0 0\n0 1 0\n1 2 3\n";
  EXPECT_EQ(cg::parse_model_as(one_based, "i.3d", {}).note,
            "read i.3d as \"nV nT header, x y z lines, index triples\" (3 vertices, 1 triangle, indices counted from 1)");
  const cg::Mesh m = cg::parse_model_as(one_based, "i.3d", {}).mesh;
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_THAT(cg::parse_model_as("0;0;0\n1;0;0\n0;1;0\n", "s.3d", {}).note, HasSubstr("\"x;y;z lines\""));
}

TEST(ModelLayouts, ours_and_obj_are_read_as_before_without_a_note) {
  EXPECT_EQ(cg::parse_model_as("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "o.3d", {}).note, "");
  // A #cg3d header wins over a named layout.
  const std::string ours = "#cg3d version=1 layout=triangles vertices=3 triangles=1 attributes=position\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(cg::parse_model_as(ours, "m.3d", "nine").mesh.triangle_count(), 1u);
}

TEST(ModelLayouts, comments_on_top_of_numbers_are_another_layout_and_comments_above_obj_keywords_obj) {
  // Comment lines anywhere in another group's layout are skipped, in memory and in small blocks;
  // the lines keep their numbers for messages.
  const std::string commented = "# sphere 1 10 10\n# written by our generator\n3\n0 0 0\n# middle\n1 0 0\n0 1 0\n";
  const cg::ModelReading read = cg::parse_model_as(commented, "c.3d", {});
  EXPECT_EQ(read.note, "read c.3d as \"count, then x y z lines\" (3 vertices)");
  ASSERT_EQ(read.mesh.vertices.size(), 3u);
  EXPECT_EQ(read.mesh.vertices[1].position, glm::vec3(1, 0, 0));
  const std::string dir = cg::test::scratch_dir("model_layouts_comments");
  std::ofstream(dir + "/c.3d", std::ios::binary) << commented;
  for (const std::size_t block : {1u, 3u, 64u})
    EXPECT_EQ(cg::read_model_file(dir + "/c.3d", block).vertices.size(), 3u) << block;
  EXPECT_THAT(error_of("# top\n3\n0 0 0\n1 0 0\n0 1 x\n"), HasSubstr("m.3d:5: "));
  // Comments above OBJ statements, or with nothing after them, are OBJ as before.
  const std::string obj = "# made by blender\n\n# two\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  EXPECT_EQ(cg::parse_model_as(obj, "o.3d", {}).note, "");
  EXPECT_EQ(cg::parse_model_as(obj, "o.3d", {}).mesh.triangle_count(), 1u);
  std::ofstream(dir + "/o.3d", std::ios::binary) << obj;
  for (const std::size_t block : {1u, 5u, 64u})
    EXPECT_EQ(cg::read_model_file(dir + "/o.3d", block).triangle_count(), 1u) << block;
  EXPECT_EQ(error_of("# only a comment\n"), "m.3d:1: OBJ file has no faces");
}

TEST(ModelLayouts, indices_that_fit_both_bases_are_refused_naming_both_layouts) {
  // Four vertices, one triangle using vertices 1 2 3 of 0..3: 0-based (the last three) or
  // 1-based (the first three); the file does not say.
  const std::string text = "4 1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 2 3\n";
  const std::string e = error_of(text);
  EXPECT_THAT(e, HasSubstr("m.3d:6:"));
  EXPECT_THAT(e, HasSubstr("layout=\"nv-nt-0based\" or layout=\"nv-nt-1based\""));
  EXPECT_EQ(cg::parse_model_as(text, "m.3d", "nv-nt-1based").mesh.corner(0, 0).position, glm::vec3(0, 0, 0));
  EXPECT_EQ(cg::parse_model_as(text, "m.3d", "nv-nt-0based").mesh.corner(0, 0).position, glm::vec3(1, 0, 0));
}

TEST(ModelLayouts, indices_holding_both_zero_and_the_vertex_count_are_refused) {
  EXPECT_THAT(error_of("3 2\n0 0 0\n1 0 0\n0 1 0\n0 1 2\n1 2 3\n"), HasSubstr("neither from 0 nor from 1"));
}

TEST(ModelLayouts, two_readings_of_the_same_bytes_are_refused_listing_both) {
  // "2 3", two vertices, three lines of integers: three triangles ("nV nT"), or a block of two
  // unit normals and one triangle of three indices ("nV nI"). Both read; the file does not say.
  const std::string text = "2 3\n0.5 0 0\n1 0 0\n0 0 1\n1 0 0\n0 1 1\n";
  const std::string e = error_of(text);
  EXPECT_THAT(e, HasSubstr("reads as 2 layouts"));
  EXPECT_THAT(e, HasSubstr("layout=\"nv-nt-0based\""));
  EXPECT_THAT(e, HasSubstr("layout=\"nv-ni-0based\""));
  EXPECT_EQ(cg::parse_model_as(text, "m.3d", "nv-nt").mesh.triangle_count(), 3u);
  EXPECT_EQ(cg::parse_model_as(text, "m.3d", "nv-ni").mesh.triangle_count(), 1u);
  // Where the lines a normal block would take are not unit vectors, they are indices: one reading.
  const std::string indices = "2 3\n0.5 0 0\n1 0 0\n0 1 1\n1 1 0\n0 1 1\n";
  EXPECT_EQ(cg::parse_model_as(indices, "m.3d", {}).mesh.triangle_count(), 3u);
}

TEST(ModelLayouts, a_named_layout_skips_detection_and_says_why_a_file_is_not_in_it) {
  EXPECT_THAT(error_of("0 0 0\n1 0 0\n0 1 0\n", "count-lines"), HasSubstr("not in layout \"count-lines\""));
  EXPECT_THAT(error_of("0 0 0\n1 0 0\n0 1 0\n", "bogus"), HasSubstr("unknown model layout \"bogus\""));
  EXPECT_EQ(cg::model_layout_error("nv-ni-1based"), std::nullopt);
  EXPECT_NE(cg::model_layout_error("lines-1based"), std::nullopt);  // not indexed: no base
}

TEST(ModelLayouts, headerless_binary_is_refused_saying_why_it_cannot_be_told) {
  const std::string binary("\x00\x00\x80\x3f\x00\x00\x00\x00", 8);
  const std::string e = error_of(binary);
  EXPECT_THAT(e, HasSubstr("12-byte vertices"));
  EXPECT_THAT(e, HasSubstr("32-byte"));
  EXPECT_THAT(e, HasSubstr("layout=\"binary-xyz\""));
}

TEST(ModelLayouts, headerless_binary_reads_back_when_its_layout_is_named) {
  const cg::Mesh mesh = cg::test::random_indexed_mesh(5, 10, 8);
  const std::string dir = cg::test::scratch_dir("model_layouts_binary");
  for (const cg::test::LayoutSample& s : cg::test::write_in_binary_layouts(mesh)) {
    expect_same_triangles(mesh, cg::parse_model_as(s.text, "b.bin", s.layout).mesh, s.attributes, s.name);
    std::ofstream(dir + "/b.bin", std::ios::binary) << s.text;
    const cg::ModelReading read = cg::read_model_file_as(dir + "/b.bin", s.layout);
    expect_same_triangles(mesh, read.mesh, s.attributes, s.name + " from the file");
    EXPECT_THAT(read.note, HasSubstr("as \"" + s.layout + "\" (24 vertices)"));
    EXPECT_THAT(error_of(s.text), HasSubstr("layout=\"binary-xyz\" or layout=\"binary-xyz-normal-uv\""));
    EXPECT_THAT(error_of(s.text.substr(0, s.text.size() - 4), s.layout), HasSubstr("not a whole number of triangles"));
  }
  std::string nan_at_byte_4 = cg::test::write_in_binary_layouts(mesh).front().text;
  const unsigned char quiet_nan[4] = {0x00, 0x00, 0xc0, 0x7f};  // little-endian
  for (int b = 0; b < 4; ++b) nan_at_byte_4[static_cast<std::size_t>(4 + b)] = static_cast<char>(quiet_nan[b]);
  EXPECT_THAT(error_of(nan_at_byte_4, "binary-xyz"), HasSubstr("vertex 0 (byte 4) holds a number that is not finite"));
}

TEST(ModelLayouts, broken_files_are_refused_at_their_line) {
  // A count larger than the file: no allocation from it, the line where the file ran out.
  EXPECT_THAT(error_of("999999999999\n0 0 0\n1 0 0\n0 1 0\n"), HasSubstr("m.3d:4:"));
  EXPECT_THAT(error_of("999999999 999999999\n0 0 0\n1 0 0\n0 1 0\n0 1 2\n"), HasSubstr("m.3d:5:"));
  // Index out of range, negative, NaN, a stray word, a line of the wrong width.
  EXPECT_THAT(error_of("3 1\n0 0 0\n1 0 0\n0 1 0\n0 1 7\n"), HasSubstr("m.3d:5: vertex index 7 out of range"));
  EXPECT_THAT(error_of("0 0 0\n1 0 0\n0 1 0\ni0\ni1\ni-4\n"), HasSubstr("m.3d:6: vertex index -4 out of range"));
  EXPECT_THAT(error_of("3\n0 0 0\n1 nan 0\n0 1 0\n"), HasSubstr("m.3d:3: expected a finite number, got \"nan\""));
  EXPECT_THAT(error_of("3\n0 0 0\n1 1e39 0\n0 1 0\n"), HasSubstr("m.3d:3:"));
  EXPECT_THAT(error_of("0 0 0\n1 0 0 5\n0 1 0\n"), HasSubstr("m.3d:2:"));
  EXPECT_THAT(error_of("0 0 0 0 0 0 0 0 0\n1 0 0\n"), HasSubstr("m.3d:2:"));
  EXPECT_THAT(error_of("3 1\n0 0 0\n1 0 0\n0 1 0\n0 1.5 2\n"), HasSubstr("m.3d:5:"));
  // A line longer than any model line.
  EXPECT_THAT(error_of("3\n" + std::string(17 << 20, '1') + "\n"), HasSubstr("longer than"));
}

TEST(ModelLayouts, most_triangles_winding_against_the_files_normals_are_warned) {
  // One triangle, counter-clockwise seen from +Z, its normals pointing to -Z.
  const std::string against = "0 0 0 0 0 -1\n1 0 0 0 0 -1\n0 1 0 0 0 -1\n";
  EXPECT_THAT(cg::parse_model_as(against, "w.3d", {}).note, HasSubstr("1 of its 1 triangles wind clockwise"));
  const std::string along = "0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n";
  EXPECT_THAT(cg::parse_model_as(along, "w.3d", {}).note, ::testing::Not(HasSubstr("wind")));
}

}  // namespace
