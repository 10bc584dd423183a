// The .patch reader and the Bezier tessellation, checked on small hand-made files and on the
// Utah teapot (examples/teapot.patch, which must equal the staff's copy point for point).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cg/error.hpp"
#include "cg/model_io.hpp"
#include "cg/patch.hpp"
#include "support/missing_tool.hpp"
#include "support/paths.hpp"

namespace {

using cg::PatchSet;

std::string teapot_path() { return cg::test::source_dir() + "/examples/teapot.patch"; }
const PatchSet& teapot() {
  static const PatchSet set = cg::read_patch_file(teapot_path());
  return set;
}

// A flat single patch on z = 0: control point (row r, column c) at (r, c, 0).
std::string flat_patch_text() {
  std::string s = "1\n";
  for (int k = 0; k < 16; ++k) s += std::to_string(k) + (k < 15 ? ", " : "\n");
  s += "16\n";
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) s += std::to_string(r) + ", " + std::to_string(c) + ", 0\n";
  return s;
}

// The message of the UserError `text` raises, or "" when it parses.
std::string parse_error(const std::string& text) {
  try {
    cg::parse_patch(text, "t.patch");
  } catch (const cg::UserError& e) {
    return e.what();
  }
  return "";
}

// ---- parsing ----------------------------------------------------------------------------------

TEST(PatchParse, flat_patch_reads_its_indices_and_points) {
  const PatchSet set = cg::parse_patch(flat_patch_text(), "flat.patch");
  ASSERT_EQ(set.patches.size(), 1u);
  ASSERT_EQ(set.points.size(), 16u);
  for (int k = 0; k < 16; ++k) EXPECT_EQ(set.patches[0][k], static_cast<std::uint32_t>(k));
  EXPECT_EQ(set.points[6], glm::vec3(1, 2, 0));
}

TEST(PatchParse, crlf_and_blank_lines_are_accepted) {
  std::string text;
  for (char c : flat_patch_text()) text += c == '\n' ? std::string("\r\n\r\n") : std::string(1, c);
  EXPECT_EQ(cg::parse_patch(text, "crlf.patch").points.size(), 16u);
}

TEST(PatchParse, empty_file_is_an_error_naming_the_file) {
  EXPECT_EQ(parse_error(""), "t.patch: patch file is empty");
  EXPECT_EQ(parse_error(" \n\n \n"), "t.patch: patch file is empty");
}

