// The glTF importer kept to its bounds (docs/input-output-contract.md, "Imported models"), run
// through the real engine with the hostile-input address-space cap (support/limits.hpp): files
// made here at run time, too big to keep in the repository.
//  - a valid 30 MB .gltf whose extras hold millions of numbers (it peaked at 2.7 GB) is read;
//  - a 100 000-triangle mesh drawn by 600 nodes (killed at 60 s with 2.5 GB) is refused from its
//    counts at once, and the same mesh drawn by 10 nodes is read.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/limits.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace {

constexpr int kSeconds = 120;

class ImportBoundsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::string(CG_ENGINE_EXE).empty()) GTEST_SKIP() << "the engine is not built";
    dir_ = cg::test::scratch_dir("import_bounds-" +
                                 std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  }
  // Draws `model` headlessly, inside the time limit and the address-space cap.
  cg::test::ProcessResult draw(const std::string& model) {
    std::ofstream(dir_ + "/scene.xml") << "<world>\n  <group>\n    <models>\n      <model file=\"" << model
                                       << "\"/>\n    </models>\n  </group>\n</world>\n";
    const auto r = cg::test::run_process(
        cg::test::with_limits({CG_ENGINE_EXE, "scene.xml", "--headless", "--output", "out.png", "--size", "32x32"},
                              kSeconds, cg::test::kHostileRunBytes),
        dir_);
    EXPECT_NE(r.exit_code, 124) << "killed after " << kSeconds << " s";
    EXPECT_LT(r.exit_code, 128) << "ended by a signal: " << r.err;
    return r;
  }
  std::string dir_;
};

// A .glb of `triangles` separate triangles (no indices) in one mesh, drawn by `nodes` nodes.
std::string many_triangles_glb(std::size_t triangles, int nodes) {
  std::vector<float> positions;
  positions.reserve(triangles * 9);
  for (std::size_t t = 0; t < triangles; ++t) {
    const float x = static_cast<float>(t % 1000) * 0.001f, y = static_cast<float>(t / 1000) * 0.001f;
    for (float v : {x, y, 0.0f, x + 0.001f, y, 0.0f, x, y + 0.001f, 0.0f}) positions.push_back(v);
  }
  const std::size_t bytes = positions.size() * 4;
  std::string node_list, scene_nodes;
  for (int i = 0; i < nodes; ++i) {
    if (i > 0) node_list += ',', scene_nodes += ',';
    node_list += "{\"mesh\":0,\"translation\":[0,0,";
    node_list += std::to_string(i);
    node_list += "]}";
    scene_nodes += std::to_string(i);
  }
  std::string json = "{\"asset\":{\"version\":\"2.0\"},\"scenes\":[{\"nodes\":[" + scene_nodes + "]}],\"nodes\":[" +
                     node_list + "],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}]," +
                     "\"buffers\":[{\"byteLength\":" + std::to_string(bytes) + "}],\"bufferViews\":[{\"buffer\":0," +
                     "\"byteLength\":" + std::to_string(bytes) + "}],\"accessors\":[{\"bufferView\":0,\"componentType\":" +
                     "5126,\"count\":" + std::to_string(triangles * 3) + ",\"type\":\"VEC3\"}]}";
  json.resize((json.size() + 3) & ~std::size_t{3}, ' ');
  auto u32 = [](std::size_t v) {
    const auto x = static_cast<std::uint32_t>(v);
    return std::string(reinterpret_cast<const char*>(&x), 4);
  };
  return "glTF" + u32(2) + u32(12 + 8 + json.size() + 8 + bytes) + u32(json.size()) + "JSON" + json + u32(bytes) +
         std::string("BIN\0", 4) + std::string(reinterpret_cast<const char*>(positions.data()), bytes);
}

TEST_F(ImportBoundsCli, a_30_mb_gltf_of_extras_is_read_inside_the_memory_cap) {
  std::string numbers;
  numbers.reserve(32u << 20);
  for (int i = 0; i < 5'000'000; ++i) numbers += i ? ",0.5" : "0.5";
  std::ofstream(dir_ + "/m.gltf")
      << "{\"asset\":{\"version\":\"2.0\"},\"extras\":[" << numbers << "],\"nodes\":[{\"mesh\":0,\"extras\":{\"a\":["
      << numbers << "]}}],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}],\"buffers\":[{"
      << "\"byteLength\":36,\"uri\":\"data:application/octet-stream;base64,"
         "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA\"}],\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}],"
         "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}]}";
  const auto r = draw("m.gltf");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(ImportBoundsCli, a_mesh_drawn_by_600_nodes_is_refused_from_its_counts_and_by_10_read) {
  std::ofstream(dir_ + "/m600.glb", std::ios::binary) << many_triangles_glb(100'000, 600);
  const auto refused = draw("m600.glb");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("m600.glb: the model expands to more than 50000000 triangles"), std::string::npos)
      << refused.err;
  std::ofstream(dir_ + "/m10.glb", std::ios::binary) << many_triangles_glb(100'000, 10);
  const auto read = draw("m10.glb");
  EXPECT_EQ(read.exit_code, 0) << read.err;
}

}  // namespace
