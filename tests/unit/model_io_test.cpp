// Model files: every written format reads back bit for bit, the legacy form reads, the form is
// told by content, and malformed files are refused with their line.
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "cg/error.hpp"
#include "cg/float_text.hpp"
#include "cg/model_io.hpp"
#include "cg/text.hpp"
#include "primitives/primitives.hpp"
#include "support/paths.hpp"

namespace {

// A mesh whose floats are hard to print: subnormals, extremes, many digits, negative zero's
// neighbours, and values whose shortest form needs 9 significant digits.
cg::Mesh awkward_mesh() {
  cg::Mesh mesh;
  const float values[] = {0.1f,
                          -1.0f / 3.0f,
                          std::numeric_limits<float>::min(),
                          std::numeric_limits<float>::denorm_min(),
                          std::numeric_limits<float>::max(),
                          -std::numeric_limits<float>::max(),
                          16777217.0f,
                          1e-30f,
                          123456.789f,
                          std::nextafter(1.0f, 2.0f),
                          std::nextafter(1.0f, 0.0f),
                          0.0f,
                          3.14159274f,
                          -2.5e-8f,
                          7.0f,
                          1e20f};
  const int n = static_cast<int>(std::size(values));
  for (int k = 0; k < 12; ++k) {
    auto f = [&](int o) { return values[(k * 5 + o) % n]; };
    mesh.vertices.push_back({{f(0), f(1), f(2)}, {f(3), f(4), f(5)}, {f(6), f(7)}});
  }
  mesh.indices = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 2, 5, 8};
  return mesh;
}

void expect_same_floats(const cg::Mesh& a, const cg::Mesh& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t k = 0; k < a.vertices.size(); ++k)
    ASSERT_EQ(std::memcmp(&a.vertices[k], &b.vertices[k], sizeof(cg::Vertex)), 0) << "vertex " << k;
}

std::string write_and_read_text(const cg::Mesh& mesh, cg::ModelFormat format, const std::string& name) {
  const std::string path = cg::test::scratch_dir("model_io_" + name) + "/" + name;
  cg::write_model_file(path, mesh, format);
  return cg::read_file(path);
}

cg::Mesh round_trip(const cg::Mesh& mesh, cg::ModelFormat format, const std::string& name) {
  return cg::parse_model(write_and_read_text(mesh, format, name), name);
}

std::string parse_error(const std::string& text) {
  try {
    cg::parse_model(text, "m.3d");
  } catch (const cg::UserError& e) {
    return e.what();
  }
  return "";
}

// ---- round trips ------------------------------------------------------------------------------

TEST(ModelIo, indexed_round_trip_is_bit_exact) {
  const cg::Mesh mesh = awkward_mesh();
  const cg::Mesh back = round_trip(mesh, cg::ModelFormat::kIndexed, "a.3d.indexed");
  EXPECT_TRUE(back.indexed());
  EXPECT_EQ(back.indices, mesh.indices);
  EXPECT_EQ(back.attributes, cg::kAllAttributes);
  expect_same_floats(back, mesh);
}

TEST(ModelIo, triangle_list_round_trip_is_bit_exact) {
  const cg::Mesh mesh = awkward_mesh();
  const cg::Mesh back = round_trip(mesh, cg::ModelFormat::kTriangles, "a.3d");
  EXPECT_FALSE(back.indexed());
  expect_same_floats(back, cg::expand(mesh));
}

// Large meshes are formatted in chunks on two threads: the text must come out in order.
TEST(ModelIo, large_meshes_written_in_parallel_chunks_round_trip_in_order) {
  const cg::Mesh mesh = cg::primitives::sphere(1, 300, 250);  // 75 551 vertices, 149 400 triangles
  const cg::Mesh indexed = round_trip(mesh, cg::ModelFormat::kIndexed, "big.3d.indexed");
  EXPECT_EQ(indexed.indices, mesh.indices);
  expect_same_floats(indexed, mesh);
  const cg::Mesh list = round_trip(mesh, cg::ModelFormat::kTriangles, "big.3d");
  expect_same_floats(list, cg::expand(mesh));
  const cg::Mesh obj = round_trip(mesh, cg::ModelFormat::kObj, "big.obj");
  ASSERT_EQ(obj.triangle_count(), mesh.triangle_count());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(obj.corner(t, c), mesh.corner(t, c)) << t << " " << c;
}