TEST(PatchParse, index_out_of_range_names_the_patch_line) {
  std::string text = flat_patch_text();
  text.replace(text.find("15\n16"), 2, "16");  // patch line 2 now points at the 17th point
  const std::string e = parse_error(text);
  EXPECT_NE(e.find("t.patch:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("16 out of range"), std::string::npos) << e;
}

TEST(PatchParse, too_few_points_gives_the_line_where_the_file_ends) {
  std::string text = flat_patch_text();
  text.erase(text.rfind("3, 3, 0\n"));  // drop the last point: 15 of 16
  const std::string e = parse_error(text);
  EXPECT_NE(e.find("t.patch:19:"), std::string::npos) << e;
  EXPECT_NE(e.find("file ends early"), std::string::npos) << e;
}

TEST(PatchParse, non_number_names_its_line_and_value) {
  std::string text = flat_patch_text();
  text.replace(text.find("1, 2, 0"), 7, "1, two, 0");  // point (1, 2): line 4 + 4 + 2
  const std::string e = parse_error(text);
  EXPECT_NE(e.find("t.patch:10:"), std::string::npos) << e;
  EXPECT_NE(e.find("\"two\""), std::string::npos) << e;
}

TEST(PatchParse, wrong_count_of_indices_names_the_line) {
  std::string text = flat_patch_text();
  const std::size_t cut = text.find(", 15\n");  // 15 indices on line 2
  text = text.substr(0, cut) + text.substr(cut + 4);
  const std::string e = parse_error(text);
  EXPECT_NE(e.find("t.patch:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("needs 16"), std::string::npos) << e;
}

TEST(PatchParse, bad_counts_and_trailing_data_are_errors) {
  EXPECT_NE(parse_error("x\n").find("t.patch:1:"), std::string::npos);
  EXPECT_NE(parse_error("0\n").find("at least 1"), std::string::npos);
  // A count far beyond what the text can hold is refused before anything is allocated.
  EXPECT_NE(parse_error("999999999999\n0,0\n").find("more than the file can hold"), std::string::npos);
  EXPECT_NE(parse_error(flat_patch_text() + "7, 7, 7\n").find("t.patch:20:"), std::string::npos);
  std::string nan_point = flat_patch_text();
  nan_point.replace(nan_point.find("0, 0, 0"), 7, "nan, 0, 0");
  EXPECT_NE(parse_error(nan_point).find("finite number"), std::string::npos);
}

TEST(PatchParse, missing_file_is_named) {
  try {
    cg::read_patch_file("/nonexistent/teapot.patch");
    FAIL() << "no error";
  } catch (const cg::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/teapot.patch"), std::string::npos);
  }
}

TEST(PatchParse, example_teapot_equals_the_staff_teapot_point_for_point) {
  const std::string staff = cg::test::official_dir() + "/phase_3/teapot.patch";
  if (!std::filesystem::exists(staff)) CG_SKIP_MISSING(std::string("staff files not found at ") + staff);
  const PatchSet theirs = cg::read_patch_file(staff);
  const PatchSet& ours = teapot();
  ASSERT_EQ(ours.patches.size(), 32u);
  ASSERT_EQ(ours.points.size(), theirs.points.size());
  EXPECT_EQ(ours.patches, theirs.patches);
  for (std::size_t i = 0; i < ours.points.size(); ++i) EXPECT_EQ(ours.points[i], theirs.points[i]) << i;
}

// ---- tessellation -----------------------------------------------------------------------------

TEST(PatchTessellate, counts_follow_the_formula) {
  for (int level : {1, 2, 5, 10}) {
    const cg::Mesh mesh = cg::tessellate(teapot(), level);
    const std::size_t side = static_cast<std::size_t>(level) + 1;
    EXPECT_EQ(mesh.vertices.size(), 32 * side * side) << level;
    EXPECT_EQ(mesh.triangle_count(), 32u * 2 * level * level) << level;
    for (std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.vertices.size());
  }
}

TEST(PatchTessellate, patch_corners_equal_control_points) {
  const int level = 7, side = level + 1;
  const cg::Mesh mesh = cg::tessellate(teapot(), level);
  for (std::size_t p = 0; p < teapot().patches.size(); ++p) {
    const auto& idx = teapot().patches[p];
    const std::size_t base = p * side * side;
    // Vertex (i, j) of patch p is base + i * side + j; control point (row, col) is idx[4*row+col].
    EXPECT_EQ(mesh.vertices[base].position, teapot().points[idx[0]]) << p;
    EXPECT_EQ(mesh.vertices[base + level].position, teapot().points[idx[3]]) << p;
    EXPECT_EQ(mesh.vertices[base + level * side].position, teapot().points[idx[12]]) << p;
    EXPECT_EQ(mesh.vertices[base + level * side + level].position, teapot().points[idx[15]]) << p;
  }
}

TEST(PatchTessellate, flat_patch_is_the_bilinear_grid_with_uv_as_parameters) {
  const cg::Mesh mesh = cg::tessellate(cg::parse_patch(flat_patch_text(), "flat.patch"), 3);
  for (int i = 0; i <= 3; ++i)
    for (int j = 0; j <= 3; ++j) {
      const cg::Vertex& v = mesh.vertices[i * 4 + j];
      EXPECT_NEAR(v.position.x, i, 1e-6) << i << j;  // evenly spaced control points: linear
      EXPECT_NEAR(v.position.y, j, 1e-6) << i << j;
      EXPECT_FLOAT_EQ(v.uv.x, i / 3.0f);
      EXPECT_FLOAT_EQ(v.uv.y, j / 3.0f);
    }
}

TEST(PatchTessellate, evaluate_patch_derivatives_match_finite_differences) {
  const float h = 1e-3f;
  for (std::size_t p : {0u, 5u, 13u, 18u, 22u}) {
    const auto s = cg::evaluate_patch(teapot(), p, 0.4f, 0.7f);
    const glm::vec3 du = (cg::evaluate_patch(teapot(), p, 0.4f + h, 0.7f).position -
                          cg::evaluate_patch(teapot(), p, 0.4f - h, 0.7f).position) / (2 * h);
    const glm::vec3 dv = (cg::evaluate_patch(teapot(), p, 0.4f, 0.7f + h).position -
                          cg::evaluate_patch(teapot(), p, 0.4f, 0.7f - h).position) / (2 * h);
    EXPECT_LT(glm::length(du - s.du), 1e-2f * (1 + glm::length(s.du))) << p;
    EXPECT_LT(glm::length(dv - s.dv), 1e-2f * (1 + glm::length(s.dv))) << p;
  }
}

TEST(PatchTessellate, normals_are_finite_and_unit_everywhere_poles_included) {
  for (int level : {1, 4, 16}) {
    const cg::Mesh mesh = cg::tessellate(teapot(), level);
    for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
      const glm::vec3 n = mesh.vertices[k].normal;
      ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z)) << k;
      ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f) << "vertex " << k << " level " << level;
    }
  }
}

