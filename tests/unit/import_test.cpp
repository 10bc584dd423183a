// Importing other tools' model files (cg/import.hpp): each format's geometry, normals, texture
// coordinates and materials, glTF written by the toolchain read back, and malformed files refused
// with their reason.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cg/error.hpp"
#include "cg/gltf_mesh_file.hpp"
#include "cg/import.hpp"
#include "cg/text.hpp"
#include "primitives/primitives.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"

namespace {

namespace fs = std::filesystem;
using cg::import::Format;

std::string data(const std::string& name) { return cg::test::source_dir() + "/tests/data/import/" + name; }

std::size_t triangles(const cg::import::Model& m) {
  std::size_t n = 0;
  for (const auto& p : m.parts) n += p.mesh.triangle_count();
  return n;
}

void expect_unit_normals(const cg::import::Model& m) {
  for (const auto& p : m.parts) {
    ASSERT_TRUE(p.mesh.attributes & cg::kNormal);
    for (const cg::Vertex& v : p.mesh.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
  }
}

TEST(Import, format_is_told_by_the_extension) {
  EXPECT_EQ(cg::import::format_for_path("a/b.GLB"), Format::kGlb);
  EXPECT_EQ(cg::import::format_for_path("x.gltf"), Format::kGltf);
  EXPECT_EQ(cg::import::format_for_path("x.ply"), Format::kPly);
  EXPECT_EQ(cg::import::format_for_path("x.Stl"), Format::kStl);
  EXPECT_EQ(cg::import::format_for_path("x.obj"), Format::kObj);
  EXPECT_FALSE(cg::import::format_for_path("x.3d"));
  EXPECT_FALSE(cg::import::format_for_path("x.3d.indexed"));
}

TEST(Import, ascii_ply_polygon_is_triangulated_with_its_normals_and_texture_coordinates) {
  const auto m = cg::import::read_model(data("quad_ascii.ply"), Format::kPly);
  ASSERT_EQ(m.parts.size(), 1u);
  EXPECT_EQ(triangles(m), 2u);
  EXPECT_EQ(m.parts[0].material, -1);  // PLY has no materials
  EXPECT_TRUE(m.parts[0].mesh.attributes & cg::kTexCoord);
  for (const cg::Vertex& v : m.parts[0].mesh.vertices) {
    EXPECT_NEAR(v.normal.y, 1.0f, 1e-6f);
    EXPECT_NEAR(v.uv.x, v.position.x + 0.5f, 1e-6f);  // s runs with x, t against z
    EXPECT_NEAR(v.uv.y, 0.5f - v.position.z, 1e-6f);
  }
}

TEST(Import, binary_ply_without_normals_gets_unit_normals) {
  const auto m = cg::import::read_model(data("tetra_binary.ply"), Format::kPly);
  EXPECT_EQ(triangles(m), 4u);
  expect_unit_normals(m);
}

TEST(Import, binary_and_text_stl_read_the_same_triangles) {
  const auto bin = cg::import::read_model(data("tetra_binary.stl"), Format::kStl);
  const auto text = cg::import::read_model(data("tetra_ascii.stl"), Format::kStl);
  EXPECT_EQ(triangles(bin), 4u);
  EXPECT_EQ(triangles(text), 4u);
  expect_unit_normals(bin);
  const cg::Bounds a = cg::bounds_of(bin.parts[0].mesh), b = cg::bounds_of(text.parts[0].mesh);
  EXPECT_EQ(a.min, b.min);
  EXPECT_EQ(a.max, b.max);
}

TEST(Import, obj_materials_become_parts_with_their_colours_and_texture_file) {
  const auto m = cg::import::read_model(data("two_materials.obj"), Format::kObj);
  ASSERT_EQ(m.parts.size(), 2u);
  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(triangles(m), 4u);
  const cg::import::Material& red = m.materials[static_cast<std::size_t>(m.parts[0].material)];
  EXPECT_NEAR(red.colour.diffuse.r, 0.8f, 1e-6f);
  EXPECT_NEAR(red.colour.diffuse.g, 0.1f, 1e-6f);
  EXPECT_NEAR(red.colour.ambient.r, 0.2f, 1e-6f);
  EXPECT_NEAR(red.colour.shininess, 64.0f, 1e-4f);
  EXPECT_EQ(red.texture, -1);
  const cg::import::Material& checker = m.materials[static_cast<std::size_t>(m.parts[1].material)];
  ASSERT_GE(checker.texture, 0);
  EXPECT_EQ(fs::path(m.textures[static_cast<std::size_t>(checker.texture)].file).filename(), "checker.png");
  EXPECT_EQ(fs::path(m.textures[0].file).parent_path(), fs::path(data("")).parent_path());
}

// An OBJ naming `mtl` as its material library, in a fresh folder; returns the OBJ's path.
std::string obj_with_library(const std::string& folder, const std::string& mtl) {
  const std::string dir = cg::test::scratch_dir(folder);
  std::ofstream(dir + "/m.obj") << "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                   "usemtl a\nf 1 2 3\nusemtl b\nf 2 4 3\n";
  std::ofstream(dir + "/m.mtl", std::ios::binary) << mtl;
  return dir + "/m.obj";
}

// The diffuse colour of the material of `part` (which must have one).
glm::vec3 diffuse_of(const cg::import::Model& m, std::size_t part) {
  const int material = m.parts.at(part).material;
  if (material < 0) throw std::out_of_range("the part has no material");
  return m.materials.at(static_cast<std::size_t>(material)).colour.diffuse;
}

std::string texture_of(const cg::import::Model& m, std::size_t part) {
  const int material = m.parts.at(part).material;
  if (material < 0) return "(no material)";
  const int texture = m.materials.at(static_cast<std::size_t>(material)).texture;
  return texture < 0 ? "(no texture)" : fs::path(m.textures.at(static_cast<std::size_t>(texture)).file).filename().string();
}

TEST(ImportMtl, texture_options_are_read_past_to_the_file_name) {
  const auto m = cg::import::read_model(
      obj_with_library("import_mtl_options", "newmtl a\nKd 1 0 0\nmap_Kd -s 2 2 1 -o 0.5 -clamp on -bm 0.3 a.png\n"
                                             "newmtl b\nKd 0 0 1\nmap_Kd -imfchan r -unknown b.png"),
      Format::kObj);
  ASSERT_EQ(m.parts.size(), 2u);
  EXPECT_EQ(texture_of(m, 0), "a.png");
  EXPECT_EQ(texture_of(m, 1), "b.png");
  EXPECT_NEAR(diffuse_of(m, 1).b, 1.0f, 1e-6f);
}

TEST(ImportMtl, a_texture_statement_without_a_file_name_or_before_any_material_is_left_out) {
  // One before any "newmtl" made assimp write through a null material (fuzz_obj_mtl).
  for (const char* mtl : {"newmtl a\nKd 1 0 0\nmap_Kd ", "newmtl a\nKd 1 0 0\nmap_Kd -s 1 1 1\n", "newmtl a\nmap_Kd\n",
                          "map_Kd before_any_material.png\nnewmtl a\nKd 1 0 0\n"}) {
    const auto m = cg::import::read_model(obj_with_library("import_mtl_no_name", mtl), Format::kObj);
    EXPECT_EQ(texture_of(m, 0), "(no texture)") << mtl;
  }
}

TEST(ImportMtl, statements_this_toolchain_does_not_use_are_ignored) {
  const auto m = cg::import::read_model(
      obj_with_library("import_mtl_unused", "newmtl a\nKd 0 1 0\nmap_bump\nbump\nrefl -type sphere\nd 0.5\nillum 2\n"
                                            "norm\ndisp\nPr 1\nnewmtl b\nKd 0 0 1\n"),
      Format::kObj);
  ASSERT_EQ(m.parts.size(), 2u);
  EXPECT_NEAR(diffuse_of(m, 0).g, 1.0f, 1e-6f);
}

TEST(ImportMtl, a_library_of_a_few_bytes_is_read) {
  const auto m = cg::import::read_model(obj_with_library("import_mtl_short", "newmtl a\nKd 0 1 0"), Format::kObj);
  EXPECT_NEAR(diffuse_of(m, 0).g, 1.0f, 1e-6f);
}

TEST(ImportMtl, a_missing_library_is_a_warning_and_the_model_reads) {
  const std::string obj = obj_with_library("import_mtl_missing", "");
  fs::remove(fs::path(obj).parent_path() / "m.mtl");
  const auto m = cg::import::read_model(obj, Format::kObj);
  EXPECT_EQ(triangles(m), 2u);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_THAT(m.warnings[0], ::testing::HasSubstr("material library \"m.mtl\" not found"));
}

TEST(ImportMtl, a_library_holding_a_nul_byte_is_refused_at_its_line) {
  const std::string obj = obj_with_library("import_mtl_nul", std::string("newmtl a\nKd 1 0 0\nKs 1\0 0 0\n", 27));
  try {
    cg::import::read_model(obj, Format::kObj);
    FAIL() << "accepted";
  } catch (const cg::UserError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("m.mtl:3: holds a NUL byte"));
  }
}

TEST(Import, gltf_with_a_data_uri_applies_its_node_transform_and_flat_normals) {
  const auto m = cg::import::read_model(data("triangle_data_uri.gltf"), Format::kGltf);
  ASSERT_EQ(triangles(m), 1u);
  const cg::Mesh& mesh = m.parts[0].mesh;
  for (const cg::Vertex& v : mesh.vertices) {
    EXPECT_FLOAT_EQ(v.position.z, 1.0f);  // the node's translation
    EXPECT_FLOAT_EQ(v.normal.z, 1.0f);    // no NORMAL: the face's own
  }
}

TEST(Import, a_glb_the_generator_writes_reads_back_as_the_same_mesh) {
  const std::string dir = cg::test::scratch_dir("import_unit_roundtrip");
  const cg::Mesh torus = cg::primitives::torus(1, 0.3f, 12, 8);
  cg::gltf::write_mesh_file(dir + "/t.glb", torus);
  cg::gltf::write_mesh_file(dir + "/t.gltf", torus);
  for (const char* name : {"/t.glb", "/t.gltf"}) {
    const auto m = cg::import::read_model(dir + name, cg::import::format_for_path(name).value());
    ASSERT_EQ(m.parts.size(), 1u) << name;
    const cg::Mesh& back = m.parts[0].mesh;
    ASSERT_EQ(back.triangle_count(), torus.triangle_count()) << name;
    for (std::size_t t = 0; t < torus.triangle_count(); ++t)
      for (int c = 0; c < 3; ++c) {
        const cg::Vertex &a = torus.corner(t, c), &b = back.corner(t, c);
        EXPECT_EQ(a.position, b.position);
        EXPECT_NEAR(glm::distance(a.normal, b.normal), 0.0f, 1e-6f);
        EXPECT_NEAR(glm::distance(a.uv, b.uv), 0.0f, 1e-6f);  // flipped on the way out and back
      }
    // The generator's file carries the staff's default material, exactly, in its extras.
    ASSERT_EQ(m.materials.size(), 1u);
    EXPECT_EQ(m.materials[0].colour, cg::FixedMaterial{});
  }
}

// ---- malformed files ---------------------------------------------------------------------------

std::vector<std::uint8_t> bytes_of(const std::string& text) { return {text.begin(), text.end()}; }

std::string error_of(const std::vector<std::uint8_t>& bytes, Format format, const std::string& name) {
  try {
    cg::import::parse_model(bytes, format, name);
  } catch (const cg::UserError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::uint8_t> file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(ImportErrors, every_truncation_of_a_glb_is_refused_with_the_files_name) {
  const std::vector<std::uint8_t> whole = file(data("small_sphere.glb"));
  ASSERT_GT(whole.size(), 100u);
  for (std::size_t cut = 0; cut < whole.size(); cut += 7) {
    const std::vector<std::uint8_t> part(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(cut));
    const std::string e = error_of(part, Format::kGlb, "cut.glb");
    EXPECT_EQ(e.rfind("cut.glb: ", 0), 0u) << "cut at " << cut << ": " << e;
  }
}

std::string gltf_with(const std::string& accessors, const std::string& views, int buffer_length,
                      const std::string& extra = "") {
  return R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
         R"("buffers":[{"byteLength":)" + std::to_string(buffer_length) +
         R"(,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAAAAAEABwAAAA=="}],)"
         R"("bufferViews":)" + views + R"(,"accessors":)" + accessors + extra + "}";
}