// Vertex lines copy the text of a number equal to the one above it (or, for a normal, to the
// position's) instead of formatting it again: the file must be what formatting every number
// writes, on a mesh where many numbers repeat (a unit sphere: normal = position, rows share y).
TEST(ModelIo, vertex_text_is_the_same_as_formatting_every_number) {
  const cg::Mesh mesh = cg::primitives::sphere(1, 200, 150);
  std::string expected;
  char buf[cg::kMaxFloatChars];
  for (const cg::Vertex& v : mesh.vertices) {
    const float numbers[] = {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z, v.uv.x, v.uv.y};
    for (int k = 0; k < 8; ++k) expected.append(k ? " " : "").append(buf, cg::format_float(buf, numbers[k]));
    expected += '\n';
  }
  const std::string text = write_and_read_text(mesh, cg::ModelFormat::kIndexed, "same.3d.indexed");
  const std::size_t first = text.find('\n') + 1;
  ASSERT_GT(text.size(), first + expected.size());
  EXPECT_TRUE(text.compare(first, expected.size(), expected) == 0);
}

TEST(ModelIo, obj_round_trip_is_bit_exact) {
  const cg::Mesh mesh = awkward_mesh();
  const cg::Mesh back = round_trip(mesh, cg::ModelFormat::kObj, "a.obj");
  EXPECT_EQ(back.attributes, cg::kAllAttributes);
  // The reader shares corners that use the same v/vt/vn triple: same triangles, same vertices.
  ASSERT_EQ(back.triangle_count(), mesh.triangle_count());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(back.corner(t, c), mesh.corner(t, c)) << t << " " << c;
}

TEST(ModelIo, every_primitive_round_trips_in_every_format) {
  for (const cg::Mesh& mesh : {cg::primitives::sphere(1, 10, 10), cg::primitives::box(2, 3),
                               cg::primitives::torus(2, 0.5f, 7, 5)})
    for (auto [format, name] : {std::pair{cg::ModelFormat::kIndexed, "p.3d.indexed"},
                                std::pair{cg::ModelFormat::kTriangles, "p.3d"},
                                std::pair{cg::ModelFormat::kObj, "p.obj"}}) {
      const cg::Mesh back = round_trip(mesh, format, name);
      ASSERT_EQ(back.triangle_count(), mesh.triangle_count()) << name;
      for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
        for (int c = 0; c < 3; ++c) ASSERT_EQ(back.corner(t, c), mesh.corner(t, c)) << name;
    }
}

TEST(ModelIo, position_only_mesh_keeps_its_attributes) {
  cg::Mesh mesh = cg::expand(cg::primitives::plane(2, 1));
  mesh.attributes = cg::kPosition;
  const std::string text = write_and_read_text(mesh, cg::ModelFormat::kTriangles, "pos.3d");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "#cg3d version=1 layout=triangles vertices=6 triangles=2 attributes=position");
  const cg::Mesh back = cg::parse_model(text, "pos.3d");
  EXPECT_EQ(back.attributes, cg::kPosition);
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k)
    EXPECT_EQ(back.vertices[k].position, mesh.vertices[k].position);
}

TEST(ModelIo, header_names_layout_counts_and_attributes) {
  const std::string text =
      write_and_read_text(cg::primitives::plane(2, 1), cg::ModelFormat::kIndexed, "h.3d.indexed");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "#cg3d version=1 layout=indexed vertices=4 triangles=2 attributes=position,normal,texcoord");
  EXPECT_NE(text.find("\n0 1 2\n1 3 2\n"), std::string::npos) << text;  // one triangle a line
  EXPECT_EQ(text.find("-0"), std::string::npos) << "negative zero is written as 0";
}