// Patch groups of the course's teapot data (Z up): which patches are which.
constexpr int kBody[] = {4, 5, 6, 7, 8, 9, 10, 11};
constexpr int kLidKnob[] = {20, 21, 22, 23};
constexpr int kLidSkirt[] = {24, 25, 26, 27};
constexpr int kBottom[] = {28, 29, 30, 31};

template <typename Check>
void for_vertices_of(const cg::Mesh& mesh, int side, const int (&patches)[4], Check check) {
  for (int p : patches)
    for (int k = 0; k < side * side; ++k) check(p, mesh.vertices[p * side * side + k]);
}
template <typename Check>
void for_vertices_of(const cg::Mesh& mesh, int side, const int (&patches)[8], Check check) {
  for (int p : patches)
    for (int k = 0; k < side * side; ++k) check(p, mesh.vertices[p * side * side + k]);
}

TEST(PatchTessellate, teapot_body_normals_point_away_from_the_axis) {
  const int level = 10, side = level + 1;
  const cg::Mesh mesh = cg::tessellate(teapot(), level);
  for_vertices_of(mesh, side, kBody, [](int p, const cg::Vertex& v) {
    const glm::vec3 radial(v.position.x, v.position.y, 0.0f);
    EXPECT_GT(glm::dot(v.normal, glm::normalize(radial)), 0.5f) << "patch " << p;
  });
}

TEST(PatchTessellate, teapot_lid_faces_up_and_bottom_faces_down_poles_included) {
  // The lid's skirt and the bottom meet their outer edges vertically (normal horizontal there),
  // so the bound is "never the wrong way" rather than "mostly up".
  const int level = 10, side = level + 1;
  const cg::Mesh mesh = cg::tessellate(teapot(), level);
  for_vertices_of(mesh, side, kLidSkirt, [](int p, const cg::Vertex& v) {
    EXPECT_GT(v.normal.z, -1e-5f) << "patch " << p;
  });
  for_vertices_of(mesh, side, kBottom, [](int p, const cg::Vertex& v) {
    EXPECT_LT(v.normal.z, 1e-5f) << "patch " << p;
  });
  // Mid-patch they are clearly up and down.
  for (int p : kLidSkirt) EXPECT_GT(mesh.vertices[p * side * side + 5 * side + 5].normal.z, 0.9f);
  for (int p : kBottom) EXPECT_LT(mesh.vertices[p * side * side + 5 * side + 5].normal.z, -0.9f);
  // The knob's top and the bottom's centre are collapsed edges (row u = 0): the normal there is
  // the limit, straight up and straight down, for every copy of the pole vertex.
  for (int p : kLidKnob)
    for (int j = 0; j <= level; ++j) EXPECT_GT(mesh.vertices[p * side * side + j].normal.z, 0.999f) << p << " " << j;
  for (int p : kBottom)
    for (int j = 0; j <= level; ++j) EXPECT_LT(mesh.vertices[p * side * side + j].normal.z, -0.999f) << p << " " << j;
}

