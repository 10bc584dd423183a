// The glTF importer's bounds (docs/input-output-contract.md, "Imported models"): JSON nesting
// refused before anything recurses, what the importer does not use left out (the rest costed
// against the memory budget), the triangle limit checked from the counts, a .glb whose JSON
// was trimmed still read whole; and the appends that gather parts growing geometrically.
#include <cstring>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cg/error.hpp"
#include "cg/import.hpp"
#include "cg/mesh.hpp"

namespace {

using cg::import::Format;
using ::testing::HasSubstr;

// One triangle (positions 0,0,0 1,0,0 0,1,0; indices 0 1 2) in a data URI, as the buffer.
constexpr const char* kTriangleBuffer =
    "\"buffers\":[{\"byteLength\":44,\"uri\":\"data:application/octet-stream;base64,"
    "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA=\"}],"
    "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":36},{\"buffer\":0,\"byteOffset\":36,\"byteLength\":6}],"
    "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"},"
    "{\"bufferView\":1,\"componentType\":5123,\"count\":COUNT,\"type\":\"SCALAR\"}]";

// A triangle drawn by `nodes` nodes, `node_extra` inside the first node's object and `top`
// among the root's members.
constexpr const char* kMaterial = "{\"extras\":{\"cg_fixed_function\":{\"diffuse\":[0,1,0]},\"other\":[1,2,3]}}";

std::string triangle(const std::string& node_extra = "", const std::string& top = "", int nodes = 1,
                     const std::string& count = "3", const std::string& materials = kMaterial) {
  std::string node_list, scene_nodes;
  for (int i = 0; i < nodes; ++i) {
    node_list += std::string(i ? "," : "") + "{\"mesh\":0" + (i == 0 ? node_extra : "") + "}";
    scene_nodes += (i ? "," : "") + std::to_string(i);
  }
  std::string buffer = kTriangleBuffer;
  buffer.replace(buffer.find("COUNT"), 5, count);
  return "{\"asset\":{\"version\":\"2.0\"},\"scenes\":[{\"nodes\":[" + scene_nodes + "]}],\"nodes\":[" + node_list +
         "],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1,\"material\":0}]}]," +
         "\"materials\":[" + materials + "]," + buffer + top +
         "}";
}

cg::import::Model parse(const std::string& text, Format format = Format::kGltf) {
  return cg::import::parse_model(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()), format,
                                 "m.gltf");
}

std::string error_of(const std::string& text, Format format = Format::kGltf) {
  try {
    parse(text, format);
  } catch (const cg::UserError& e) {
    return e.what();
  }
  return "";
}

std::string nested(int levels) { return std::string(static_cast<std::size_t>(levels), '[') + std::string(static_cast<std::size_t>(levels), ']'); }

// The same document as a .glb (JSON chunk only; the buffer is a data URI).
std::string as_glb(std::string json) {
  json.resize((json.size() + 3) & ~std::size_t{3}, ' ');
  auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  return "glTF" + u32(2) + u32(static_cast<std::uint32_t>(20 + json.size())) +
         u32(static_cast<std::uint32_t>(json.size())) + "JSON" + json;
}

TEST(ImportBounds, json_nested_past_the_limit_is_refused_before_anything_recurses) {
  // 100 000 levels: tinygltf's recursive copy of extras overflowed the stack at about 20 000.
  const std::string deep = triangle(",\"extras\":" + nested(100000));
  EXPECT_THAT(error_of(deep), HasSubstr("m.gltf: its JSON is nested more than 64 levels deep"));
  EXPECT_THAT(error_of(as_glb(deep), Format::kGlb), HasSubstr("nested more than 64 levels deep"));
  // Deep anywhere counts, not only in extras (an extension, a value of the document itself).
  EXPECT_THAT(error_of(triangle("", ",\"asset2\":" + nested(70))), HasSubstr("nested more than 64"));
}

