// The second pass: a file read as the plan its shape fitted. Every count here was backed by lines
// the scan saw, so memory is taken once, exactly, and never from a count alone.
#include <limits>

#include "binary_layout.hpp"
#include "cg/bulk_memory.hpp"
#include "layouts.hpp"

namespace cg::model_layouts {

namespace {

using model_text::field_float;

class PlanReader {
 public:
  PlanReader(LineReader& r, Plan& plan) : r_(r), p_(plan) {}

  Mesh read() {
    for (int k = 0; k < p_.header_lines; ++k) line();
    if (p_.family == Family::kNine) read_triangle_lines();
    else if (p_.family == Family::kCountOneLine) read_one_line();
    else read_blocks();
    mesh_.attributes = kPosition | (p_.width >= 6 || p_.normal_block ? kNormal : 0u) |
                       (p_.width == 8 || p_.uv_block ? kTexCoord : 0u);
    if (p_.index_width > 0) read_indices();
    std::string_view rest;
    if (r_.next(rest)) r_.fail("unexpected data after the layout's last line");  // the scan saw the same lines
    return std::move(mesh_);
  }

 private:
  std::string_view line() {
    if (!r_.next(line_)) r_.fail("file ends early");  // not after a scan of the same bytes
    return line_;
  }
  // The next `n` numbers of `fields` as floats, refused at this line when missing or bad.
  void floats(Fields& fields, float* out, int n) {
    std::string_view f;
    for (int k = 0; k < n; ++k) {
      if (!fields.next(f)) r_.fail("expected " + std::to_string(n) + " numbers on this line");
      out[k] = field_float(r_, f);
    }
  }
  // A vertex of `p_.width` numbers: position, then normal, then texture coordinates.
  void vertex(Fields& fields, Vertex& v) {
    float n[8];
    floats(fields, n, p_.width);
    v.position = {n[0], n[1], n[2]};
    if (p_.width >= 6) v.normal = {n[3], n[4], n[5]};
    if (p_.width == 8) v.uv = {n[6], n[7]};
  }

  void read_triangle_lines() {
    reserve_bulk(mesh_.vertices, static_cast<std::size_t>(p_.vertices));
    p_.width = 3;
    for (std::uint64_t t = 0; t < p_.vertices / 3; ++t) {
      Fields fields(line());
      for (int c = 0; c < 3; ++c) vertex(fields, mesh_.vertices.emplace_back());
    }
  }

  void read_one_line() {
    reserve_bulk(mesh_.vertices, static_cast<std::size_t>(p_.vertices));
    Fields fields(line());
    for (std::uint64_t k = 0; k < p_.vertices; ++k) vertex(fields, mesh_.vertices.emplace_back());
  }

  void read_blocks() {
    if (p_.vertices > std::numeric_limits<std::uint32_t>::max())
      r_.fail("more than 4294967295 vertices cannot be indexed");
    reserve_bulk(mesh_.vertices, static_cast<std::size_t>(p_.vertices));
    for (std::uint64_t k = 0; k < p_.vertices; ++k) {
      Fields fields(line());
      vertex(fields, mesh_.vertices.emplace_back());
    }
    float n[3];
    if (p_.normal_block)
      for (Vertex& v : mesh_.vertices) {
        Fields fields(line());
        floats(fields, n, 3);
        v.normal = {n[0], n[1], n[2]};
      }
    if (p_.uv_block)
      for (Vertex& v : mesh_.vertices) {
        Fields fields(line());
        floats(fields, n, 2);
        v.uv = {n[0], n[1]};
      }
    for (int k = 0; k < p_.middle_lines; ++k) line();
  }

  // Indices: each >= 0 and <= nV; the base (0 or 1) is the plan's, or decided here from the range.
  void read_indices() {
    const std::uint64_t nv = p_.vertices;
    reserve_bulk(mesh_.indices, static_cast<std::size_t>(p_.index_lines * static_cast<std::uint64_t>(p_.index_width)));
    int zero_line = 0, top_line = 0;  // first lines holding 0 and nV
    std::string_view f;
    for (std::uint64_t k = 0; k < p_.index_lines; ++k) {
      Fields fields(line());
      for (int c = 0; c < p_.index_width; ++c) {
        if (!fields.next(f)) r_.fail("expected " + std::to_string(p_.index_width) + " vertex indices");
        const std::optional<long long> i = parse_int(f);
        if (!i) r_.fail("expected a vertex index, got " + quoted(f));
        if (*i < 0 || static_cast<std::uint64_t>(*i) > nv || (p_.base == 0 && static_cast<std::uint64_t>(*i) == nv) ||
            (p_.base == 1 && *i == 0))
          r_.fail("vertex index " + std::to_string(*i) + " out of range (the file has " + grouped(nv) + " vertices" +
                  (p_.base == 1 ? ", counted from 1" : p_.base == 0 ? ", counted from 0" : "") + ")");
        if (*i == 0 && zero_line == 0) zero_line = r_.line();
        if (static_cast<std::uint64_t>(*i) == nv && top_line == 0) top_line = r_.line();
        mesh_.indices.push_back(static_cast<std::uint32_t>(*i));
      }
    }
    if (p_.base < 0) decide_base(zero_line, top_line);
    if (p_.base == 1)
      for (std::uint32_t& i : mesh_.indices) --i;
    if (mesh_.indices.empty()) mesh_.vertices.clear();  // an indexed file without triangles draws nothing
  }