// Generalised winding number of a triangle mesh at q (van Oosterom-Strackee solid angles / 4pi):
// about 1 inside a closed, outward-oriented surface and about 0 outside.
double winding_number(const cg::Mesh& mesh, glm::dvec3 q) {
  double total = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const glm::dvec3 a = glm::dvec3(mesh.corner(t, 0).position) - q;
    const glm::dvec3 b = glm::dvec3(mesh.corner(t, 1).position) - q;
    const glm::dvec3 c = glm::dvec3(mesh.corner(t, 2).position) - q;
    const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
    const double num = glm::dot(a, glm::cross(b, c));
    const double den = la * lb * lc + glm::dot(a, b) * lc + glm::dot(b, c) * la + glm::dot(c, a) * lb;
    total += 2 * std::atan2(num, den);
  }
  return total / (4 * M_PI);
}

TEST(PatchTessellate, every_teapot_normal_points_out_of_the_pot) {
  // Stepping a little along the normal leaves the pot (winding number below 1/2), stepping
  // against it enters (above 1/2). No vertex may have it the other way round. On patch borders
  // the test is blurred by the pot's open edges (the winding number is 1/2 on an open edge) and by
  // the handle and spout running into the body, so "outward" is required of the patches'
  // interior vertices only, all but a few near those joins.
  const int level = 8, side = level + 1;
  const cg::Mesh mesh = cg::tessellate(teapot(), level);
  const double step = 2e-3;
  std::size_t interior = 0, outward = 0, inward = 0;
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
    const cg::Vertex& v = mesh.vertices[k];
    const glm::dvec3 p(v.position), n(v.normal);
    const double ahead = winding_number(mesh, p + step * n);
    const double behind = winding_number(mesh, p - step * n);
    EXPECT_FALSE(ahead > 0.5 && behind < 0.5) << "vertex " << k << " has its normal pointing in";
    if (ahead > 0.5 && behind < 0.5) ++inward;
    const int i = static_cast<int>(k % (side * side)) / side, j = static_cast<int>(k % side);
    if (i == 0 || j == 0 || i == level || j == level) continue;
    ++interior;
    if (ahead < 0.5 && behind > 0.5) ++outward;
  }
  EXPECT_EQ(inward, 0u);
  EXPECT_GT(static_cast<double>(outward), 0.98 * static_cast<double>(interior))
      << outward << " of " << interior << " interior vertices point out";
}

TEST(PatchTessellate, winding_agrees_with_the_normals) {
  const cg::Mesh mesh = cg::tessellate(teapot(), 6);
  std::size_t checked = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const glm::vec3 a = mesh.corner(t, 0).position, b = mesh.corner(t, 1).position;
    const glm::vec3 c = mesh.corner(t, 2).position;
    const glm::vec3 face = glm::cross(b - a, c - a);
    if (glm::length(face) < 1e-7f) continue;  // the degenerate triangles at a collapsed edge
    const glm::vec3 mean = mesh.corner(t, 0).normal + mesh.corner(t, 1).normal + mesh.corner(t, 2).normal;
    EXPECT_GT(glm::dot(face, mean), 0.0f) << "triangle " << t;
    ++checked;
  }
  EXPECT_GT(checked, mesh.triangle_count() * 9 / 10);
}

// ---- adjacent patches meet without gaps -------------------------------------------------------

// The four boundary curves of a patch as control-point positions, in the order of the patch's
// own parameter: edge 0 is u = 0 (row 0), 1 is u = 1 (row 3), 2 is v = 0 (column 0), 3 is v = 1.
std::array<std::array<glm::vec3, 4>, 4> boundary_curves(const PatchSet& set, std::size_t p) {
  std::array<std::array<glm::vec3, 4>, 4> e{};
  const auto& idx = set.patches[p];
  for (int k = 0; k < 4; ++k) {
    e[0][k] = set.points[idx[k]];
    e[1][k] = set.points[idx[12 + k]];
    e[2][k] = set.points[idx[4 * k]];
    e[3][k] = set.points[idx[4 * k + 3]];
  }
  return e;
}

