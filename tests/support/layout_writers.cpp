#include "support/layout_writers.hpp"

#include <bit>
#include <functional>
#include <random>

#include "cg/float_text.hpp"

namespace cg::test {

namespace {

std::string num(float x) {
  char buf[kMaxFloatChars];
  return std::string(buf, format_float(buf, x));
}

// How a writer lays out one vertex: which of its numbers, joined by `sep`.
struct VertexStyle {
  int width = 3;  // 3: x y z; 6: + normal; 8: + normal and u v
  std::string sep = " ";
};

std::string vertex_line(const Vertex& v, const VertexStyle& s) {
  const float n[8] = {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z, v.uv.x, v.uv.y};
  std::string out;
  for (int k = 0; k < s.width; ++k) out += (k ? s.sep : "") + num(n[k]);
  return out + "\n";
}

unsigned attributes_of(int width) { return width == 8 ? kAllAttributes : width == 6 ? kPosition | kNormal : kPosition; }

std::string vertex_lines(const std::vector<Vertex>& vs, const VertexStyle& s) {
  std::string out;
  for (const Vertex& v : vs) out += vertex_line(v, s);
  return out;
}

std::string normal_block(const std::vector<Vertex>& vs) {
  std::string out;
  for (const Vertex& v : vs) out += num(v.normal.x) + " " + num(v.normal.y) + " " + num(v.normal.z) + "\n";
  return out;
}

std::string uv_block(const std::vector<Vertex>& vs) {
  std::string out;
  for (const Vertex& v : vs) out += num(v.uv.x) + " " + num(v.uv.y) + "\n";
  return out;
}

// Indices three a line (`per_line` 3) or one a line, counted from `base`, each line led by `lead`.
std::string index_lines(const std::vector<std::uint32_t>& indices, int per_line, int base, const std::string& lead = "") {
  std::string out;
  for (std::size_t k = 0; k < indices.size(); k += static_cast<std::size_t>(per_line)) {
    out += lead;
    for (int c = 0; c < per_line; ++c) out += (c ? " " : "") + std::to_string(indices[k + static_cast<std::size_t>(c)] + static_cast<unsigned>(base));
    out += "\n";
  }
  return out;
}

}  // namespace

Mesh random_indexed_mesh(unsigned seed, int vertices, int triangles) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> coordinate(-2.0f, 2.0f), unit(0.0f, 1.0f);
  Mesh m;
  for (int k = 0; k < vertices; ++k) {
    Vertex v;
    v.position = {coordinate(random), coordinate(random), coordinate(random)};
    v.normal = glm::normalize(glm::vec3{coordinate(random), coordinate(random), coordinate(random)} + glm::vec3(0.01f));
    v.uv = {unit(random), unit(random)};
    m.vertices.push_back(v);
  }
  std::uniform_int_distribution<std::uint32_t> any(0, static_cast<std::uint32_t>(vertices - 1));
  for (int k = 0; k < 3 * triangles; ++k)
    m.indices.push_back(k < vertices ? static_cast<std::uint32_t>(k) : any(random));  // every vertex used
  return m;
}

std::vector<LayoutSample> write_in_binary_layouts(const Mesh& mesh) {
  std::vector<LayoutSample> out;
  for (const int floats : {3, 8}) {
    std::string bytes;
    for (const Vertex& v : expand(mesh).vertices) {
      const float n[8] = {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z, v.uv.x, v.uv.y};
      for (int k = 0; k < floats; ++k) {
        const auto bits = std::bit_cast<std::uint32_t>(n[k]);
        for (int b = 0; b < 4; ++b) bytes += static_cast<char>((bits >> (8 * b)) & 0xffu);
      }
    }
    const std::string layout = floats == 3 ? "binary-xyz" : "binary-xyz-normal-uv";
    out.push_back({layout, bytes, attributes_of(floats), layout});
  }
  return out;
}