const char* kViews = R"([{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}])";
const char* kAccessors =
    R"([{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}])";

TEST(ImportErrors, the_valid_base_case_reads) {
  EXPECT_EQ(error_of(bytes_of(gltf_with(kAccessors, kViews, 52)), Format::kGltf, "ok.gltf"), "");
}

TEST(ImportErrors, an_accessor_claiming_more_elements_than_its_view_holds) {
  const std::string big =
      R"([{"bufferView":0,"componentType":5126,"count":3000000000,"type":"VEC3"},{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}])";
  const std::string e = error_of(bytes_of(gltf_with(big, kViews, 52)), Format::kGltf, "big.gltf");
  EXPECT_NE(e.find("big.gltf: POSITION (accessor 0) claims more data than its buffer view holds"), std::string::npos) << e;
}

TEST(ImportErrors, a_view_reaching_past_its_buffer) {
  const std::string views = R"([{"buffer":0,"byteOffset":40,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}])";
  const std::string e = error_of(bytes_of(gltf_with(kAccessors, views, 52)), Format::kGltf, "v.gltf");
  EXPECT_NE(e.find("reaching past its buffer"), std::string::npos) << e;
}

TEST(ImportErrors, an_index_out_of_range) {
  // The second index view holds 0, 1, 7 for a primitive of three vertices.
  const std::string views =
      R"([{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":44,"byteLength":6}])";
  const std::string e = error_of(bytes_of(gltf_with(kAccessors, views, 52)), Format::kGltf, "i.gltf");
  EXPECT_NE(e.find("i.gltf: index 7 is out of range (3 vertices)"), std::string::npos) << e;
}

