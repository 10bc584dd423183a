#pragma once
// Internal to the glTF importer: a pass over a glTF's JSON before tinygltf sees it, which keeps
// the import bounded (docs/input-output-contract.md, "Imported models").
//  - Depth: JSON nested deeper than kMaxGltfJsonDepth levels is refused. The pass is a SAX
//    parse (nlohmann-json's, which keeps its own stack on the heap), so the check comes before
//    anything recurses; tinygltf copies extras and extensions recursively, and a 40 KB file of
//    20 000 nested arrays ended the engine with SIGSEGV.
//  - Size: what the importer never uses is dropped: every "extras" (except a material's
//    "cg_fixed_function", the exact colours of files this toolchain wrote), every "extensions"
//    object (the extensions a file requires are named in "extensionsRequired", which is kept and
//    checked) and "animations". What is left is costed from its counts as tinygltf will hold it
//    (each top-level array element as its tinygltf struct, every other value as a small
//    constant) and refused before tinygltf builds it when that passes kMaxGltfJsonBytes.
#include <cstdint>
#include <string>
#include <string_view>

namespace cg::import::detail {

inline constexpr int kMaxGltfJsonDepth = 64;
inline constexpr std::uint64_t kMaxGltfJsonBytes = std::uint64_t{256} << 20;

struct TrimmedJson {
  std::string text;      // the JSON that is kept, as compact text
  bool dropped = false;  // whether anything was left out (else `text` says what the input said)
  std::uint64_t estimated_bytes = 0;  // the estimate that was checked against kMaxGltfJsonBytes
};

// Throws UserError naming `name` when `json` is not JSON, is nested too deeply, or would pass
// the budget.
TrimmedJson trim_gltf_json(std::string_view json, const std::string& name);

}  // namespace cg::import::detail