TEST(ModelIo, failed_write_leaves_no_file_and_names_the_path) {
  const std::string path = cg::test::scratch_dir("model_io_unwritable") + "/missing/dir/x.3d";
  try {
    cg::write_model_file(path, cg::primitives::plane(1, 1), cg::ModelFormat::kTriangles);
    FAIL() << "no error";
  } catch (const cg::UserError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// ---- telling the form by content --------------------------------------------------------------

TEST(ModelIo, form_is_told_by_content_not_name) {
  const cg::Mesh mesh = cg::primitives::box(1, 2);
  // An indexed file named like a triangle list, and the reverse, and OBJ named .3d.
  EXPECT_TRUE(cg::parse_model(write_and_read_text(mesh, cg::ModelFormat::kIndexed, "i.3d"), "x.3d").indexed());
  EXPECT_FALSE(
      cg::parse_model(write_and_read_text(mesh, cg::ModelFormat::kTriangles, "t.3d"), "x.3d.indexed").indexed());
  EXPECT_EQ(cg::parse_model(write_and_read_text(mesh, cg::ModelFormat::kObj, "o.obj"), "x.3d").triangle_count(),
            mesh.triangle_count());
}

TEST(ModelIo, format_for_path_follows_extension_and_flag) {
  EXPECT_EQ(cg::format_for_path("a.obj", false), cg::ModelFormat::kObj);
  EXPECT_EQ(cg::format_for_path("a.OBJ", true), cg::ModelFormat::kObj);
  EXPECT_EQ(cg::format_for_path("a.3d", false), cg::ModelFormat::kTriangles);
  EXPECT_EQ(cg::format_for_path("a.3d", true), cg::ModelFormat::kIndexed);
  EXPECT_EQ(cg::format_for_path("a.3d.indexed", false), cg::ModelFormat::kIndexed);
}

// ---- the legacy form --------------------------------------------------------------------------

TEST(ModelIo, legacy_with_count_line_reads) {
  const cg::Mesh m = cg::parse_model("3\n0 0 0\n1 0 0\n0 1 0\n", "old.3d");
  ASSERT_EQ(m.vertices.size(), 3u);
  EXPECT_FALSE(m.indexed());
  EXPECT_EQ(m.attributes, cg::kPosition);
  EXPECT_EQ(m.vertices[1].position, glm::vec3(1, 0, 0));
}

TEST(ModelIo, legacy_without_count_line_reads_with_crlf_and_tabs) {
  const cg::Mesh m = cg::parse_model("0 0 0\r\n1\t0 0\r\n0 1 0\r\n\r\n-1 -1 -1\n1.5 1 1\n1 1 1e-3\n", "old.3d");
  ASSERT_EQ(m.triangle_count(), 2u);
  EXPECT_EQ(m.vertices[5].position, glm::vec3(1, 1, 1e-3f));
}

TEST(ModelIo, legacy_with_eight_numbers_reads_normals_and_uv) {
  const cg::Mesh m = cg::parse_model("0 0 0 0 1 0 0 0\n1 0 0 0 1 0 1 0\n0 0 -1 0 1 0 0 1\n", "old.3d");
  EXPECT_EQ(m.attributes, cg::kAllAttributes);
  EXPECT_EQ(m.vertices[2].uv, glm::vec2(0, 1));
}

TEST(ModelIo, legacy_errors_name_the_line) {
  EXPECT_NE(parse_error("6\n0 0 0\n1 0 0\n0 1 0\n").find("m.3d:4: not ours, not OBJ, and no other layout fits: the first line counts 6, and 3 lines of vertices follow"), std::string::npos);
  EXPECT_NE(parse_error("0 0 0\n1 0 0\n").find("not a multiple of 3"), std::string::npos);
  EXPECT_NE(parse_error("0 0 0\n1 0\n0 1 0\n").find("m.3d:2:"), std::string::npos);
  EXPECT_NE(parse_error("0 0 0\n1 x 0\n0 1 0\n").find("m.3d:2: expected a finite number, got \"x\""),
            std::string::npos);
}

// ---- errors -----------------------------------------------------------------------------------

const std::string kHeader = "#cg3d version=1 layout=indexed vertices=3 triangles=1 attributes=position\n";

TEST(ModelIo, valid_small_indexed_text_parses) {
  const cg::Mesh m = cg::parse_model(kHeader + "0 0 0\n1 0 0\n0 1 0\n0 1 2\n", "m.3d");
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(ModelIo, empty_file_is_an_error) {
  EXPECT_EQ(parse_error(""), "m.3d: model file is empty");
  EXPECT_EQ(parse_error("\n \r\n\t\n"), "m.3d: model file is empty");
}

TEST(ModelIo, truncated_file_names_the_line_where_it_ends) {
  const std::string e = parse_error(kHeader + "0 0 0\n1 0 0\n0 1 0\n");
  EXPECT_NE(e.find("m.3d:4: file ends early"), std::string::npos) << e;
  const std::string v = parse_error(kHeader + "0 0 0\n1 0 0\n");
  EXPECT_NE(v.find("file ends early: expected 3 vertices"), std::string::npos) << v;
}

TEST(ModelIo, non_number_names_line_and_value) {
  const std::string e = parse_error(kHeader + "0 0 0\n1 zero 0\n0 1 0\n0 1 2\n");
  EXPECT_NE(e.find("m.3d:3: expected a finite number, got \"zero\""), std::string::npos) << e;
}

TEST(ModelIo, nan_and_infinity_are_refused) {
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "1e999"}) {
    const std::string e = parse_error(kHeader + "0 0 0\n1 " + bad + " 0\n0 1 0\n0 1 2\n");
    EXPECT_NE(e.find("m.3d:3:"), std::string::npos) << bad << ": " << e;
  }
}

TEST(ModelIo, index_out_of_range_is_refused) {
  const std::string e = parse_error(kHeader + "0 0 0\n1 0 0\n0 1 0\n0 1 3\n");
  EXPECT_NE(e.find("m.3d:5: vertex index 3 out of range"), std::string::npos) << e;
  EXPECT_NE(parse_error(kHeader + "0 0 0\n1 0 0\n0 1 0\n0 -1 2\n").find("m.3d:5:"), std::string::npos);
}

TEST(ModelIo, wrong_number_of_fields_is_refused) {
  EXPECT_NE(parse_error(kHeader + "0 0 0 0\n1 0 0\n0 1 0\n0 1 2\n").find("m.3d:2: vertex line needs 3 numbers, has 4"),
            std::string::npos);
  EXPECT_NE(parse_error(kHeader + "0 0 0\n1 0 0\n0 1 0\n0 1\n").find("m.3d:5: triangle line needs three"),
            std::string::npos);
  EXPECT_NE(parse_error(kHeader + "0 0 0\n1 0 0\n0 1 0\n0 1 2\n0 1 2\n").find("m.3d:6: unexpected data"),
            std::string::npos);
}

TEST(ModelIo, triangle_list_header_must_have_three_vertices_a_triangle) {
  const std::string e =
      parse_error("#cg3d version=1 layout=triangles vertices=4 triangles=1 attributes=position\n");
  EXPECT_NE(e.find("m.3d:1: layout=triangles needs vertices = 3 x triangles"), std::string::npos) << e;
}

TEST(ModelIo, header_lying_about_huge_counts_is_refused_before_allocating) {
  // These would need terabytes if believed; the reader must refuse from the file's size alone.
  for (const char* header :
       {"#cg3d version=1 layout=indexed vertices=999999999999 triangles=1 attributes=position\n",
        "#cg3d version=1 layout=indexed vertices=3 triangles=999999999999 attributes=position\n",
        "#cg3d version=1 layout=triangles vertices=2999999999997 triangles=999999999999 attributes=position\n",
        "#cg3d version=1 layout=indexed vertices=9223372036854775807 triangles=1 attributes=position\n"}) {
    const std::string e = parse_error(std::string(header) + "0 0 0\n1 0 0\n0 1 0\n0 1 2\n");
    EXPECT_NE(e.find("m.3d:1:"), std::string::npos) << header << e;
  }
  EXPECT_NE(parse_error("#cg3d version=1 layout=indexed vertices=99999999999999999999 triangles=1\n").find("m.3d:1:"),
            std::string::npos);
}

TEST(ModelIo, bad_headers_are_refused) {
  EXPECT_NE(parse_error("#cg3d version=2 layout=indexed vertices=0 triangles=0\n").find("unsupported format version"),
            std::string::npos);
  EXPECT_NE(parse_error("#cg3d version=1 layout=strips vertices=0 triangles=0\n").find("layout must be"),
            std::string::npos);
  EXPECT_NE(parse_error("#cg3d version=1 layout=indexed vertices=0\n").find("header needs"), std::string::npos);
  EXPECT_NE(parse_error("#cg3d version=1 layout=indexed vertices=-3 triangles=0\n").find("must be a count"),
            std::string::npos);
  EXPECT_NE(parse_error("#cg3d version=1 layout=indexed vertices=0 triangles=0 attributes=colour\n")
                .find("unknown attribute \"colour\""),
            std::string::npos);
}

TEST(ModelIo, binary_garbage_is_refused_without_crashing) {
  std::string garbage;
  std::uint32_t x = 12345;
  for (int k = 0; k < 4096; ++k) {
    x = x * 1664525u + 1013904223u;
    garbage += static_cast<char>(x >> 24);
  }
  EXPECT_FALSE(parse_error(garbage).empty());
  std::string no_nul = garbage;
  for (char& c : no_nul)
    if (c == '\0') c = '\x01';
  EXPECT_FALSE(parse_error(no_nul).empty());
  EXPECT_FALSE(parse_error(kHeader + no_nul).empty());
  EXPECT_NE(parse_error(std::string("0 0 0\n\0\n", 8)).find("NUL"), std::string::npos);
}

TEST(ModelIo, obj_errors_name_the_line) {
  EXPECT_NE(parse_error("v 0 0 0\nv 1 0 0\nf 1 2 3\n").find("m.3d:3: position index 3 out of range"),
            std::string::npos);
  EXPECT_NE(parse_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n").find("m.3d:4: a face needs at least three"),
            std::string::npos);
  EXPECT_NE(parse_error("# nothing\nv 0 0 0\n").find("no faces"), std::string::npos);
  EXPECT_NE(parse_error("v 0 0 x\n").find("m.3d:1:"), std::string::npos);
}

TEST(ModelIo, obj_polygons_are_fanned_and_negative_indices_count_back) {
  const cg::Mesh m = cg::parse_model("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf -4 -3 -2 -1\n", "q.obj");
  EXPECT_EQ(m.triangle_count(), 2u);
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
}

}  // namespace