TEST(ImportErrors, a_node_tree_with_a_cycle) {
  const std::string json = gltf_with(kAccessors, kViews, 52);
  std::string cyclic = json;
  cyclic.replace(cyclic.find(R"("nodes":[{"mesh":0}])"), std::strlen(R"("nodes":[{"mesh":0}])"),
                 R"("nodes":[{"mesh":0,"children":[1]},{"children":[0]}])");
  const std::string e = error_of(bytes_of(cyclic), Format::kGltf, "c.gltf");
  EXPECT_NE(e.find("appears twice in the node tree"), std::string::npos) << e;
}

TEST(ImportErrors, a_required_extension_this_reader_lacks) {
  const std::string e = error_of(bytes_of(gltf_with(kAccessors, kViews, 52,
                                                    R"(,"extensionsUsed":["KHR_draco_mesh_compression"],"extensionsRequired":["KHR_draco_mesh_compression"])")),
                                 Format::kGltf, "d.gltf");
  EXPECT_NE(e.find("needs the glTF extension KHR_draco_mesh_compression"), std::string::npos) << e;
}

TEST(ImportErrors, not_json_at_all) {
  const std::string e = error_of(bytes_of("{ this is not json"), Format::kGltf, "n.gltf");
  EXPECT_NE(e.find("n.gltf: not a valid glTF file"), std::string::npos) << e;
}