bool same_curve(const std::array<glm::vec3, 4>& a, const std::array<glm::vec3, 4>& b) {
  bool forward = true, backward = true;
  for (int k = 0; k < 4; ++k) {
    forward = forward && a[k] == b[k];
    backward = backward && a[k] == b[3 - k];
  }
  return forward || backward;
}

bool collapsed(const std::array<glm::vec3, 4>& c) {
  return c[0] == c[1] && c[1] == c[2] && c[2] == c[3];
}

TEST(PatchTessellate, adjacent_teapot_patches_meet_without_gaps) {
  // An edge is shared when another patch has the same boundary curve (same control points,
  // either direction). Every vertex the tessellation puts on a shared edge must coincide with a
  // vertex of the neighbour. The teapot's unshared edges are its open borders: the rim's inner
  // lip, the lid's outer edge, the spout's two ends and the handle's two ends (4 each).
  const PatchSet& set = teapot();
  const int level = 9, side = level + 1;
  const cg::Mesh mesh = cg::tessellate(set, level);
  auto vertex = [&](std::size_t p, int i, int j) { return mesh.vertices[(p * side + i) * side + j].position; };
  auto edge_vertex = [&](std::size_t p, int edge, int k) {
    switch (edge) {
      case 0: return vertex(p, 0, k);
      case 1: return vertex(p, level, k);
      case 2: return vertex(p, k, 0);
      default: return vertex(p, k, level);
    }
  };
  int shared = 0, open = 0, poles = 0;
  double worst = 0;
  for (std::size_t p = 0; p < set.patches.size(); ++p) {
    const auto mine = boundary_curves(set, p);
    for (int e = 0; e < 4; ++e) {
      if (collapsed(mine[e])) {
        ++poles;
        continue;
      }
      std::vector<std::pair<std::size_t, int>> neighbours;
      for (std::size_t q = 0; q < set.patches.size(); ++q) {
        if (q == p) continue;
        const auto theirs = boundary_curves(set, q);
        for (int f = 0; f < 4; ++f)
          if (same_curve(mine[e], theirs[f])) neighbours.push_back({q, f});
      }
      if (neighbours.empty()) {
        ++open;
        continue;
      }
      ++shared;
      EXPECT_EQ(neighbours.size(), 1u) << "patch " << p << " edge " << e << " is shared thrice";
      const auto [q, f] = neighbours[0];
      for (int k = 0; k <= level; ++k) {
        double best = 1e30;
        for (int m = 0; m <= level; ++m)
          best = std::min(best, static_cast<double>(glm::length(edge_vertex(p, e, k) - edge_vertex(q, f, m))));
        worst = std::max(worst, best);
        EXPECT_LT(best, 1e-5) << "patch " << p << " edge " << e << " vertex " << k << " vs patch " << q;
      }
    }
  }
  EXPECT_EQ(open, 16);
  EXPECT_EQ(poles, 8);  // the knob's top and the bottom's centre, 4 patches each
  EXPECT_EQ(shared, 32 * 4 - 16 - 8);
  RecordProperty("worst_gap", std::to_string(worst));
}

TEST(PatchTessellate, write_read_round_trip_is_exact) {
  const cg::Mesh mesh = cg::tessellate(teapot(), 5);
  const std::string path = cg::test::scratch_dir("patch_round_trip") + "/teapot.3d.indexed";
  cg::write_model_file(path, mesh, cg::ModelFormat::kIndexed);
  const cg::Mesh back = cg::read_model_file(path);
  EXPECT_EQ(back.indices, mesh.indices);
  ASSERT_EQ(back.vertices.size(), mesh.vertices.size());
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k) ASSERT_EQ(back.vertices[k], mesh.vertices[k]) << k;
}

}  // namespace