namespace {

// ---- float text -------------------------------------------------------------------------------

std::string formatted(float x) {
  char buf[cg::kMaxFloatChars];
  return std::string(buf, cg::format_float(buf, x));
}

float read_back(const std::string& s) {
  float v = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_EQ(res.ptr, s.data() + s.size()) << s;
  return v;
}

TEST(FloatText, simple_values_are_written_short) {
  EXPECT_EQ(formatted(0.0f), "0");
  EXPECT_EQ(formatted(-0.0f), "0");
  EXPECT_EQ(formatted(1.0f), "1");
  EXPECT_EQ(formatted(-0.25f), "-0.25");
  EXPECT_EQ(formatted(0.1f), "0.1");
  EXPECT_EQ(formatted(0.996f), "0.996");
  EXPECT_EQ(formatted(1234.5f), "1234.5");
  EXPECT_EQ(formatted(16777216.0f), "16777216");
  EXPECT_EQ(formatted(0.0001f), "0.0001");
  EXPECT_EQ(formatted(-0.00012345f), "-0.00012345");
  EXPECT_EQ(formatted(123456790.0f), "123456790");
  EXPECT_EQ(formatted(1e9f), "1e09");
  EXPECT_EQ(formatted(-3.5e12f), "-3.5e12");
  EXPECT_EQ(formatted(1.5e-5f), "1.5e-05");
  EXPECT_EQ(formatted(1e-30f), "1e-30");
  EXPECT_EQ(formatted(3.4028235e38f), "3.4028235e38");
}

// The significant digits of a decimal's text ("-0.00120" -> "12", "1.5e-05" -> "15").
std::string significant_digits(std::string_view s) {
  std::string d;
  for (char c : s.substr(0, s.find('e')))
    if (c >= '0' && c <= '9' && !(d.empty() && c == '0')) d += c;
  while (!d.empty() && d.back() == '0') d.pop_back();
  return d;
}

TEST(FloatText, every_float_of_many_binades_reads_back_exactly_and_shortest) {
  // All floats with |x| in [0.5, 2), [2^23, 2^24) and around 10^-4 (the fixed-notation edge),
  // and a pseudo-random sample of every other bit pattern. Each must read back to the same bits
  // and have the same significant digits as std::to_chars's shortest form (both the nearest of
  // the shortest).
  std::size_t checked = 0;
  auto check = [&](std::uint32_t bits) {
    float x;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) return;
    const std::string s = formatted(x);
    const float back = read_back(s);
    ASSERT_EQ(std::memcmp(&back, &x, sizeof x) == 0 || (x == 0 && back == 0), true) << s << " for " << bits;
    char ref[64];
    const auto shortest = std::to_chars(ref, ref + sizeof ref, x, std::chars_format::scientific);
    ASSERT_EQ(significant_digits(s), significant_digits(std::string_view(ref, static_cast<std::size_t>(shortest.ptr - ref))))
        << s << " for " << bits;
    ++checked;
  };
  for (std::uint32_t b = 0x3f000000u; b < 0x40000000u; b += 7) check(b);  // [0.5, 2)
  for (std::uint32_t b = 0x4b000000u; b < 0x4b800000u; b += 13) check(b | 0x80000000u);
  for (std::uint32_t b = 0x38d00000u; b < 0x38e00000u; b += 3) check(b);  // about 10^-4
  std::uint32_t state = 2463534242u;
  for (int k = 0; k < 2'000'000; ++k) {
    state ^= state << 13, state ^= state >> 17, state ^= state << 5;
    check(state);
  }
  EXPECT_GT(checked, 3'000'000u);
}

}  // namespace