TEST(ImportErrors, a_ply_header_promising_more_than_the_file_holds) {
  const std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  const std::string e = error_of(bytes_of(ply), Format::kPly, "lie.ply");
  EXPECT_NE(e.find("claims 2000000000 entries, more than the file holds"), std::string::npos) << e;
}

TEST(ImportErrors, a_ply_list_longer_than_the_file) {
  std::vector<std::uint8_t> b = file(data("tetra_binary.ply"));
  b[b.size() - 13] = 200;  // the last face's count byte
  const std::string e = error_of(b, Format::kPly, "list.ply");
  EXPECT_NE(e.find("claims more values than the file holds"), std::string::npos) << e;
}

TEST(ImportErrors, a_truncated_binary_stl) {
  std::vector<std::uint8_t> b = file(data("tetra_binary.stl"));
  b.resize(b.size() - 20);
  const std::string e = error_of(b, Format::kStl, "cut.stl");
  EXPECT_NE(e.find("cut.stl: not an STL file: a binary STL of 4 triangles"), std::string::npos) << e;
}

TEST(ImportErrors, an_obj_face_out_of_range_names_its_line) {
  const std::string e = error_of(bytes_of("v 0 0 0\nv 1 0 0\nf 1 2 3\n"), Format::kObj, "bad.obj");
  EXPECT_NE(e.find("bad.obj:3:"), std::string::npos) << e;
}