TEST(ImportBounds, json_up_to_the_limit_is_read) {
  // The root, "nodes" and the node are three levels: 61 more make 64.
  EXPECT_EQ(parse(triangle(",\"extras\":" + nested(61))).parts.size(), 1u);
  EXPECT_THAT(error_of(triangle(",\"extras\":" + nested(62))), HasSubstr("nested more than 64"));
}

TEST(ImportBounds, extras_extensions_and_animations_are_left_out_and_the_toolchains_colours_kept) {
  std::string wide = "[";
  for (int i = 0; i < 200000; ++i) wide += (i ? ",1" : "1");
  wide += "]";
  const std::string top = ",\"extras\":" + wide + ",\"extensions\":{\"X_y\":" + wide + "},\"animations\":[" + wide + "]";
  for (const std::string& text : {triangle(",\"extras\":" + wide, top), as_glb(triangle(",\"extras\":" + wide, top))}) {
    const cg::import::Model m = parse(text, text[0] == 'g' ? Format::kGlb : Format::kGltf);
    ASSERT_EQ(m.parts.size(), 1u);
    EXPECT_EQ(m.parts[0].mesh.triangle_count(), 1u);
    EXPECT_EQ(m.parts[0].mesh.vertices[1].position, glm::vec3(1, 0, 0));
    ASSERT_EQ(m.materials.size(), 1u);
    EXPECT_EQ(m.materials[0].colour.diffuse, glm::vec3(0, 1, 0)) << "a material's cg_fixed_function is kept";
  }
}

TEST(ImportBounds, a_document_past_the_memory_budget_is_refused_from_its_counts) {
  // 200 000 empty materials: tinygltf holds each in about 2 KiB (400 MiB), from 600 KB of text.
  std::string materials = "{}";
  for (int i = 1; i < 200000; ++i) materials += ",{}";
  EXPECT_THAT(error_of(triangle("", "", 1, "3", materials)), HasSubstr("its JSON would take more than 256.0 MiB once read"));
  // The same count of numbers in extras is left out, not costed.
  EXPECT_EQ(error_of(triangle(",\"extras\":[" + materials + "]")), "");
}

TEST(ImportBounds, the_triangle_limit_is_checked_from_the_counts_before_any_data) {
  // 3 nodes x 20 000 000 triangles: refused from the accessor's count, before the reader finds
  // that its buffer view holds 3 indices.
  EXPECT_THAT(error_of(triangle("", "", 3, "60000000")), HasSubstr("expands to more than 50000000 triangles"));
  EXPECT_THAT(error_of(triangle("", "", 2, "60000000")), HasSubstr("claims more data than its buffer view holds"));
  EXPECT_EQ(parse(triangle("", "", 600)).parts[0].mesh.triangle_count(), 600u);
}

TEST(ImportBounds, a_glb_header_that_lies_is_refused_as_such) {
  std::string glb = as_glb(triangle());
  const std::uint32_t huge = 1u << 30;
  std::memcpy(glb.data() + 8, &huge, 4);
  EXPECT_THAT(error_of(glb, Format::kGlb), HasSubstr("its header gives 1073741824 bytes, the file holds"));
  EXPECT_THAT(error_of(glb.substr(0, 16), Format::kGlb), HasSubstr("too short for its header"));
}

TEST(MeshAppend, many_appends_grow_the_storage_geometrically) {
  cg::Mesh part;
  part.vertices.resize(100);
  part.indices.assign(300, 0);
  cg::Mesh all;
  int moves = 0;
  const void* last = nullptr;
  for (int i = 0; i < 1000; ++i) {
    cg::append(all, part);
    if (all.indices.data() != last) ++moves, last = all.indices.data();
  }
  EXPECT_EQ(all.indices.size(), 300000u);
  EXPECT_EQ(all.indices[299999], 999u * 100u);
  EXPECT_LT(moves, 30) << "each append reserved exactly its own size: every earlier part was copied again";
}

}  // namespace