std::vector<LayoutSample> write_in_every_layout(const Mesh& input) {
  const Mesh indexed = input.indexed() ? input : weld_identical(input);
  const Mesh list = expand(indexed);
  const std::vector<Vertex>& v = indexed.vertices;
  const std::vector<Vertex>& corners = list.vertices;
  const std::string nv = std::to_string(v.size()), nt = std::to_string(indexed.triangle_count()),
                    ni = std::to_string(indexed.indices.size()), nc = std::to_string(corners.size());
  std::vector<LayoutSample> out;
  auto add = [&](std::string name, std::string text, unsigned attributes, std::string layout) {
    out.push_back({std::move(name), std::move(text), attributes, std::move(layout)});
  };
  for (const VertexStyle& s : {VertexStyle{3, " "}, VertexStyle{3, ";"}, VertexStyle{6, ", "}, VertexStyle{8, "\t"}})
    add("lines-" + std::to_string(s.width) + (s.sep == ";" ? "-semicolons" : s.sep == ", " ? "-commas" : ""),
        vertex_lines(corners, s), attributes_of(s.width), "lines");
  add("count-lines", nc + "\n" + vertex_lines(corners, {3, " "}), kPosition, "count-lines");
  add("count-lines-triangle-count-8", std::to_string(list.triangle_count()) + "\n" + vertex_lines(corners, {8, ";"}),
      kAllAttributes, "count-lines");
  {
    std::string one;
    for (const Vertex& c : corners) {
      std::string line = vertex_line(c, {6, " "});
      line.back() = ' ';
      one += line;
    }
    add("count-one-line-6", nc + "\n" + one + "\n", kPosition | kNormal, "count-one-line");
  }
  add("count-blocks-normals", nc + "\n" + vertex_lines(corners, {3, " "}) + "\n" + normal_block(corners),
      kPosition | kNormal, "count-blocks");
  add("count-blocks-normals-uvs",
      nc + "\n" + vertex_lines(corners, {3, " "}) + normal_block(corners) + "\n\n" + uv_block(corners), kAllAttributes,
      "count-blocks");
  add("nv-nt-0based", nv + " " + nt + "\n" + vertex_lines(v, {3, " "}) + index_lines(indexed.indices, 3, 0), kPosition,
      "nv-nt");
  add("nv-nt-1based-with-blocks",
      nv + " " + nt + "\n" + vertex_lines(v, {3, " "}) + normal_block(v) + uv_block(v) + index_lines(indexed.indices, 3, 1),
      kAllAttributes, "nv-nt");
  add("nv-ni-triples-8", nv + " " + ni + "\n" + vertex_lines(v, {8, " "}) + index_lines(indexed.indices, 3, 0),
      kAllAttributes, "nv-ni");
  add("nv-ni-one-a-line-6", nv + " " + ni + "\n" + vertex_lines(v, {6, ","}) + index_lines(indexed.indices, 1, 0),
      kPosition | kNormal, "nv-ni");
  add("nv-then-nt", nv + "\n" + vertex_lines(v, {3, " "}) + nt + "\n" + index_lines(indexed.indices, 3, 0), kPosition,
      "nv-then-nt");
  add("nv-then-ni-one-a-line-1based", nv + "\n" + vertex_lines(v, {8, " "}) + ni + "\n" + index_lines(indexed.indices, 1, 1),
      kAllAttributes, "nv-then-ni");
  add("i-lines", vertex_lines(v, {3, " "}) + index_lines(indexed.indices, 1, 0, "i"), kPosition, "i-lines");
  add("i-lines-spaced-1based-8", vertex_lines(v, {8, ";"}) + index_lines(indexed.indices, 1, 1, "i "), kAllAttributes,
      "i-lines");
  {
    std::string nine, grouped;
    for (std::size_t k = 0; k < corners.size(); k += 3) {
      for (int c = 0; c < 3; ++c) {
        const glm::vec3& p = corners[k + static_cast<std::size_t>(c)].position;
        nine += (c ? " " : "") + num(p.x) + " " + num(p.y) + " " + num(p.z);
        grouped += (c ? " " : "") + num(p.x) + "," + num(p.y) + "," + num(p.z);
      }
      nine += "\n";
      grouped += "\r\n";
    }
    add("nine", nine, kPosition, "nine");
    add("nine-comma-groups-crlf", grouped, kPosition, "nine");
  }
  {
    std::string obj = "# written as OBJ, named .3d\n";
    for (const Vertex& c : v) obj += "v " + num(c.position.x) + " " + num(c.position.y) + " " + num(c.position.z) + "\n";
    for (const Vertex& c : v) obj += "vn " + num(c.normal.x) + " " + num(c.normal.y) + " " + num(c.normal.z) + "\n";
    for (const Vertex& c : v) obj += "vt " + num(c.uv.x) + " " + num(c.uv.y) + "\n";
    for (std::size_t k = 0; k < indexed.indices.size(); k += 3) {
      obj += "f";
      for (int c = 0; c < 3; ++c) {
        const std::string i = std::to_string(indexed.indices[k + static_cast<std::size_t>(c)] + 1);
        obj += " " + i + "/" + i + "/" + i;
      }
      obj += "\n";
    }
    add("obj-in-3d", obj, kAllAttributes, "obj");
  }
  return out;
}

}  // namespace cg::test