  void decide_base(int zero_line, int top_line) {
    const std::string nv = grouped(p_.vertices);
    if (zero_line > 0 && top_line > 0)
      throw UserError(SourcePos{r_.here().file, std::max(zero_line, top_line)},
                      "the indices hold both 0 (line " + std::to_string(zero_line) + ") and " + nv + " (line " +
                          std::to_string(top_line) + "): with " + nv +
                          " vertices they can be counted neither from 0 nor from 1");
    if (zero_line > 0 || top_line > 0 || mesh_.indices.empty()) {
      p_.base = top_line > 0 ? 1 : 0;
      return;
    }
    Plan zero = p_, one = p_;
    zero.base = 0;
    one.base = 1;
    r_.fail("the indices hold neither 0 nor " + nv + ", so they may count from 0 or from 1; name the layout: " +
            "layout=\"" + name_of(zero) + "\" or layout=\"" + name_of(one) + "\" (engine --model-layout NAME)");
  }

  LineReader& r_;
  Plan& p_;
  Mesh mesh_;
  std::string_view line_;
};

struct FamilyName {
  std::string_view name;
  Family family;
  int index_count;
  std::string_view meaning;
};

const std::vector<FamilyName>& family_names() {
  static const std::vector<FamilyName> names{
      {"lines", Family::kLines, -1, "vertex lines (x y z, or 6 or 8 numbers), three a triangle, no header"},
      {"count-lines", Family::kCountLines, -1, "a vertex (or triangle) count, then vertex lines"},
      {"count-one-line", Family::kCountOneLine, -1, "a vertex (or triangle) count, then every number on one line"},
      {"count-blocks", Family::kCountBlocks, -1, "a count N, then N positions, N normals and/or N texture coordinates"},
      {"nv-nt", Family::kTwoCounts, 0, "\"nV nT\", nV vertex lines (optional blocks), nT index triples"},
      {"nv-ni", Family::kTwoCounts, 1, "\"nV nI\", nV vertex lines (optional blocks), nI indices"},
      {"nv-then-nt", Family::kCountsBetween, 0, "nV, nV vertex lines (optional blocks), nT, nT index triples"},
      {"nv-then-ni", Family::kCountsBetween, 1, "nV, nV vertex lines (optional blocks), nI, nI indices"},
      {"i-lines", Family::kILines, -1, "vertex lines, then one \"i<K>\" line per index"},
      {"nine", Family::kNine, -1, "one triangle a line: nine numbers"},
  };
  return names;
}

bool indexed_family(Family f) { return f == Family::kTwoCounts || f == Family::kCountsBetween || f == Family::kILines; }

std::string vertex_words(const Plan& p) {
  const char* sep = p.separator == Separator::kSemicolon ? ";" : p.separator == Separator::kComma ? "," : " ";
  std::string out;
  const char* names[] = {"x", "y", "z", "nx", "ny", "nz", "u", "v"};
  for (int k = 0; k < p.width && k < 8; ++k) {
    if (k > 0) out += sep;
    out += names[k];
  }
  return out;
}

}  // namespace

Mesh read_layout(LineReader& r, Plan& plan) { return PlanReader(r, plan).read(); }

const std::vector<LayoutName>& layout_names() {
  static const std::vector<LayoutName> names = [] {
    std::vector<LayoutName> out{{"ours", "the project's own .3d and .3d.indexed (a #cg3d header)"},
                                {"obj", "Wavefront OBJ text"}};
    for (const FamilyName& f : family_names()) out.push_back({f.name, f.meaning});
    out.push_back({kBinaryXyz, "binary, no header: little-endian floats x y z, three vertices a triangle"});
    out.push_back({kBinaryXyzNormalUv, "binary, no header: floats x y z nx ny nz u v, three vertices a triangle"});
    return out;
  }();
  return names;
}

std::optional<LayoutChoice> choice_for_name(std::string_view name) {
  int base = -1;
  for (const auto& [suffix, b] : {std::pair{std::string_view("-0based"), 0}, std::pair{std::string_view("-1based"), 1}})
    if (name.ends_with(suffix)) {
      name.remove_suffix(suffix.size());
      base = b;
    }
  for (const FamilyName& f : family_names())
    if (f.name == name && (base < 0 || indexed_family(f.family))) return LayoutChoice{f.family, f.index_count, base};
  return std::nullopt;
}

std::string name_of(const Plan& p) {
  std::string name;
  for (const FamilyName& f : family_names())
    if (f.family == p.family && (f.index_count < 0 || f.index_count == (p.counts_triangles ? 0 : 1))) {
      name = f.name;
      break;
    }
  if (indexed_family(p.family) && p.base >= 0) name += p.base == 1 ? "-1based" : "-0based";
  return name;
}

std::string describe(const Plan& p) {
  const std::string v = vertex_words(p);
  std::string blocks;
  if (p.normal_block) blocks += ", a normal block";
  if (p.uv_block) blocks += ", a texture-coordinate block";
  const std::string indices = p.index_width == 3 ? "index triples" : "one index a line";
  const std::string count = p.counts_triangles ? "triangle count" : "count";
  switch (p.family) {
    case Family::kLines: return v + " lines";
    case Family::kCountLines: return count + ", then " + v + " lines";
    case Family::kCountOneLine: return count + ", then every number on one line (" + v + " each)";
    case Family::kCountBlocks:
      return "count, then blocks of positions" + std::string(p.normal_block ? ", normals" : "") +
             (p.uv_block ? ", texture coordinates" : "");
    case Family::kTwoCounts:
      return std::string(p.counts_triangles ? "nV nT" : "nV nI") + " header, " + v + " lines" + blocks + ", " + indices;
    case Family::kCountsBetween:
      return "vertex count, " + v + " lines" + blocks + ", " + (p.counts_triangles ? "triangle" : "index") + " count, " +
             indices;
    case Family::kILines: return v + " lines, then i<K> index lines";
    case Family::kNine: return "nine numbers a line (x y z x y z x y z)";
  }
  return {};
}

}  // namespace cg::model_layouts
