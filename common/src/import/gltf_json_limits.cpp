// The glTF JSON pre-pass (gltf_json_limits.hpp): one SAX parse that checks the depth, leaves out
// what the importer does not use, costs the rest and writes it back as compact JSON.
#include "gltf_json_limits.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "cg/input_file.hpp"
#include "import_parts.hpp"

namespace cg::import::detail {

namespace {

using Json = nlohmann::json;

// What tinygltf holds for one element of a top-level array (sizeof its struct, tinygltf 2.8 on
// x86-64, rounded up), and for a mesh primitive. Other objects are costed by their values.
std::uint64_t element_cost(std::string_view array) {
  if (array == "materials") return 2176;
  if (array == "nodes") return 512;
  if (array == "images" || array == "accessors") return 448;
  if (array == "meshes" || array == "bufferViews" || array == "textures" || array == "buffers") return 384;
  return 512;
}
constexpr std::uint64_t kPrimitiveCost = 384;
// A value as nlohmann-json and then tinygltf hold it (a 16-byte json, its slot in a growing
// array, tinygltf's copy), and an object member (a map node and its key), before their text.
constexpr std::uint64_t kValueCost = 48;
constexpr std::uint64_t kMemberCost = 96;

class Trimmer {
 public:
  using string_t = Json::string_t;

  explicit Trimmer(std::string& out) : out_(out) {}

  // ---- nlohmann-json's SAX interface ----
  bool null() { return scalar("null"); }
  bool boolean(bool b) { return scalar(b ? "true" : "false"); }
  bool number_integer(Json::number_integer_t v) { return scalar(std::to_string(v)); }
  bool number_unsigned(Json::number_unsigned_t v) { return scalar(std::to_string(v)); }
  bool number_float(Json::number_float_t, const string_t& text) { return scalar(text); }
  bool string(string_t& s) {
    if (skipping() || !begin_value()) return true;
    out_ += quoted(s);
    return cost(kValueCost + s.size());
  }
  bool binary(Json::binary_t&) { return fail_with("holds binary data, which JSON does not"); }
  bool start_object(std::size_t) { return open(true); }
  bool end_object() { return close('}'); }
  bool start_array(std::size_t) { return open(false); }
  bool end_array() { return close(']'); }
  bool key(string_t& k) {
    if (skipping()) return true;
    if (drops(k)) {
      skip_next_ = true;
      dropped_ = true;
      return true;
    }
    Frame& f = frames_.back();
    if (!f.first) out_ += ',';
    f.first = false;
    f.key = k;
    out_ += quoted(k);
    out_ += ':';
    return cost(kMemberCost + k.size());
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    return fail_with(e.what());
  }

  const std::string& error() const { return error_; }
  bool dropped() const { return dropped_; }
  std::uint64_t estimate() const { return estimate_; }

 private:
  struct Frame {
    bool object;
    bool first = true;
    std::string key;  // in an object: the member being read
  };

  bool skipping() const { return skip_from_ > 0; }
  int depth() const { return static_cast<int>(frames_.size()); }
  // The member being read in frame `frame` (0: the root); "" for an array.
  const std::string& key_at(std::size_t frame) const { return frames_[frame].key; }

  // Keys whose values tinygltf would copy and the importer never reads.
  bool drops(const std::string& k) const {
    if (k == "extensions") return true;
    if (depth() == 1 && k == "animations") return true;
    const bool in_material = depth() == 3 && key_at(0) == "materials";
    if (k == "extras") return !in_material;
    // Inside a material's extras, only the toolchain's own exact colours.
    const bool in_material_extras = depth() == 4 && key_at(0) == "materials" && key_at(2) == "extras";
    return in_material_extras && k != "cg_fixed_function";
  }

  // Before a value at the current position: the separator, or the decision to leave it out.
  bool begin_value() {
    if (skip_next_) {
      skip_next_ = false;
      return false;
    }
    if (!frames_.empty() && !frames_.back().object) {
      if (!frames_.back().first) out_ += ',';
      frames_.back().first = false;
    }
    return true;
  }

  bool scalar(const std::string& text) {
    if (skipping()) return true;
    if (!begin_value()) return true;
    out_ += text;
    return cost(kValueCost);
  }

  bool open(bool object) {
    if (depth() >= kMaxGltfJsonDepth)
      return fail_with("its JSON is nested more than " + std::to_string(kMaxGltfJsonDepth) +
                       " levels deep; the most this reader takes");
    const bool kept = !skipping() && begin_value();
    frames_.push_back(Frame{object, true, {}});
    if (!kept) {
      if (!skipping()) skip_from_ = depth();
      return true;
    }
    out_ += object ? '{' : '[';
    if (object && depth() == 3 && !frames_[1].object) return cost(kValueCost + element_cost(key_at(0)));
    if (object && depth() == 5 && key_at(0) == "meshes" && key_at(2) == "primitives")
      return cost(kValueCost + kPrimitiveCost);
    return cost(kValueCost);
  }

  bool close(char bracket) {
    if (skip_from_ == depth()) skip_from_ = 0;
    else if (!skipping()) out_ += bracket;
    frames_.pop_back();
    return true;
  }

  bool cost(std::uint64_t bytes) {
    estimate_ += bytes;
    if (estimate_ <= kMaxGltfJsonBytes) return true;
    return fail_with("its JSON would take more than " + human_bytes(kMaxGltfJsonBytes) +
                     " once read (after leaving out extras, extensions and animations), the most this "
                     "reader gives a glTF's JSON");
  }

  bool fail_with(std::string why) {
    if (error_.empty()) error_ = std::move(why);
    return false;
  }

  static std::string quoted(const std::string& s) { return Json(s).dump(); }

  std::string& out_;
  std::vector<Frame> frames_;
  int skip_from_ = 0;  // > 0: inside a dropped value that opened at this depth
  bool skip_next_ = false;
  bool dropped_ = false;
  std::uint64_t estimate_ = 0;
  std::string error_;
};

}  // namespace

TrimmedJson trim_gltf_json(std::string_view json, const std::string& name) {
  TrimmedJson result;
  result.text.reserve(json.size());
  Trimmer trimmer(result.text);
  const bool ok = Json::sax_parse(json.begin(), json.end(), &trimmer);
  if (!ok || !trimmer.error().empty()) {
    const std::string& why = trimmer.error();
    if (why.rfind("its JSON", 0) == 0) fail(name, why);
    fail(name, "not a valid glTF file: " + (why.empty() ? std::string("its JSON does not parse") : why));
  }
  result.dropped = trimmer.dropped();
  result.estimated_bytes = trimmer.estimate();
  return result;
}

}  // namespace cg::import::detail