TEST(ImportErrors, empty_files) {
  for (Format f : {Format::kGlb, Format::kGltf, Format::kPly, Format::kStl, Format::kObj})
    EXPECT_NE(error_of({}, f, "e.x").find("e.x: "), std::string::npos);
}

// ---- through a scene ---------------------------------------------------------------------------

TEST(ImportScene, a_model_file_of_two_materials_draws_as_two_models_with_the_files_colours) {
  const std::string dir = cg::test::scratch_dir("import_unit_scene");
  for (const char* f : {"two_materials.obj", "two_materials.mtl"}) fs::copy_file(data(f), dir + "/" + f);
  cg::Image checker;
  checker.width = checker.height = 2;
  checker.pixels.assign(16, 255);
  cg::write_png(dir + "/checker.png", checker);
  const auto scene = cg::scene::parse_scene(R"(<world><group><models><model file="two_materials.obj"/>
    <model file="two_materials.obj"><color><diffuse R="0" G="255" B="0"/></color></model></models></group></world>)",
                                            dir + "/scene.xml");
  ASSERT_EQ(scene.groups[0].models.size(), 4u);
  EXPECT_EQ(scene.meshes.size(), 2u);  // the file is read once
  EXPECT_EQ(scene.textures.size(), 1u);
  const auto& m = scene.groups[0].models;
  EXPECT_NEAR(m[0].material.diffuse.r, 0.8f, 1e-6f);
  EXPECT_EQ(m[0].texture, -1);
  EXPECT_EQ(m[1].texture, 0);
  // A <color> wins over the file's materials; the file's texture stays.
  EXPECT_EQ(m[2].material.diffuse, glm::vec3(0, 1, 0));
  EXPECT_EQ(m[3].material.diffuse, glm::vec3(0, 1, 0));
  EXPECT_EQ(m[3].texture, 0);
}

TEST(ImportScene, a_broken_model_file_is_one_error_at_the_models_line) {
  const std::string dir = cg::test::scratch_dir("import_unit_broken");
  std::ofstream(dir + "/broken.glb") << "glTF not really";
  try {
    cg::scene::parse_scene("<world>\n<group><models>\n<model file=\"broken.glb\"/></models></group></world>",
                           dir + "/scene.xml");
    FAIL() << "no error";
  } catch (const cg::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.xml:3: model \"broken.glb\": "), std::string::npos) << e.what();
  }
}

}  // namespace
