#pragma once
// Internal to cg_common's model readers: headerless binary files of little-endian floats, three
// vertices a triangle. Never told by content (a 12-byte and a 32-byte vertex cannot be told
// apart): read only when the layout is named.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "cg/error.hpp"
#include "cg/mesh.hpp"

namespace cg::model_layouts {

inline constexpr std::string_view kBinaryXyz = "binary-xyz";                 // x y z: 12 bytes
inline constexpr std::string_view kBinaryXyzNormalUv = "binary-xyz-normal-uv";  // x y z nx ny nz u v: 32

// Floats a vertex of `layout` takes (3 or 8); 0 when it is not a binary layout.
int binary_vertex_floats(std::string_view layout);

// Reads up to `n` bytes into `out`, returning how many.
using BinarySource = std::function<std::size_t(void* out, std::size_t n)>;
// The file's `size` bytes as triangles of `floats`-float vertices. Throws UserError naming `name`
// when the size is not a whole number of triangles or a number is not finite.
Mesh read_binary(const BinarySource& read, std::uint64_t size, const std::string& name, int floats);

}  // namespace cg::model_layouts
